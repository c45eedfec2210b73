// CSV point clouds (see point_cloud_file.h).

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>

#include "core/error.h"
#include "io/point_cloud_file.h"
#include "io/volume/text_header.h"  // read_file_bytes

namespace hexray {
namespace {

std::string trimmed(std::string_view text) {
    std::size_t b = 0, e = text.size();
    while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    std::string out(text.substr(b, e - b));
    if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
    return out;
}

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

// The columns the splat needs: x, y, z and the field, as indices.
struct Columns {
    std::array<std::size_t, 4> index{};
    std::size_t count = 0;
};

Columns header_columns(const std::filesystem::path& path, std::uint32_t line_number, std::string_view line,
                       const std::string& field) {
    std::vector<std::string> names;
    std::size_t start = 0;
    for (std::size_t at = 0; at <= line.size(); ++at)
        if (at == line.size() || line[at] == ',') {
            names.push_back(trimmed(line.substr(start, at - start)));
            start = at + 1;
        }
    std::string listed;
    for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
    Columns columns;
    columns.count = names.size();
    const std::array<std::string, 4> wanted{"x", "y", "z", field};
    for (std::size_t w = 0; w < 4; ++w) {
        const auto found = std::find_if(names.begin(), names.end(), [&](const std::string& n) {
            return w < 3 ? lower(n) == wanted[w] : n == wanted[w];
        });
        if (found == names.end())
            throw InputError(SourceLocation(path, line_number), "the header names no column '" + wanted[w] + "' (it has " +
                                                          listed + ")",
                             w < 3 ? "columns x, y and z" : "a column named by --field");
        columns.index[w] = static_cast<std::size_t>(found - names.begin());
    }
    return columns;
}

double parse_number(const std::filesystem::path& path, std::uint32_t line, std::string_view row, std::size_t b,
                    std::size_t e) {
    const std::size_t cell_begin = b;
    while (b < e && (row[b] == ' ' || row[b] == '\t')) ++b;
    while (e > b && (row[e - 1] == ' ' || row[e - 1] == '\t' || row[e - 1] == '\r')) --e;
    if (b < e && row[b] == '+') ++b;
    double value = 0.0;
    const auto [end, error] = std::from_chars(row.data() + b, row.data() + e, value);
    if (b == e || error == std::errc::invalid_argument || end != row.data() + e) {
        const std::string text(row.substr(cell_begin, e - cell_begin));
        throw InputError(SourceLocation(path, line, static_cast<std::uint32_t>(cell_begin + 1)),
                         "'" + text + "' is not a number", "a decimal number such as 1.5 or -2e-3");
    }
    return value;  // out of range: from_chars leaves ±HUGE_VAL or 0, the splat skips infinities
}

void parse_row(const std::filesystem::path& path, std::uint32_t line, std::string_view row, const Columns& columns,
               SplatPoints& points) {
    std::array<double, 4> got{};
    std::size_t column = 0, start = 0;
    for (std::size_t at = 0; at <= row.size(); ++at) {
        if (at != row.size() && row[at] != ',') continue;
        for (std::size_t w = 0; w < 4; ++w)
            if (columns.index[w] == column) got[w] = parse_number(path, line, row, start, at);
        ++column;
        start = at + 1;
    }
    if (column != columns.count)
        throw InputError(SourceLocation(path, line), "a row of " + std::to_string(column) + " values",
                         std::to_string(columns.count) + " values, as the header names columns");
    points.positions.emplace_back(got[0], got[1], got[2]);
    points.values.push_back(static_cast<float>(got[3]));
}

}  // namespace

SplatPoints read_csv_points(const std::filesystem::path& path, const std::string& field) {
    if (!std::ifstream(path, std::ios::binary))
        throw InputError(SourceLocation(path), "cannot open the file", "a readable CSV file");
    // One read into a buffer of the file's size: a stringstream's doubling
    // and str()'s copy cost two more passes over a 16 MB cloud, in fresh pages.
    const std::string text = read_file_bytes(path);
    SplatPoints points;
    std::optional<Columns> columns;
    std::uint32_t line = 0;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string_view row(text.data() + start, end - start);
        start = end + 1;
        ++line;
        if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
        const std::size_t first = row.find_first_not_of(" \t");
        if (first == std::string_view::npos || row[first] == '#') continue;
        if (!columns)
            columns = header_columns(path, line, row, field);
        else
            parse_row(path, line, row, *columns, points);
    }
    if (!columns) throw InputError(SourceLocation(path), "the file is empty", "a header line naming x,y,z and values");
    return points;
}

}  // namespace hexray
