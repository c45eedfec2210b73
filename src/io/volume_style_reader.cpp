// The look of a volume, shared by every volume object type: its transfer
// function (four forms), isosurfaces, gradient shading and material.

#include <array>
#include <stdexcept>

#include "composite/colormap_presets.h"
#include "io/colormap_file.h"
#include "io/object_readers.h"

namespace hexray {
namespace {

constexpr std::array<std::string_view, 7> kStyleKeys = {"transfer", "color_transfer", "isosurfaces", "shading",
                                                        "gradient_threshold", "material", kIntegrationKey};

double unit_interval(const TomlTable& t, std::string_view key, double fallback) {
    const double v = t.number(key, fallback);
    if (!(v >= 0.0 && v <= 1.0)) t.fail(key, "is " + std::to_string(v), "a number from 0 to 1");
    return v;
}

std::vector<std::vector<double>> rows_of(const TomlTable& t, std::string_view key, std::size_t width) {
    const toml::node* node = t.node(key);
    const toml::array* array = node ? node->as_array() : nullptr;
    const std::string expected = "an array of [" + std::to_string(width) + " numbers] rows";
    if (!array) t.fail(key, node ? "is " + describe_type(*node) : "is missing", expected);
    if (array->empty()) t.fail(key, "is empty", expected);
    std::vector<std::vector<double>> rows;
    for (const toml::node& row : *array) rows.push_back(t.numbers_of(row, key, width));
    return rows;
}

std::optional<std::pair<double, double>> read_range(const TomlTable& t) {
    if (!t.has("range")) return std::nullopt;
    const auto r = t.numbers_of(*t.node("range"), "range", 2);
    if (!(r[1] > r[0])) t.fail("range", "is not increasing", "[lo, hi] with lo < hi");
    return std::pair{r[0], r[1]};
}

std::vector<Shell> read_shells(const TomlTable& t) {
    const toml::node* node = t.node("shells");
    const toml::array* array = node->as_array();
    if (!array || !array->is_array_of_tables() || array->empty())
        t.fail("shells", "is " + describe_type(*node), "an array of { value, width, color, opacity } tables");
    std::vector<Shell> shells;
    int index = 0;
    for (const toml::node& element : *array) {
        const TomlTable s(*element.as_table(), t.file(), t.name() + ".shells #" + std::to_string(++index));
        s.allow_only({"value", "width", "color", "opacity"});
        Shell shell;
        shell.value = s.number("value");
        shell.width = s.number("width");
        if (!(shell.width > 0.0)) s.fail("width", "is not positive", "a positive half-width");
        shell.color = s.vec3("color", shell.color);
        shell.opacity = unit_interval(s, "opacity", shell.opacity);
        shells.push_back(shell);
    }
    return shells;
}

// `opacity = [[value, opacity], ...]` in the field's values; none:
// ParaView's default, a ramp over the range.
std::optional<std::vector<OpacityPoint>> read_opacity_points(const TomlTable& t) {
    if (!t.has("opacity")) return std::nullopt;
    std::vector<OpacityPoint> opacities;
    for (const auto& r : rows_of(t, "opacity", 2)) {
        if (!(r[1] >= 0.0 && r[1] <= 1.0)) t.fail("opacity", "has an opacity outside [0, 1]", "0 ≤ opacity ≤ 1");
        opacities.push_back({r[0], r[1]});
    }
    return opacities;
}

// A colour map stretched over the range when built: a built-in preset
// (`hexray render --list-presets`) or a ParaView JSON preset file.
void read_colormap(const TomlTable& t, const std::filesystem::path& folder, TransferDescription& style) {
    t.allow_only({"preset", "colormap", "name", "range", "opacity", "opacity_unit"});
    if (t.has("colormap")) {
        style.colors = read_paraview_colormap(resolve_existing_file(t, "colormap", folder), t.string("name", ""));
        style.preset.clear();
    } else {
        if (t.has("name")) t.fail("name", "names a preset in a colormap file", "colormap = \"presets.json\"");
        style.preset = t.string("preset", "paper");
        const ColormapPreset* preset = find_colormap_preset(style.preset);
        if (!preset) t.fail("preset", "is '" + style.preset + "'", colormap_preset_choices());
        style.colors = preset->points;
        style.colors_srgb = preset->srgb;
    }
    style.opacity = read_opacity_points(t);
    style.range = read_range(t);
}

TransferFunction read_points_transfer(const TomlTable& t, double unit) {
    t.allow_only({"points", "opacity_unit"});
    std::vector<ColorPoint> colors;
    std::vector<OpacityPoint> opacities;
    for (const auto& r : rows_of(t, "points", 5)) {
        if (!(r[4] >= 0.0 && r[4] <= 1.0)) t.fail("points", "has an opacity outside [0, 1]", "0 ≤ opacity ≤ 1");
        colors.push_back({r[0], {r[1], r[2], r[3]}});
        opacities.push_back({r[0], r[4]});
    }
    return TransferFunction(std::move(colors), std::move(opacities), unit);
}

// The `transfer` table into `style`: the forms that need no field range are
// built now; the preset keeps its name and range for build().
void read_transfer_table(const TomlTable& t, const std::filesystem::path& folder, TransferDescription& style) {
    const int forms = int(t.has("preset")) + int(t.has("points")) + int(t.has("shells")) + int(t.has("colormap"));
    if (forms > 1)
        throw InputError(t.location(), t.name() + " mixes transfer-function forms",
                         "one of preset, points, shells or colormap");
    const double unit = t.number("opacity_unit", 1.0);
    if (!(unit > 0.0)) t.fail("opacity_unit", "is not positive", "a positive length");
    style.opacity_unit = unit;
    if (t.has("points")) {
        style.fixed = read_points_transfer(t, unit);
    } else if (t.has("shells")) {
        t.allow_only({"shells", "opacity_unit"});
        try {
            style.fixed = make_shell_transfer(read_shells(t), unit);
        } catch (const std::invalid_argument& e) {
            t.fail("shells", e.what());
        }
    } else {
        read_colormap(t, folder, style);
    }
}

std::vector<Isosurface> read_isosurfaces(const TomlTable& object) {
    const toml::node* node = object.node("isosurfaces");
    if (!node) return {};
    const toml::array* array = node->as_array();
    if (array && array->empty()) return {};  // `isosurfaces = []`, as --print-scene writes none
    if (!array || !array->is_array_of_tables())
        object.fail_at(*node, "isosurfaces", "is " + describe_type(*node), "an array of { value, color, opacity } tables");
    std::vector<Isosurface> out;
    int index = 0;
    for (const toml::node& element : *array) {
        const TomlTable t(*element.as_table(), object.file(), object.name() + ".isosurfaces #" + std::to_string(++index));
        t.allow_only({"value", "color", "opacity"});
        Isosurface iso;
        iso.value = t.number("value");
        iso.color = t.vec3("color", iso.color);
        iso.opacity = unit_interval(t, "opacity", iso.opacity);
        out.push_back(iso);
    }
    return out;
}

Material read_material(const TomlTable& object) {
    Material m;
    const auto t = object.table("material");
    if (!t) return m;
    t->allow_only({"ambient", "diffuse", "specular", "shininess"});
    m.ambient = t->number("ambient", m.ambient);
    m.diffuse = t->number("diffuse", m.diffuse);
    m.specular = t->number("specular", m.specular);
    m.shininess = t->number("shininess", m.shininess);
    for (std::string_view key : {"ambient", "diffuse", "specular", "shininess"})
        if (t->number(key, 0.0) < 0.0) t->fail(key, "is negative", "a number ≥ 0");
    return m;
}

}  // namespace

std::span<const std::string_view> volume_style_keys() { return kStyleKeys; }

Integration read_integration(const TomlTable& table) {
    const std::string name = table.string(kIntegrationKey);
    const auto parsed = parse_integration(name);
    if (!parsed) table.fail(kIntegrationKey, "is '" + name + "'", std::string(kIntegrationChoices));
    return *parsed;
}

std::string_view integration_name(Integration integration) {
    return integration == Integration::sampled ? "sampled" : "preintegrated";
}

TransferDescription read_transfer(const TomlTable& object, std::string_view key, const std::filesystem::path& folder) {
    TransferDescription transfer;
    if (const auto t = object.table(key)) {
        try {
            read_transfer_table(*t, folder, transfer);
        } catch (const std::invalid_argument& e) {
            object.fail(key, e.what());
        }
        transfer.keys = *object.node(key)->as_table();
    }
    if (transfer.colors.empty()) {
        transfer.colors = find_colormap_preset(transfer.preset)->points;
        transfer.colors_srgb = find_colormap_preset(transfer.preset)->srgb;
    }
    if (!transfer.fixed && !transfer.preset.empty()) transfer.keys.insert_or_assign("preset", transfer.preset);
    transfer.keys.insert_or_assign("opacity_unit", transfer.opacity_unit);
    return transfer;
}

TransferFunction TransferDescription::build(double field_min, double field_max) const {
    if (fixed) return *fixed;
    auto [lo, hi] = range.value_or(std::pair{field_min, field_max < field_min ? field_min : field_max});
    if (!(hi > lo)) hi = lo + 1.0;
    return TransferFunction(stretch_colors(colors, lo, hi, colors_srgb),
                            opacity.value_or(std::vector<OpacityPoint>{{lo, 0.0}, {hi, 1.0}}), opacity_unit);
}

VolumeStyleDescription read_volume_style(const TomlTable& object, const std::filesystem::path& scene_folder) {
    VolumeStyleDescription style;
    style.transfer = read_transfer(object, "transfer", scene_folder);
    if (object.has("color_transfer")) {
        if (!object.has("color_field"))
            object.fail("color_transfer", "applies only with a color_field", "color_field = \"NAME\" beside it");
        style.color_transfer = read_transfer(object, "color_transfer", scene_folder);
    }
    style.isosurfaces = read_isosurfaces(object);
    style.shading = object.boolean("shading", style.shading);
    style.gradient_threshold = object.number("gradient_threshold", style.gradient_threshold);
    if (style.gradient_threshold < 0.0) object.fail("gradient_threshold", "is negative", "a number ≥ 0");
    style.material = read_material(object);
    if (object.has(kIntegrationKey)) style.integration = read_integration(object);
    return style;
}

// The colour field's map: color_transfer's colours, or else the transfer
// function's colour map stretched over the colour field's range.
static TransferFunction with_color_field(const TransferFunction& transfer, const std::optional<TransferDescription>& map,
                                  const StyleFields& fields) {
    const double lo = fields.color_min, hi = fields.color_max > lo ? fields.color_max : lo + 1.0;
    std::vector<ColorPoint> colors = map ? map->build(lo, hi).color_points()
                                         : stretch_colors(transfer.color_points(), lo, hi, /*decode_srgb=*/false);
    return TransferFunction::with_color_map(transfer, std::move(colors));
}

VolumeStyle VolumeStyleDescription::build(const StyleFields& fields) const {
    VolumeStyle style;
    style.transfer = transfer.build(fields.field_min, fields.field_max);
    if (!fields.color_field.empty()) style.transfer = with_color_field(style.transfer, color_transfer, fields);
    style.colors_field = fields.color_field.empty() ? fields.field : fields.color_field;
    style.isosurfaces = isosurfaces;
    style.shading = shading;
    style.gradient_threshold = gradient_threshold;
    style.material = material;
    style.integration = integration;
    return style;
}

void VolumeStyleDescription::print(toml::table& object) const {
    object.insert_or_assign("transfer", transfer.keys);
    if (color_transfer) object.insert_or_assign("color_transfer", color_transfer->keys);
    toml::array isos;
    for (const Isosurface& iso : isosurfaces)
        isos.push_back(toml::table{{"value", iso.value}, {"color", toml_vec3(iso.color)}, {"opacity", iso.opacity}});
    object.insert_or_assign("isosurfaces", std::move(isos));
    object.insert_or_assign("shading", shading);
    object.insert_or_assign("gradient_threshold", gradient_threshold);
    object.insert_or_assign("material", toml::table{{"ambient", material.ambient}, {"diffuse", material.diffuse},
                                                    {"specular", material.specular}, {"shininess", material.shininess}});
    if (integration) object.insert_or_assign(std::string(kIntegrationKey), std::string(integration_name(*integration)));
}

}  // namespace hexray
