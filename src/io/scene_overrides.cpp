#include "io/scene_overrides.h"

#include <charconv>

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

// VALUE as TOML where it parses as one, else as a string.
toml::table value_holder(const std::string& value) {
    try {
        return toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
        toml::table t;
        t.insert("v", value);
        return t;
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
    toml::table holder = value_holder(o.value);
    // A copy, not a move: a copied node carries no source region, so a
    // mistake in it is reported at the key it replaced (or its table), not
    // at the line and column of the "v = VALUE" text it was parsed from.
    parent->insert_or_assign(parts.back(), *holder.get("v"));
}

}  // namespace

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
