// [[object]] type = "rectilinear_volume": a volume file or a generated field.

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "grid/analytic_volume.h"
#include "io/object_readers.h"
#include "io/volume_file.h"
#include "primitives/rectilinear_volume.h"

namespace hexray {
namespace {

constexpr std::string_view kGeneratePrefix = "generate:";

std::vector<std::string_view> allowed_keys() {
    std::vector<std::string_view> keys{"type", "file", "source", "dims", "min", "max", "stretched", "field",
                                       "color_field", "interpolation", "step", "skip_empty", "transform"};
    const auto style = volume_style_keys();
    keys.insert(keys.end(), style.begin(), style.end());
    return keys;
}

RectilinearGrid generate(const TomlTable& object, const std::string& source) {
    AnalyticVolumeRequest request;
    request.name = source.substr(kGeneratePrefix.size());
    if (object.has("dims")) request.dims = read_grid_dims(object, "dims");
    request.min = object.vec3("min", request.min);
    request.max = object.vec3("max", request.max);
    request.stretched = object.boolean("stretched", false);
    for (int a = 0; a < 3; ++a)
        if (!(request.max[a] > request.min[a])) object.fail("max", "is not above min on every axis", "max > min");
    try {
        return make_analytic_volume(request);
    } catch (const std::invalid_argument& e) {
        object.fail("source", e.what());
    }
}

RectilinearGrid load_grid(const TomlTable& object, const std::filesystem::path& folder) {
    if (object.has("file") == object.has("source"))
        throw InputError(object.location(), object.name() + " needs exactly one of 'file' and 'source'",
                         "file = \"volume.vti\" or source = \"generate:NAME\"");
    if (object.has("file")) {
        for (std::string_view key : {"dims", "min", "max", "stretched"})
            if (object.has(key)) object.fail(key, "applies only to a generated source", "no such key with 'file'");
        return read_volume(resolve_existing_file(object, "file", folder));
    }
    const std::string source = object.string("source");
    if (!source.starts_with(kGeneratePrefix))
        object.fail("source", "is '" + source + "'", "\"generate:NAME\", NAME one of the analytic volumes");
    return generate(object, source);
}

std::pair<double, double> valid_range(const RectilinearGrid& grid, const NamedField& field) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t n = 0; n < field.values.size(); ++n) {
        if (!grid.is_valid(n) || !std::isfinite(field.values[n])) continue;
        lo = std::min(lo, static_cast<double>(field.values[n]));
        hi = std::max(hi, static_cast<double>(field.values[n]));
    }
    return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0};
}

std::string field_name(const TomlTable& object, std::string_view key, const RectilinearGrid& grid) {
    if (!object.has(key)) return key == "field" ? grid.fields().front().name : std::string();
    const std::string name = object.string(key);
    if (!grid.has_field(name)) {
        std::string known;
        for (const auto& f : grid.field_names()) known += (known.empty() ? "" : ", ") + f;
        object.fail(key, "names no field of the volume: '" + name + "'", "one of: " + known);
    }
    return name;
}

RectilinearVolumeSettings read_settings(const TomlTable& object, const RectilinearGrid& grid) {
    RectilinearVolumeSettings s;
    s.field = field_name(object, "field", grid);
    s.color_field = field_name(object, "color_field", grid);
    const std::string method = object.string("interpolation", "trilinear");
    const auto parsed = parse_interpolation(method);
    if (!parsed || *parsed == Interpolation::isoparametric)
        object.fail("interpolation", "is '" + method + "'", "\"nearest\", \"trilinear\" or \"inverse_distance\"");
    s.interpolation = *parsed;
    s.step = object.number("step", 0.0);
    if (object.has("step") && !(s.step > 0.0)) object.fail("step", "is not positive", "a positive length");
    s.skip_empty_space = object.boolean("skip_empty", true);
    return s;
}

}  // namespace

std::unique_ptr<Renderable> read_rectilinear_volume_object(const TomlTable& object,
                                                           const std::filesystem::path& scene_folder) {
    object.allow_only(allowed_keys());
    auto grid = std::make_shared<RectilinearGrid>(load_grid(object, scene_folder));
    if (grid->fields().empty()) throw InputError(object.location_of("file"), "the volume holds no field", "a scalar field");
    const RectilinearVolumeSettings settings = read_settings(object, *grid);
    const auto [lo, hi] = valid_range(*grid, grid->field(settings.field));
    StyleFields fields;
    fields.field = settings.field;
    fields.field_min = lo;
    fields.field_max = hi;
    if (!settings.color_field.empty()) {
        fields.color_field = settings.color_field;
        std::tie(fields.color_min, fields.color_max) = valid_range(*grid, grid->field(settings.color_field));
    }
    VolumeStyle style = read_volume_style(object, fields, scene_folder);
    return std::make_unique<RectilinearVolume>(std::move(grid), settings, read_transform(object), std::move(style));
}

}  // namespace hexray
