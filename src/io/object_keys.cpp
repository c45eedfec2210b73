// Keys that several object types share: files named in a scene, grid sizes.

#include "io/object_readers.h"

namespace hexray {

std::filesystem::path resolve_existing_file(const TomlTable& object, std::string_view key,
                                            const std::filesystem::path& scene_folder) {
    const std::filesystem::path named = object.string(key);
    const std::filesystem::path resolved = named.is_absolute() ? named : scene_folder / named;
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

}  // namespace hexray
