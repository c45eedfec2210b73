#include "io/scene_file.h"

#include <stdexcept>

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

ImageSettings read_image_settings(const TomlTable& t) {
    t.allow_only({"width", "height", "samples_per_pixel", "background", "legend", "legend_title"});
    ImageSettings s;
    s.width = bounded_integer(t, "width", s.width, 1, kMaxImageSide);
    s.height = bounded_integer(t, "height", s.height, 1, kMaxImageSide);
    s.samples_per_pixel = bounded_integer(t, "samples_per_pixel", s.samples_per_pixel, 1, 4096);
    s.background = t.vec3("background", s.background);
    if (glm::any(glm::lessThan(s.background, glm::dvec3(0.0))))
        t.fail("background", "has a negative component", "components ≥ 0");
    s.legend = t.boolean("legend", s.legend);
    s.legend_title = t.string("legend_title", s.legend_title);
    return s;
}

CameraSettings read_camera(const TomlTable& t) {
    t.allow_only({"projection", "eye", "look_at", "up", "fov", "view_height"});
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

// One [[object]] may make several renderables (a multi-block grid).
void read_object(const TomlTable& t, const std::filesystem::path& folder,
                 std::vector<std::unique_ptr<Renderable>>& objects) {
    const std::string type = t.string("type");
    if (type == "mesh") return objects.push_back(read_mesh_object(t, folder));
    if (type == "rectilinear_volume") return objects.push_back(read_rectilinear_volume_object(t, folder));
    if (type == "curvilinear_volume") {
        for (auto& volume : read_curvilinear_volume_objects(t, folder)) objects.push_back(std::move(volume));
        return;
    }
    t.fail("type", "object type '" + type + "' is not supported",
           "\"mesh\", \"rectilinear_volume\" or \"curvilinear_volume\"");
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

}  // namespace

Scene read_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
    toml::table document = parse_toml_file(path);
    apply_scene_overrides(document, overrides);
    const TomlTable root(document, path, "the scene");
    root.allow_only({"image", "camera", "render", "light", "object"});

    Scene scene;
    scene.source = path;
    if (auto t = root.table("image")) scene.image = read_image_settings(*t);
    if (auto t = root.table("camera")) scene.camera = read_camera(*t);
    // No eye given: `hexray render` frames the scene's bounds.
    const auto camera_table = root.table("camera");
    if (!camera_table || (!camera_table->has("eye") && !camera_table->has("look_at"))) scene.framing = CameraFraming{};
    if (auto t = root.table("render")) scene.render = read_render_settings(*t);
    for_each_table(root, "light", [&](const TomlTable& t) { scene.lights.push_back(read_light(t)); });
    scene.default_lights = !root.has("light");
    if (scene.default_lights) scene.lights = default_lights(scene.camera);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    for_each_table(root, "object", [&](const TomlTable& t) { read_object(t, folder, scene.objects); });
    return scene;
}

}  // namespace hexray
