#include "io/colormap_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.h"

namespace hexray {
namespace {

using Json = nlohmann::json;

std::string read_whole_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(SourceLocation{path}, "no such colour-map file",
                         "a ParaView JSON colour-map preset file");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(SourceLocation{path}, "is a folder", "a ParaView JSON colour-map preset file");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream contents;
    contents << in.rdbuf();
    if (!in || in.bad()) throw InputError(SourceLocation{path}, "cannot read the colour-map file");
    return contents.str();
}

/// 1-based line and column of a byte offset into the text.
SourceLocation location_at(const std::filesystem::path& path, std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    const std::string_view before = text.substr(0, offset);
    const auto line = 1 + std::count(before.begin(), before.end(), '\n');
    const std::size_t newline = before.rfind('\n');
    const std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    return SourceLocation(path, static_cast<std::uint32_t>(line),
                          static_cast<std::uint32_t>(offset - line_start + 1));
}

Json parse_json(const std::filesystem::path& path, const std::string& text) {
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        // nlohmann's message repeats its own position; keep only what went wrong
        // (it already says what it expected).
        std::string what = e.what();
        const std::size_t error_at = what.find("parse error");
        const std::size_t colon = error_at == std::string::npos ? error_at : what.find(": ", error_at);
        if (colon != std::string::npos) what = what.substr(colon + 2);
        // e.byte counts the characters read, the offending one included.
        const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        throw InputError(location_at(path, text, offset), "malformed JSON: " + what);
    }
}

// Where each preset and its "RGBPoints" key start in the text, so a problem
// inside a preset can be reported at its line (nlohmann's DOM keeps no positions).
struct PresetOffsets {
    std::size_t start = 0;
    std::optional<std::size_t> rgb_points_key;
};

std::size_t closing_quote(std::string_view text, std::size_t opening) {
    for (std::size_t i = opening + 1; i < text.size(); ++i) {
        if (text[i] == '\\')
            ++i;
        else if (text[i] == '"')
            return i;
    }
    return text.size();
}

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_key(std::string_view text, std::size_t closing) {
    std::size_t i = closing + 1;
    while (i < text.size() && is_json_space(text[i])) ++i;
    return i < text.size() && text[i] == ':';
}

/// Scans text nlohmann has already accepted as JSON: one entry per element of a
/// top-level array, or a single entry for a top-level object.
std::vector<PresetOffsets> scan_preset_offsets(std::string_view text) {
    std::vector<PresetOffsets> presets;
    int depth = 0;
    bool top_is_array = false;
    bool expect_element = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (is_json_space(c)) continue;
        if (expect_element && c != ']') {
            presets.push_back({i, std::nullopt});
            expect_element = false;
        }
        if (c == '"') {
            const std::size_t end = closing_quote(text, i);
            const int preset_depth = top_is_array ? 2 : 1;
            if (depth == preset_depth && !presets.empty() && text.substr(i + 1, end - i - 1) == "RGBPoints" &&
                is_key(text, end))
                presets.back().rgb_points_key = i;
            i = end;
        } else if (c == '[' || c == '{') {
            if (depth == 0) {
                top_is_array = c == '[';
                if (top_is_array)
                    expect_element = true;
                else
                    presets.push_back({i, std::nullopt});
            }
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && top_is_array && depth == 1) {
            expect_element = true;
        }
    }
    return presets;
}

/// Everything needed to report a problem in one preset.
struct PresetContext {
    const std::filesystem::path& path;
    std::string_view text;
    const Json& preset;
    std::size_t index;
    PresetOffsets offsets;

    std::string label() const {
        const auto name = preset.is_object() ? preset.find("Name") : preset.end();
        if (preset.is_object() && name != preset.end() && name->is_string())
            return "preset \"" + name->get<std::string>() + "\"";
        return "preset " + std::to_string(index + 1);
    }
    SourceLocation where() const {
        return location_at(path, text, offsets.rgb_points_key.value_or(offsets.start));
    }
};

