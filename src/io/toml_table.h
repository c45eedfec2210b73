#pragma once
// Typed, located access to one table of a TOML file (toml++). Every failure
// is an InputError naming the file, line and column, the key and what was
// expected; a table can check that it holds no key it does not know.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <toml++/toml.h>

#include "core/error.h"

namespace hexray {

class TomlTable {
public:
    /// `name` is how messages call the table: "[camera]", "[[object]] #2", or
    /// a description ("the scene") for the root, whose sub-tables are then
    /// called by their headers ("[camera]").
    TomlTable(const toml::table& table, std::filesystem::path file, std::string name);

    /// Throws for the first key not in `known`, listing the known ones.
    void allow_only(std::initializer_list<std::string_view> known) const;
    void allow_only(std::span<const std::string_view> known) const;

    bool has(std::string_view key) const { return table_->contains(key); }
    /// Its keys (in key order, as toml++ keeps them).
    std::vector<std::string> keys() const;
    /// Whether the value of `key` was given on the command line (`--set`,
    /// io/scene_overrides.h) rather than written in the file.
    bool from_command_line(std::string_view key) const;
    const std::string& name() const { return name_; }
    const std::filesystem::path& file() const { return file_; }

    double number(std::string_view key) const;
    double number(std::string_view key, double fallback) const;
    std::int64_t integer(std::string_view key) const;
    std::int64_t integer(std::string_view key, std::int64_t fallback) const;
    bool boolean(std::string_view key, bool fallback) const;
    std::string string(std::string_view key) const;
    std::string string(std::string_view key, std::string_view fallback) const;
    glm::dvec3 vec3(std::string_view key) const;
    glm::dvec3 vec3(std::string_view key, const glm::dvec3& fallback) const;
    glm::dvec2 vec2(std::string_view key, const glm::dvec2& fallback) const;

    /// The sub-table `key`, if present (and an error if it is not a table).
    std::optional<TomlTable> table(std::string_view key) const;
    /// The node under `key`, or nullptr.
    const toml::node* node(std::string_view key) const { return table_->get(key); }

    /// An error at `key` (or at the table when the key is absent).
    [[noreturn]] void fail(std::string_view key, const std::string& what, const std::string& expected = {}) const;
    /// An error at a node inside this table's value of `key`.
    [[noreturn]] void fail_at(const toml::node& node, std::string_view key, const std::string& what,
                              const std::string& expected = {}) const;

    SourceLocation location() const { return locate(table_->source()); }
    SourceLocation location_of(std::string_view key) const;

    /// Reads a node as a number, or fails naming `key`.
    double number_of(const toml::node& node, std::string_view key) const;
    /// Reads a node as an array of exactly N numbers, or fails naming `key`.
    std::vector<double> numbers_of(const toml::node& node, std::string_view key, std::size_t count) const;

private:
    SourceLocation locate(const toml::source_region& region) const;
    const toml::node& require(std::string_view key, std::string_view expected) const;

    const toml::table* table_;
    std::filesystem::path file_;
    std::string name_;
};

/// "a string", "an integer", ... for messages.
std::string describe_type(const toml::node& node);

/// Parses a TOML file; a syntax error becomes an InputError at its place.
toml::table parse_toml_file(const std::filesystem::path& path);

}  // namespace hexray
