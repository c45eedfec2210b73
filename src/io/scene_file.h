#pragma once
#include <filesystem>

#include "io/scene_overrides.h"
#include "scanline/scene.h"

namespace hexray {

/// Reads a TOML scene file (the README's "Scene files" section is its
/// reference) and loads what it names. Relative paths in it are relative to
/// the scene file's folder. Every mistake is an InputError naming the file,
/// line, column and key.
///
/// `overrides` (`--set KEY=VALUE`) replace keys of the file before it is read;
/// a mistake in an overridden value is reported at the option
/// ("--set object.0.transfer: ...").
///
/// The same as build_scene(parse_scene(path, overrides))
/// (io/scene_description.h).
Scene read_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {});

}  // namespace hexray