std::vector<ColorPoint> color_points_of(const PresetContext& context) {
    if (!context.preset.is_object())
        throw InputError(context.where(), context.label() + " is " + std::string(context.preset.type_name()),
                         "an object with \"Name\" and \"RGBPoints\"");
    const auto found = context.preset.find("RGBPoints");
    if (found == context.preset.end())
        throw InputError(context.where(), context.label() + " has no \"RGBPoints\"",
                         "\"RGBPoints\": [x0, r0, g0, b0, x1, ...]");
    const Json& numbers = *found;
    if (!numbers.is_array() || numbers.empty() || numbers.size() % 4 != 0)
        throw InputError(context.where(),
                         context.label() + ": \"RGBPoints\" is " +
                             (numbers.is_array() ? "an array of " + std::to_string(numbers.size()) + " values"
                                                 : std::string(numbers.type_name())),
                         "an array of x, r, g, b for each point: a positive multiple of 4 numbers");
    std::vector<double> flat;
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        if (!numbers[i].is_number() || !std::isfinite(numbers[i].get<double>()))
            throw InputError(
                context.where(),
                context.label() + ": \"RGBPoints\" entry " + std::to_string(i) + " is not a finite number",
                "numbers");
        flat.push_back(numbers[i].get<double>());
    }
    std::vector<ColorPoint> points;
    for (std::size_t i = 0; i < flat.size(); i += 4) {
        const glm::dvec3 color(flat[i + 1], flat[i + 2], flat[i + 3]);
        const std::string point = context.label() + ": \"RGBPoints\" point " + std::to_string(i / 4);
        if (glm::any(glm::lessThan(color, glm::dvec3(0.0))) ||
            glm::any(glm::greaterThan(color, glm::dvec3(1.0))))
            throw InputError(context.where(), point + " has a colour component outside [0, 1]",
                             "r, g, b in [0, 1]");
        if (!points.empty() && flat[i] < points.back().value)
            throw InputError(context.where(), point + " has a value below the one before it",
                             "values in increasing order");
        points.push_back({flat[i], color});
    }
    return points;
}

std::string preset_name_of(const Json& preset) {
    if (!preset.is_object()) return {};
    const auto name = preset.find("Name");
    return name != preset.end() && name->is_string() ? name->get<std::string>() : std::string{};
}

/// The index of the wanted preset among `presets` (the first when `wanted` is empty).
std::size_t find_preset(const std::filesystem::path& path, const Json& presets, std::string_view wanted) {
    if (presets.empty())
        throw InputError(SourceLocation{path}, "holds no presets", "an array of colour-map presets");
    if (wanted.empty()) return 0;
    // ParaView's own preset file holds some 200 presets: list a screenful.
    constexpr std::size_t most_names_listed = 30;
    std::string present;
    std::size_t names_seen = 0;
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const std::string name = preset_name_of(presets[i]);
        if (name == wanted) return i;
        if (name.empty()) continue;
        ++names_seen;
        if (names_seen <= most_names_listed)
            present += (present.empty() ? "\"" : ", \"") + name + "\"";
        else if (names_seen == most_names_listed + 1)
            present += ", ...";
    }
    throw InputError(SourceLocation{path}, "no colour-map preset named \"" + std::string(wanted) + "\"",
                     present.empty() ? std::string("a preset with a \"Name\"") : "one of " + present);
}

}  // namespace

std::vector<ColorPoint> read_paraview_colormap(const std::filesystem::path& path,
                                               std::string_view preset_name) {
    const std::string text = read_whole_file(path);
    const Json document = parse_json(path, text);
    if (!document.is_array() && !document.is_object())
        throw InputError(location_at(path, text, 0),
                         "the JSON document is " + std::string(document.type_name()),
                         "an array of colour-map presets or one preset object");
    const Json presets = document.is_array() ? document : Json::array({document});
    const std::size_t index = find_preset(path, presets, preset_name);
    const auto offsets = scan_preset_offsets(text);
    const PresetOffsets preset_offsets = index < offsets.size() ? offsets[index] : PresetOffsets{};
    return color_points_of({path, text, presets[index], index, preset_offsets});
}

}  // namespace hexray
