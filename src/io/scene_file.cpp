#include "io/scene_file.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include "io/legend.h"
#include "io/object_readers.h"
#include "io/toml_table.h"

namespace hexray {
namespace {

int bounded_integer(const TomlTable& t, std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
    const std::int64_t v = t.integer(key, fallback);
    if (v < lo || v > hi)
        t.fail(key, "is " + std::to_string(v), "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v);
}

// `legend = true | false`, or a table of its placement (which shows it):
// `{ position = "right", size = 0.5, title = "" }`.
void read_legend(const TomlTable& t, ImageSettings& s) {
    s.legend_title = t.string("legend_title", s.legend_title);
    const toml::node* node = t.node("legend");
    if (!node || !node->is_table()) {
        s.legend = t.boolean("legend", s.legend);
        return;
    }
    const auto table = t.table("legend");
    table->allow_only({"position", "size", "title"});
    s.legend = true;
    s.legend_position = table->string("position", s.legend_position);
    if (!parse_legend_position(s.legend_position))
        table->fail("position", "is '" + s.legend_position + "'", std::string(kLegendPositionChoices));
    s.legend_size = table->number("size", s.legend_size);
    if (!(s.legend_size > 0.0 && s.legend_size <= 1.0))
        table->fail("size", "is " + std::to_string(s.legend_size), "a fraction of the image side in (0, 1]");
    s.legend_title = table->string("title", s.legend_title);
}

ImageSettings read_image_settings(const TomlTable& t) {
    t.allow_only({"width", "height", "samples_per_pixel", "background", "transparent_background", "legend",
                  "legend_title"});
    ImageSettings s;
    s.width = bounded_integer(t, "width", s.width, 1, kMaxImageSide);
    s.height = bounded_integer(t, "height", s.height, 1, kMaxImageSide);
    s.samples_per_pixel = bounded_integer(t, "samples_per_pixel", s.samples_per_pixel, 1, 4096);
    s.background = t.vec3("background", s.background);
    if (glm::any(glm::lessThan(s.background, glm::dvec3(0.0))))
        t.fail("background", "has a negative component", "components ≥ 0");
    s.transparent_background = t.boolean("transparent_background", s.transparent_background);
    read_legend(t, s);
    return s;
}

// Without an eye, the camera frames the scene's bounds: from a named view,
// turned by azimuth and elevation, brought closer by zoom.
CameraFraming read_framing(const TomlTable& t) {
    CameraFraming f;
    if (t.has("eye") || t.has("look_at")) {
        for (std::string_view key : {"view", "azimuth", "elevation", "zoom"})
            if (t.has(key)) t.fail(key, "frames the scene, which an eye or look_at places by hand", "one or the other");
    }
    f.view = t.string("view", f.view);
    if (!named_view(f.view)) t.fail("view", "is '" + f.view + "'", named_view_choices());
    f.azimuth = t.number("azimuth", f.azimuth);
    f.elevation = t.number("elevation", f.elevation);
    f.zoom = t.number("zoom", f.zoom);
    if (!(f.zoom > 0.0)) t.fail("zoom", "is " + std::to_string(f.zoom), "a positive factor");
    return f;
}

CameraSettings read_camera(const TomlTable& t) {
    t.allow_only({"projection", "eye", "look_at", "up", "fov", "view_height", "view", "azimuth", "elevation", "zoom"});
    CameraSettings c;
    const std::string projection = t.string("projection", "perspective");
    if (projection == "perspective") c.projection = Projection::perspective;
    else if (projection == "orthographic") c.projection = Projection::orthographic;
    else t.fail("projection", "is '" + projection + "'", "\"perspective\" or \"orthographic\"");
    c.eye = t.vec3("eye", c.eye);
    c.look_at = t.vec3("look_at", c.look_at);
    c.up = t.vec3("up", c.up);
    c.fov_degrees = t.number("fov", c.fov_degrees);
    c.view_height = t.number("view_height", c.view_height);
    // Each problem at the key that causes it.
    if (c.eye == c.look_at) t.fail("look_at", "is the eye's position", "a point other than eye");
    if (glm::length(glm::cross(c.look_at - c.eye, c.up)) == 0.0)
        t.fail("up", "is zero or parallel to the view direction", "a vector not parallel to look_at - eye");
    if (c.projection == Projection::perspective && !(c.fov_degrees > 0.0 && c.fov_degrees < 180.0))
        t.fail("fov", "is " + std::to_string(c.fov_degrees), "degrees strictly between 0 and 180");
    if (c.projection == Projection::orthographic && !(c.view_height > 0.0))
        t.fail("view_height", "is " + std::to_string(c.view_height), "a positive height");
    try {
        Camera(c, 1, 1);  // whatever the checks above missed
    } catch (const std::invalid_argument& e) {
        throw InputError(t.location(), "[camera] describes no camera: " + std::string(e.what()));
    }
    return c;
}

RenderSettings read_render_settings(const TomlTable& t) {
    t.allow_only({"opacity_threshold", "step", "step_scale", "adaptive_tolerance", kIntegrationKey});
    RenderSettings r;
    r.opacity_threshold = t.number("opacity_threshold", r.opacity_threshold);
    if (!(r.opacity_threshold > 0.0 && r.opacity_threshold <= 1.0))
        t.fail("opacity_threshold", "is " + std::to_string(r.opacity_threshold), "a number in (0, 1]");
    r.step = t.number("step", r.step);
    if (t.has("step") && !(r.step > 0.0)) t.fail("step", "is not positive", "a positive length");
    r.step_scale = t.number("step_scale", r.step_scale);
    if (!(r.step_scale >= 1.0 / 1024.0 && r.step_scale <= 1024.0))
        t.fail("step_scale", "is " + std::to_string(r.step_scale), "a factor from 1/1024 to 1024");
    r.adaptive_tolerance = t.number("adaptive_tolerance", r.adaptive_tolerance);
    if (!(r.adaptive_tolerance >= 0.0 && r.adaptive_tolerance <= 1.0))
        t.fail("adaptive_tolerance", "is " + std::to_string(r.adaptive_tolerance), "a number in [0, 1] (0: every pixel traced)");
    if (t.has(kIntegrationKey)) r.integration = read_integration(t);
    return r;
}

Light read_light(const TomlTable& t) {
    Light light;
    const std::string type = t.string("type");
    if (type == "directional") {
        t.allow_only({"type", "direction", "intensity", "color"});
        light.type = Light::Type::directional;
        light.direction = t.vec3("direction", light.direction);
        if (glm::length(light.direction) == 0.0) t.fail("direction", "is zero", "a non-zero vector");
    } else if (type == "point") {
        t.allow_only({"type", "position", "intensity", "color"});
        light.type = Light::Type::point;
        light.position = t.vec3("position");
    } else if (type == "ambient") {
        t.allow_only({"type", "intensity", "color"});
        light.type = Light::Type::ambient;
    } else {
        t.fail("type", "is '" + type + "'", "\"directional\", \"point\" or \"ambient\"");
    }
    light.intensity = t.number("intensity", light.intensity);
    if (light.intensity < 0.0) t.fail("intensity", "is negative", "a number ≥ 0");
    light.color = t.vec3("color", light.color);
    if (glm::any(glm::lessThan(light.color, glm::dvec3(0.0)))) t.fail("color", "has a negative component", "components ≥ 0");
    return light;
}

std::unique_ptr<ObjectDescription> parse_object(const TomlTable& t, const std::filesystem::path& folder) {
    const std::string type = t.string("type");
    if (type == "mesh") return parse_mesh_object(t, folder);
    if (type == "rectilinear_volume") return parse_rectilinear_volume_object(t, folder);
    if (type == "curvilinear_volume") return parse_curvilinear_volume_object(t, folder);
    if (type == "octree_volume") return parse_octree_volume_object(t, folder);
    if (type == "grid_surface") return parse_grid_surface_object(t, folder);
    t.fail("type", "object type '" + type + "' is not supported",
           "\"mesh\", \"rectilinear_volume\", \"curvilinear_volume\", \"octree_volume\" or \"grid_surface\"");
}

// Calls `read` on each table of the array of tables `key` ([[key]]).
template <typename Read>
void for_each_table(const TomlTable& root, std::string_view key, Read&& read) {
    const toml::node* node = root.node(key);
    if (!node) return;
    const toml::array* array = node->as_array();
    if (array && array->empty()) return;  // `light = []`: asks for none
    if (!array || !array->is_array_of_tables())
        root.fail_at(*node, key, "is " + describe_type(*node), "[[" + std::string(key) + "]] tables");
    int index = 0;
    for (const toml::node& element : *array)
        read(TomlTable(*element.as_table(), root.file(), "[[" + std::string(key) + "]] #" + std::to_string(++index)));
}

// --- Printing back, every default filled in. ---

// TOML text for a value: numbers in the fewest digits that read back the
// same (toml++'s own writer gives 17), tables inline.
std::string toml_text(const toml::node& node) {
    if (const auto* d = node.as_floating_point()) {
        const double v = d->get();
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, v).ptr;
        std::string out(text, end);
        if (out.find_first_of(".en") == std::string::npos) out += ".0";  // 1.0, not the integer 1
        return out;
    }
    if (const toml::array* array = node.as_array()) {
        std::string out = "[";
        for (const toml::node& e : *array) out += (out.size() > 1 ? ", " : "") + toml_text(e);
        return out + "]";
    }
    if (const toml::table* table = node.as_table()) {
        std::string out = "{";
        for (auto&& [k, v] : *table) out += (out.size() > 1 ? ", " : " ") + std::string(k.str()) + " = " + toml_text(v);
        return out + (out.size() > 1 ? " }" : "}");
    }
    std::ostringstream out;  // strings, integers, booleans as toml++ writes them
    node.visit([&](const auto& value) { out << value; });
    return out.str();
}

// A [header] or [[header]] section, `type` first.
void write_section(std::string& out, const std::string& header, const toml::table& table) {
    out += header + "\n";
    if (const toml::node* type = table.get("type")) out += "type = " + toml_text(*type) + "\n";
    for (auto&& [k, v] : table)
        if (k.str() != "type") out += std::string(k.str()) + " = " + toml_text(v) + "\n";
    out += "\n";
}

toml::table print_image(const ImageSettings& s) {
    toml::table t{{"width", s.width},
                  {"height", s.height},
                  {"samples_per_pixel", s.samples_per_pixel},
                  {"background", toml_vec3(s.background)},
                  {"transparent_background", s.transparent_background}};
    if (s.legend)
        t.insert("legend", toml::table{{"position", s.legend_position}, {"size", s.legend_size}, {"title", s.legend_title}});
    else
        t.insert("legend", false);
    return t;
}

toml::table print_camera(const CameraSettings& c, const std::optional<CameraFraming>& framing) {
    toml::table t{{"projection", c.projection == Projection::perspective ? "perspective" : "orthographic"},
                  {"fov", c.fov_degrees},
                  {"view_height", c.view_height}};
    if (framing) {
        t.insert("view", framing->view);
        t.insert("azimuth", framing->azimuth);
        t.insert("elevation", framing->elevation);
        t.insert("zoom", framing->zoom);
    } else {
        t.insert("eye", toml_vec3(c.eye));
        t.insert("look_at", toml_vec3(c.look_at));
        t.insert("up", toml_vec3(c.up));
    }
    return t;
}

toml::table print_render(const RenderSettings& r) {
    toml::table t{{"opacity_threshold", r.opacity_threshold},
                  {"step_scale", r.step_scale},
                  {"adaptive_tolerance", r.adaptive_tolerance},
                  {kIntegrationKey, std::string(integration_name(r.integration))}};
    if (r.step > 0.0) t.insert("step", r.step);  // none: the volumes' own
    return t;
}

toml::table print_light(const Light& light) {
    toml::table t{{"intensity", light.intensity}, {"color", toml_vec3(light.color)}};
    if (light.type == Light::Type::directional) {
        t.insert("type", "directional");
        t.insert("direction", toml_vec3(light.direction));
    } else if (light.type == Light::Type::point) {
        t.insert("type", "point");
        t.insert("position", toml_vec3(light.position));
    } else {
        t.insert("type", "ambient");
    }
    return t;
}

}  // namespace

SceneDescription parse_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
    SceneDescription scene;
    scene.source = path;
    scene.document = std::make_unique<toml::table>(parse_toml_file(path));
    apply_scene_overrides(*scene.document, overrides);
    const TomlTable root(*scene.document, path, "the scene");
    root.allow_only({"image", "camera", "render", "light", "object"});

