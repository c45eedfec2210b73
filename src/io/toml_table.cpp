#include "io/toml_table.h"

#include <fstream>
#include <sstream>

#include "io/scene_overrides.h"

namespace hexray {

std::string describe_type(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a float";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        case toml::node_type::date:
        case toml::node_type::time:
        case toml::node_type::date_time: return "a date or time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

toml::table parse_toml_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(SourceLocation(path), "cannot open: no such file", "a TOML scene file");
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(SourceLocation(path), "cannot read the file");
    try {
        return toml::parse(text.str(), path.string());
    } catch (const toml::parse_error& e) {
        throw InputError(SourceLocation(path, e.source().begin.line, e.source().begin.column),
                         "TOML syntax error: " + std::string(e.description()));
    }
}

TomlTable::TomlTable(const toml::table& table, std::filesystem::path file, std::string name)
    : table_(&table), file_(std::move(file)), name_(std::move(name)) {}

SourceLocation TomlTable::locate(const toml::source_region& region) const {
    // A value given with --set is located at the option that gave it.
    if (is_override_source(region)) return SourceLocation(*region.path);
    if (region.begin.line == 0) return SourceLocation(file_);
    return SourceLocation(file_, region.begin.line, region.begin.column);
}

SourceLocation TomlTable::location_of(std::string_view key) const {
    if (from_command_line(key)) return locate(table_->get(key)->source());
    for (auto&& [k, v] : *table_)
        if (k.str() == key) return locate(k.source());
    return location();
}

std::vector<std::string> TomlTable::keys() const {
    std::vector<std::string> out;
    for (auto&& [k, v] : *table_) out.emplace_back(k.str());
    return out;
}

bool TomlTable::from_command_line(std::string_view key) const {
    const toml::node* n = table_->get(key);
    return n && is_override_source(n->source());
}

void TomlTable::fail(std::string_view key, const std::string& what, const std::string& expected) const {
    throw InputError(location_of(key), "key '" + std::string(key) + "' in " + name_ + ": " + what, expected);
}

void TomlTable::fail_at(const toml::node& node, std::string_view key, const std::string& what,
                        const std::string& expected) const {
    const SourceLocation where = node.source().begin.line ? locate(node.source()) : location_of(key);
    throw InputError(where, "key '" + std::string(key) + "' in " + name_ + ": " + what, expected);
}

void TomlTable::allow_only(std::initializer_list<std::string_view> known) const {
    allow_only(std::span<const std::string_view>(known.begin(), known.size()));
}

void TomlTable::allow_only(std::span<const std::string_view> known) const {
    for (auto&& [k, v] : *table_) {
        bool found = false;
        for (std::string_view name : known) found = found || k.str() == name;
        if (found) continue;
        std::string list;
        for (std::string_view name : known) list += (list.empty() ? "" : ", ") + std::string(name);
        throw InputError(location_of(k.str()), "unknown key '" + std::string(k.str()) + "' in " + name_,
                         "one of: " + list);
    }
}

const toml::node& TomlTable::require(std::string_view key, std::string_view expected) const {
    const toml::node* n = table_->get(key);
    if (!n)
        throw InputError(location(), name_ + " has no key '" + std::string(key) + "'",
                         std::string(key) + " = " + std::string(expected));
    return *n;
}

double TomlTable::number_of(const toml::node& node, std::string_view key) const {
    if (!node.is_number()) fail_at(node, key, "is " + describe_type(node), "a number");
    const double value = *node.value<double>();
    if (!std::isfinite(value)) fail_at(node, key, "is not finite", "a finite number");
    return value;
}

std::vector<double> TomlTable::numbers_of(const toml::node& node, std::string_view key, std::size_t count) const {
    const std::string expected = "an array of " + std::to_string(count) + " numbers";
    const toml::array* array = node.as_array();
    if (!array) fail_at(node, key, "is " + describe_type(node), expected);
    if (array->size() != count)
        fail_at(node, key, "has " + std::to_string(array->size()) + " elements", expected);
    std::vector<double> values;
    for (const toml::node& element : *array) values.push_back(number_of(element, key));
    return values;
}

double TomlTable::number(std::string_view key) const { return number_of(require(key, "<number>"), key); }
double TomlTable::number(std::string_view key, double fallback) const {
    const toml::node* n = node(key);
    return n ? number_of(*n, key) : fallback;
}

std::int64_t TomlTable::integer(std::string_view key) const {
    const toml::node& n = require(key, "<integer>");
    if (!n.is_integer()) fail_at(n, key, "is " + describe_type(n), "an integer");
    return *n.value<std::int64_t>();
}
std::int64_t TomlTable::integer(std::string_view key, std::int64_t fallback) const {
    return has(key) ? integer(key) : fallback;
}

bool TomlTable::boolean(std::string_view key, bool fallback) const {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail_at(*n, key, "is " + describe_type(*n), "true or false");
    return *n->value<bool>();
}

std::string TomlTable::string(std::string_view key) const {
    const toml::node& n = require(key, "\"...\"");
    if (!n.is_string()) fail_at(n, key, "is " + describe_type(n), "a string");
    return *n.value<std::string>();
}
std::string TomlTable::string(std::string_view key, std::string_view fallback) const {
    return has(key) ? string(key) : std::string(fallback);
}

glm::dvec3 TomlTable::vec3(std::string_view key) const {
    const auto v = numbers_of(require(key, "[x, y, z]"), key, 3);
    return {v[0], v[1], v[2]};
}
glm::dvec3 TomlTable::vec3(std::string_view key, const glm::dvec3& fallback) const {
    return has(key) ? vec3(key) : fallback;
}
glm::dvec2 TomlTable::vec2(std::string_view key, const glm::dvec2& fallback) const {
    const toml::node* n = node(key);
    if (!n) return fallback;
    const auto v = numbers_of(*n, key, 2);
    return {v[0], v[1]};
}

std::optional<TomlTable> TomlTable::table(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail_at(*n, key, "is " + describe_type(*n), "a table");
    // Inside a table named by its header ("[[object]] #2") a sub-table is
    // "[[object]] #2.transform"; inside the root, named by a description ("the
    // scene"), it is called by its own header: "[camera]".
    const std::string child =
        name_.starts_with('[') ? name_ + "." + std::string(key) : "[" + std::string(key) + "]";
    return TomlTable(*n->as_table(), file_, child);
}

}  // namespace hexray
