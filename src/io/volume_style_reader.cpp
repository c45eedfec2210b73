// The look of a volume, shared by every volume object type: its transfer
// function (four forms), isosurfaces, gradient shading and material.

#include <array>
#include <stdexcept>

#include "io/colormap_file.h"
#include "io/object_readers.h"

namespace hexray {
namespace {

constexpr std::array<std::string_view, 6> kStyleKeys = {"transfer", "isosurfaces",         "shading",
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

// ParaView's colour presets with opacity points of our own.
TransferFunction read_colormap_transfer(const TomlTable& t, double unit, const std::filesystem::path& folder) {
    t.allow_only({"colormap", "name", "opacity", "opacity_unit"});
    std::vector<ColorPoint> colors = read_paraview_colormap(resolve_existing_file(t, "colormap", folder), t.string("name", ""));
    std::vector<OpacityPoint> opacities;
    for (const auto& r : rows_of(t, "opacity", 2)) {
        if (!(r[1] >= 0.0 && r[1] <= 1.0)) t.fail("opacity", "has an opacity outside [0, 1]", "0 ≤ opacity ≤ 1");
        opacities.push_back({r[0], r[1]});
    }
    return TransferFunction(std::move(colors), std::move(opacities), unit);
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
    if (t.has("colormap")) {
        style.fixed = read_colormap_transfer(t, unit, folder);
    } else if (t.has("points")) {
        style.fixed = read_points_transfer(t, unit);
    } else if (t.has("shells")) {
        t.allow_only({"shells", "opacity_unit"});
        try {
            style.fixed = make_shell_transfer(read_shells(t), unit);
        } catch (const std::invalid_argument& e) {
            t.fail("shells", e.what());
        }
    } else {
        t.allow_only({"preset", "range", "opacity_unit"});
        style.preset = t.string("preset", "paper");
        if (style.preset != "paper") t.fail("preset", "is '" + style.preset + "'", "\"paper\"");
        style.range = read_range(t);
    }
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
    if (!transfer.fixed) transfer.keys.insert_or_assign("preset", transfer.preset);
    transfer.keys.insert_or_assign("opacity_unit", transfer.opacity_unit);
    return transfer;
}

TransferFunction TransferDescription::build(double field_min, double field_max) const {
    if (fixed) return *fixed;
    const auto [lo, hi] = range.value_or(std::pair{field_min, field_max < field_min ? field_min : field_max});
    return TransferFunction::paper(lo, hi > lo ? hi : lo + 1.0, opacity_unit);
}

VolumeStyleDescription read_volume_style(const TomlTable& object, const std::filesystem::path& scene_folder) {
    VolumeStyleDescription style;
    style.transfer = read_transfer(object, "transfer", scene_folder);
    style.isosurfaces = read_isosurfaces(object);
    style.shading = object.boolean("shading", style.shading);
    style.gradient_threshold = object.number("gradient_threshold", style.gradient_threshold);
    if (style.gradient_threshold < 0.0) object.fail("gradient_threshold", "is negative", "a number ≥ 0");
    style.material = read_material(object);
    if (object.has(kIntegrationKey)) style.integration = read_integration(object);
    return style;
}

VolumeStyle VolumeStyleDescription::build(double field_min, double field_max) const {
    VolumeStyle style;
    style.transfer = transfer.build(field_min, field_max);
    style.isosurfaces = isosurfaces;
    style.shading = shading;
    style.gradient_threshold = gradient_threshold;
    style.material = material;
    style.integration = integration;
    return style;
}

void VolumeStyleDescription::print(toml::table& object) const {
    object.insert_or_assign("transfer", transfer.keys);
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
