#pragma once
// Command-line overrides of scene keys (`hexray render --set KEY=VALUE`):
// KEY is a dotted path into the scene file whose numeric parts index arrays
// of tables — `object.0.grid`, `camera.fov`, `image.width`. VALUE is read as
// a TOML value where it is one (`512`, `[1, 2, 3]`, `true`, `"text"`) and as
// a plain string otherwise, so `--set object.0.grid=/data/fin.xyz` needs no
// quotes.
//
// An overridden value keeps where it came from: its nodes' source is the
// option ("--set object.0.grid"), so a mistake in it is reported there, not
// at a line of the scene file, and a relative path in it is relative to the
// current directory (TomlTable::from_command_line).

#include <string>
#include <vector>

#include <toml++/toml.h>

namespace hexray {

struct SceneOverride {
    std::string key;
    std::string value;
};

/// Whether a node came from an override: its source is "--set KEY".
bool is_override_source(const toml::source_region& region);

/// Parses "KEY=VALUE"; InputError when there is no '=' or the key is empty.
SceneOverride parse_scene_override(const std::string& text);

/// Sets each override in `document`, creating tables as needed. InputError
/// when a path runs through a value that is not a table or array, or an
/// index is past the end of its array.
void apply_scene_overrides(toml::table& document, const std::vector<SceneOverride>& overrides);

}  // namespace hexray
