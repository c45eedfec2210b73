#include <stdexcept>

#include "io/object_readers.h"

namespace hexray {
namespace {

constexpr std::string_view kTransformKey = "transform";

Transform read_scale(const TomlTable& owner, const toml::node& node) {
    if (node.is_number()) {
        const double s = owner.number_of(node, kTransformKey);
        return Transform::scale(glm::dvec3(s));
    }
    const auto v = owner.numbers_of(node, kTransformKey, 3);
    return Transform::scale({v[0], v[1], v[2]});
}

Transform read_rotate(const TomlTable& owner, const toml::node& node) {
    const toml::table* table = node.as_table();
    if (!table) owner.fail_at(node, kTransformKey, "rotate is " + describe_type(node), "rotate = { axis = [x, y, z], angle = degrees }");
    const TomlTable rotate(*table, owner.file(), owner.name() + ".transform.rotate");
    rotate.allow_only({"axis", "angle"});
    return Transform::rotate(rotate.vec3("axis"), rotate.number("angle"));
}

Transform read_translate(const TomlTable& owner, const toml::node& node) {
    const auto v = owner.numbers_of(node, kTransformKey, 3);
    return Transform::translate({v[0], v[1], v[2]});
}

// One step: a node under the name scale, rotate or translate.
Transform read_step(const TomlTable& owner, std::string_view name, const toml::node& node) {
    if (name == "scale") return read_scale(owner, node);
    if (name == "rotate") return read_rotate(owner, node);
    if (name == "translate") return read_translate(owner, node);
    owner.fail_at(node, kTransformKey, "unknown step '" + std::string(name) + "'", "scale, rotate or translate");
}

Transform read_transform_table(const TomlTable& owner, const toml::table& table) {
    const TomlTable steps(table, owner.file(), owner.name() + ".transform");
    steps.allow_only({"scale", "rotate", "translate"});
    Transform result;
    for (std::string_view name : {"scale", "rotate", "translate"})
        if (const toml::node* n = steps.node(name)) result = result.then(read_step(owner, name, *n));
    return result;
}

Transform read_transform_array(const TomlTable& owner, const toml::array& array) {
    Transform result;
    for (const toml::node& element : array) {
        const toml::table* step = element.as_table();
        if (!step || step->size() != 1)
            owner.fail_at(element, kTransformKey, "a step must be a table with one key",
                          "{ translate = [...] }, { rotate = {...} } or { scale = ... }");
        for (auto&& [name, value] : *step) result = result.then(read_step(owner, name.str(), value));
    }
    return result;
}

}  // namespace

Transform read_transform(const TomlTable& object) {
    const toml::node* node = object.node(kTransformKey);
    if (!node) return Transform();
    try {
        if (const toml::table* table = node->as_table()) return read_transform_table(object, *table);
        if (const toml::array* array = node->as_array()) return read_transform_array(object, *array);
    } catch (const std::invalid_argument& e) {  // a singular scale, a zero axis
        object.fail(kTransformKey, e.what());
    }
    object.fail_at(*node, kTransformKey, "is " + describe_type(*node), "a table or an array of steps");
}

}  // namespace hexray

namespace hexray {

void print_transform(const TomlTable& object, toml::table& out) {
    const toml::node* node = object.node("transform");
    if (!node) {
        out.insert_or_assign("transform", toml::table{});  // identity
        return;
    }
    if (const toml::table* table = node->as_table()) out.insert_or_assign("transform", *table);
    else if (const toml::array* array = node->as_array()) out.insert_or_assign("transform", *array);
}

}  // namespace hexray