    if (auto t = root.table("image")) scene.image = read_image_settings(*t);
    const auto camera = root.table("camera");
    if (camera) scene.camera = read_camera(*camera);
    // No eye given: `hexray render` frames the scene's bounds.
    if (!camera) scene.framing = CameraFraming{};
    else if (!camera->has("eye") && !camera->has("look_at")) scene.framing = read_framing(*camera);
    else read_framing(*camera);  // only to refuse framing keys beside an eye
    if (auto t = root.table("render")) scene.render = read_render_settings(*t);
    for_each_table(root, "light", [&](const TomlTable& t) { scene.lights.push_back(read_light(t)); });
    scene.default_lights = !root.has("light");
    if (scene.default_lights) scene.lights = default_lights(scene.camera);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    for_each_table(root, "object", [&](const TomlTable& t) { scene.objects.push_back(parse_object(t, folder)); });
    return scene;
}

Scene build_scene(const SceneDescription& description) {
    Scene scene;
    scene.source = description.source;
    scene.image = description.image;
    scene.camera = description.camera;
    scene.framing = description.framing;
    scene.render = description.render;
    scene.lights = description.lights;
    scene.default_lights = description.default_lights;
    for (const auto& object : description.objects) object->build(scene.objects, scene.warnings);
    return scene;
}

