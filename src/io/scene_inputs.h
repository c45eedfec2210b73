#pragma once
// What a scene file asks hexray to load, read without loading any of it: the
// image size and, per [[object]], the files it names and the sizes it asks to
// generate. `hexray render --max-memory` sizes the work from this before
// read_scene allocates anything.
//
// The reading is lenient on purpose: a key that is missing, mistyped or out
// of range is left out here, so that read_scene reports it with its own
// message; only a TOML syntax error (the same message read_scene would give)
// or a bad --set override is reported from here.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grid/rectilinear_grid.h"  // GridDims
#include "io/scene_overrides.h"

namespace hexray {

struct SceneObjectInput {
    std::string type;                              // "mesh", "rectilinear_volume", "curvilinear_volume", ...
    // The files it names, resolved against the scene's folder; only those that exist.
    std::optional<std::filesystem::path> file, grid, solution;
    std::optional<std::string> generator;          // source = "generate:NAME": NAME
    std::optional<GridDims> dims;                  // the `dims` it asks a generator for
    std::optional<std::string> shape;              // mesh `shape`
    std::optional<long long> segments;             // mesh `segments`
    bool has_transform = false;                    // a placed curvilinear grid is copied once
    bool has_color_field = false;                  // a second field per node
};

struct SceneInputs {
    int width = 512, height = 512;  // [image], where valid; else ImageSettings' defaults
    std::vector<SceneObjectInput> objects;
};

/// Parses the scene (with `overrides` applied) and lists what it names.
SceneInputs read_scene_inputs(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {});

}  // namespace hexray
