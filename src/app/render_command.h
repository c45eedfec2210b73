#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexray {

struct RenderOptions {
    std::filesystem::path scene;
    std::optional<std::filesystem::path> output;  // default out/<scene name>.png
    std::optional<int> width, height;  // one alone keeps the scene's aspect ratio
    std::optional<double> scale;        // --scale: both sides times this (0.25: a quick preview)
    bool list_presets = false;          // --list-presets: print the built-in colour maps, render nothing
    std::optional<int> threads;
    bool stats = false;
    bool quiet = false;
    bool print_scene = false;  // print the parsed scene, every default filled in, and render nothing
    std::vector<std::string> overrides;  // --set KEY=VALUE
    std::optional<std::string> max_memory;  // --max-memory SIZE; default: the memory available
};

/// `hexray render`: loads the scene, renders it and writes the image. User
/// mistakes throw InputError; returns the exit status otherwise.
int run_render(const RenderOptions& options);

}  // namespace hexray
