#include "io/scene_overrides.h"

#include <charconv>
#include <cstdio>

#include "core/error.h"

namespace hexray {
namespace {

std::vector<std::string> split_key(const std::string& key) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        parts.push_back(key.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return parts;
}

std::optional<std::size_t> as_index(const std::string& part) {
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), index);
    if (error != std::errc() || end != part.data() + part.size()) return std::nullopt;
    return index;
}

constexpr std::string_view kOverrideSource = "--set ";

// TOML's basic string holding `text` exactly.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", c);
            out += escape;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

// VALUE as TOML where it parses as one, else as a string; its nodes' source
// is the option, "--set KEY".
toml::table value_holder(const SceneOverride& o) {
    const std::string source = std::string(kOverrideSource) + o.key;
    try {
        return toml::parse("v = " + o.value, source);
    } catch (const toml::parse_error&) {
        try {
            return toml::parse("v = " + quoted(o.value), source);
        } catch (const toml::parse_error& e) {  // not UTF-8, say
            throw InputError(SourceLocation("--set " + o.key), std::string(e.description()), "a TOML value or UTF-8 text");
        }
    }
}

[[noreturn]] void fail(const SceneOverride& o, const std::string& what) {
    throw InputError("--set " + o.key + "=" + o.value + ": " + what);
}

void apply(toml::table& document, const SceneOverride& o) {
    const auto parts = split_key(o.key);
    toml::node* node = &document;
    for (std::size_t p = 0; p + 1 < parts.size(); ++p) {
        if (toml::table* t = node->as_table()) {
            if (!t->contains(parts[p])) t->insert(parts[p], toml::table{});
            node = t->get(parts[p]);
        } else if (toml::array* a = node->as_array()) {
            const auto index = as_index(parts[p]);
            if (!index || *index >= a->size())
                fail(o, "'" + parts[p] + "' is not an index of the " + std::to_string(a->size()) + " entries there");
            node = a->get(*index);
        } else {
            fail(o, "'" + parts[p - 1] + "' is not a table");
        }
    }
    toml::table* parent = node->as_table();
    if (!parent) fail(o, "the key's parent is not a table");
    toml::table holder = value_holder(o);
    // Moved, not copied: a moved node keeps its source ("--set KEY"), a copy none.
    parent->insert_or_assign(parts.back(), std::move(*holder.get("v")));
}

}  // namespace

bool is_override_source(const toml::source_region& region) {
    return region.path && region.path->starts_with(kOverrideSource);
}

SceneOverride parse_scene_override(const std::string& text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + text + ": expected KEY=VALUE, e.g. object.0.grid=/data/fin.xyz");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

void apply_scene_overrides(toml::table& document, const std::vector<SceneOverride>& overrides) {
    for (const SceneOverride& o : overrides) {
        for (const auto& part : split_key(o.key))
            if (part.empty()) fail(o, "the key has an empty part");
        apply(document, o);
    }
}

}  // namespace hexray
