#include "io/scene_inputs.h"

#include "io/toml_table.h"
#include "scanline/scene.h"

namespace hexray {
namespace {

constexpr std::string_view kGeneratePrefix = "generate:";

// An image side as read_scene would accept it, or the default.
int image_side(const toml::table* image, std::string_view key, int fallback) {
    if (!image) return fallback;
    const auto value = (*image)[key].value<std::int64_t>();
    return value && *value >= 1 && *value <= 32768 ? static_cast<int>(*value) : fallback;
}

std::optional<GridDims> positive_dims(const toml::table& object) {
    const toml::array* array = object["dims"].as_array();
    if (!array || array->size() != 3) return std::nullopt;
    std::size_t n[3] = {};
    for (std::size_t a = 0; a < 3; ++a) {
        const auto d = (*array)[a].value<double>();
        // The readers take 2 to 1024 nodes an axis; anything else is theirs to report.
        if (!d || !(*d >= 2.0 && *d <= 1024.0)) return std::nullopt;
        n[a] = static_cast<std::size_t>(*d);
    }
    return GridDims{n[0], n[1], n[2]};
}

std::optional<std::filesystem::path> existing_file(const toml::table& object, std::string_view key,
                                                  const std::filesystem::path& folder) {
    const auto name = object[key].value<std::string>();
    if (!name) return std::nullopt;
    const std::filesystem::path path = folder / *name;  // an absolute name replaces the folder
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    return path;
}

SceneObjectInput object_input(const toml::table& object, const std::filesystem::path& folder) {
    SceneObjectInput input;
    input.type = object["type"].value_or(std::string());
    input.file = existing_file(object, "file", folder);
    input.grid = existing_file(object, "grid", folder);
    input.solution = existing_file(object, "solution", folder);
    const std::string source = object["source"].value_or(std::string());
    if (source.starts_with(kGeneratePrefix)) input.generator = source.substr(kGeneratePrefix.size());
    input.dims = positive_dims(object);
    input.shape = object["shape"].value<std::string>();
    input.segments = object["segments"].value<long long>();
    input.has_transform = object.contains("transform");
    input.has_color_field = object.contains("color_field");
    return input;
}

}  // namespace

SceneInputs read_scene_inputs(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
    toml::table document = parse_toml_file(path);
    apply_scene_overrides(document, overrides);
    SceneInputs inputs;
    const ImageSettings defaults;
    const toml::table* image = document["image"].as_table();
    inputs.width = image_side(image, "width", defaults.width);
    inputs.height = image_side(image, "height", defaults.height);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    if (const toml::array* objects = document["object"].as_array())
        for (const toml::node& node : *objects)
            if (const toml::table* object = node.as_table()) inputs.objects.push_back(object_input(*object, folder));
    return inputs;
}

}  // namespace hexray
