// Keys that several object kinds share: files named in a scene, grid sizes,
// generated sources, and the check that each key applies to the source chosen.

#include <algorithm>

#include "io/object_readers.h"

namespace hexray {
namespace {

bool contains(std::span<const std::string_view> keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

}  // namespace

std::filesystem::path resolve_existing_file(const TomlTable& object, std::string_view key,
                                            const std::filesystem::path& scene_folder) {
    const std::filesystem::path named = object.string(key);
    // A path typed on the command line is the shell's: relative to where the command runs.
    const bool typed = object.from_command_line(key);
    const std::filesystem::path resolved = named.is_absolute() || typed ? named : scene_folder / named;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec))
        object.fail(key, "no such file '" + resolved.string() + "'", "an existing file");
    return resolved;
}

GridDims read_grid_dims(const TomlTable& object, std::string_view key) {
    const auto v = object.numbers_of(*object.node(key), key, 3);
    for (double d : v)
        if (!(d >= 2 && d <= 1024 && d == static_cast<double>(static_cast<long>(d))))
            object.fail(key, "has " + std::to_string(d), "three integers from 2 to 1024");
    return GridDims{static_cast<std::size_t>(v[0]), static_cast<std::size_t>(v[1]), static_cast<std::size_t>(v[2])};
}

std::optional<std::string> generator_name(std::string_view source) {
    if (!source.starts_with(kGeneratePrefix)) return std::nullopt;
    return std::string(source.substr(kGeneratePrefix.size()));
}

void check_keys(const TomlTable& object, std::span<const std::string_view> applicable,
                std::span<const std::string_view> kind_keys, std::string_view source_name) {
    std::string list;
    for (std::string_view name : applicable) list += (list.empty() ? "" : ", ") + std::string(name);
    for (const std::string& key : object.keys())
        if (!contains(applicable, key) && contains(kind_keys, key))
            object.fail(key, "does not apply to " + std::string(source_name), "only keys for it: " + list);
    object.allow_only(applicable);
}

toml::array toml_vec3(const glm::dvec3& v) { return toml::array{v.x, v.y, v.z}; }

toml::array toml_dims(const GridDims& d) {
    return toml::array{static_cast<std::int64_t>(d.nx), static_cast<std::int64_t>(d.ny), static_cast<std::int64_t>(d.nz)};
}

}  // namespace hexray
