#pragma once
#include <filesystem>

#include "scanline/scene.h"

namespace hexray {

/// Reads a TOML scene file (the README's "Scene files" section is its
/// reference) and loads what it names. Relative paths in it are relative to
/// the scene file's folder. Every mistake is an InputError naming the file,
/// line, column and key.
Scene read_scene(const std::filesystem::path& path);

}  // namespace hexray