Scene read_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
    return build_scene(parse_scene(path, overrides));
}

// A scene without [[light]] gets a headlight that follows the camera (placed
// after the objects are loaded, when framed): printing its direction now
// would fix it, so the printed scene says what it gets instead.
std::string default_lights_comment(const CameraSettings& camera) {
    const std::vector<Light> lights = default_lights(camera);
    std::string text = "# no [[light]]: a headlight along the view and an ambient light, intensities";
    for (const Light& light : lights) text += " " + toml_text(toml::value<double>(light.intensity));
    return text + "\n\n";
}

std::string print_scene(const SceneDescription& description) {
    std::string out = "# " + description.source.string() + " as hexray reads it, every default filled in\n\n";
    if (description.lights.empty()) out += "light = []  # no lights\n\n";  // a root key: before any [table]
    write_section(out, "[image]", print_image(description.image));
    write_section(out, "[camera]", print_camera(description.camera, description.framing));
    write_section(out, "[render]", print_render(description.render));
    if (description.default_lights) out += default_lights_comment(description.camera);
    else
        for (const Light& light : description.lights) write_section(out, "[[light]]", print_light(light));
    for (const auto& object : description.objects) write_section(out, "[[object]]", object->to_toml());
    return out;
}

void estimate_objects_memory(const SceneDescription& description, MemoryEstimate& estimate) {
    for (const auto& object : description.objects) object->estimate_memory(estimate);
}

}  // namespace hexray
