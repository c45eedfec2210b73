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

std::pair<double, double> read_range(const TomlTable& t, double lo, double hi) {
    if (!t.has("range")) return {lo, hi < lo ? lo : hi};
    const auto r = t.numbers_of(*t.node("range"), "range", 2);
    if (!(r[1] > r[0])) t.fail("range", "is not increasing", "[lo, hi] with lo < hi");
    return {r[0], r[1]};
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

// `opacity = [[value, opacity], ...]` in the field's values, or else
// ParaView's default: a ramp from 0 at lo to 1 at hi.
std::vector<OpacityPoint> read_opacity_points(const TomlTable& t, double lo, double hi) {
    if (!t.has("opacity")) return {{lo, 0.0}, {hi, 1.0}};
    std::vector<OpacityPoint> opacities;
    for (const auto& r : rows_of(t, "opacity", 2)) {
        if (!(r[1] >= 0.0 && r[1] <= 1.0)) t.fail("opacity", "has an opacity outside [0, 1]", "0 ≤ opacity ≤ 1");
        opacities.push_back({r[0], r[1]});
    }
    return opacities;
}

// A colour map stretched over the range, as ParaView applies a preset: a
// built-in one (`preset`, hexray render --list-presets) or one from a
// ParaView JSON preset file (`colormap`, `name`). Their colours are sRGB
// display values, decoded to the linear colours the renderer mixes.
TransferFunction read_colormap_transfer(const TomlTable& t, double field_min, double field_max, double unit,
                                        const std::filesystem::path& folder) {
    t.allow_only({"preset", "colormap", "name", "range", "opacity", "opacity_unit"});
    std::vector<ColorPoint> points;
    if (t.has("colormap")) {
        points = read_paraview_colormap(resolve_existing_file(t, "colormap", folder), t.string("name", ""));
    } else {
        if (t.has("name")) t.fail("name", "applies to a colormap file", "colormap = \"presets.json\"");
        const std::string name = t.string("preset", "paper");
        const ColormapPreset* preset = find_colormap_preset(name);
        if (!preset) t.fail("preset", "is '" + name + "'", colormap_preset_choices());
        points = preset->points;
    }
    auto [lo, hi] = read_range(t, field_min, field_max);
    if (!(hi > lo)) hi = lo + 1.0;
    return TransferFunction(stretch_colors(points, lo, hi, true), read_opacity_points(t, lo, hi), unit);
}

TransferFunction read_transfer_table(const TomlTable& t, double field_min, double field_max,
                                     const std::filesystem::path& folder) {
    const int forms = int(t.has("preset")) + int(t.has("points")) + int(t.has("shells")) + int(t.has("colormap"));
    if (forms > 1)
        throw InputError(t.location(), t.name() + " mixes transfer-function forms",
                         "one of preset, points, shells or colormap");
    const double unit = t.number("opacity_unit", 1.0);
    if (!(unit > 0.0)) t.fail("opacity_unit", "is not positive", "a positive length");
    if (t.has("points")) {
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
    if (t.has("shells")) {
        t.allow_only({"shells", "opacity_unit"});
        try {
            return make_shell_transfer(read_shells(t), unit);
        } catch (const std::invalid_argument& e) {
            t.fail("shells", e.what());
        }
    }
    return read_colormap_transfer(t, field_min, field_max, unit, folder);
}

// The colour field's map: `color_transfer` (any form; only its colours are
// used), by default the transfer function's colour map stretched over the
// colour field's range.
TransferFunction with_color_field(const TomlTable& object, const TransferFunction& transfer,
                                  const StyleFields& fields, const std::filesystem::path& folder) {
    std::vector<ColorPoint> colors;
    if (const auto t = object.table("color_transfer")) {
        try {
            colors = read_transfer_table(*t, fields.color_min, fields.color_max, folder).color_points();
        } catch (const std::invalid_argument& e) {
            object.fail("color_transfer", e.what());
        }
    } else {
        const double hi = fields.color_max > fields.color_min ? fields.color_max : fields.color_min + 1.0;
        colors = stretch_colors(transfer.color_points(), fields.color_min, hi, false);
    }
    return TransferFunction::with_color_map(transfer, std::move(colors));
}

std::vector<Isosurface> read_isosurfaces(const TomlTable& object) {
    const toml::node* node = object.node("isosurfaces");
    if (!node) return {};
    const toml::array* array = node->as_array();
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

VolumeStyle read_volume_style(const TomlTable& object, const StyleFields& fields,
                              const std::filesystem::path& scene_folder) {
    VolumeStyle style;
    const double field_max = fields.field_max > fields.field_min ? fields.field_max : fields.field_min + 1.0;
    if (const auto t = object.table("transfer")) {
        try {
            style.transfer = read_transfer_table(*t, fields.field_min, field_max, scene_folder);
        } catch (const std::invalid_argument& e) {
            object.fail("transfer", e.what());
        }
    } else {
        style.transfer = TransferFunction::paper(fields.field_min, field_max);
    }
    if (object.has("color_transfer") && fields.color_field.empty())
        object.fail("color_transfer", "applies only with a color_field", "color_field = \"NAME\"");
    if (!fields.color_field.empty()) style.transfer = with_color_field(object, style.transfer, fields, scene_folder);
    style.colors_field = fields.color_field.empty() ? fields.field : fields.color_field;
    style.isosurfaces = read_isosurfaces(object);
    style.shading = object.boolean("shading", style.shading);
    style.gradient_threshold = object.number("gradient_threshold", style.gradient_threshold);
    if (style.gradient_threshold < 0.0) object.fail("gradient_threshold", "is negative", "a number ≥ 0");
    style.material = read_material(object);
    if (object.has(kIntegrationKey)) style.integration = read_integration(object);
    return style;
}

}  // namespace hexray
