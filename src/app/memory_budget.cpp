#include "app/memory_budget.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "core/error.h"

namespace hexray {
namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

// Images: one RGBA float pixel per pixel (glm::vec4).
constexpr std::uint64_t kImageBytesPerPixel = 16;

}  // namespace

std::uint64_t parse_memory_size(std::string_view text) {
    const auto fail = [&]() -> std::uint64_t {
        throw InputError("--max-memory: '" + std::string(text) +
                         "' is not a memory size (expected a positive number of bytes, or with K, M, G or T: 512M, 2G)");
    };
    double number = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error != std::errc() || !(number > 0.0)) return fail();
    std::string unit(end, text.data() + text.size());
    std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::toupper(c); });
    if (unit.ends_with("IB")) unit.resize(unit.size() - 2);
    else if (unit.ends_with("B")) unit.resize(unit.size() - 1);
    static constexpr std::string_view kUnits = "KMGT";
    double scale = 1.0;
    if (unit.size() == 1 && kUnits.find(unit[0]) != std::string_view::npos)
        scale = std::pow(1024.0, static_cast<double>(kUnits.find(unit[0]) + 1));
    else if (!unit.empty())
        return fail();
    const double bytes = std::floor(number * scale);
    if (!(bytes >= 1.0)) return fail();
    return bytes >= 1.8e19 ? kUnlimited : static_cast<std::uint64_t>(bytes);
}

std::uint64_t available_memory() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::uint64_t kilobytes = 0;
    std::string unit;
    while (meminfo >> key >> kilobytes >> unit)
        if (key == "MemAvailable:") return saturating_multiply(kilobytes, 1024);
    return kUnlimited;
}

std::uint64_t memory_limit(const std::optional<std::string>& max_memory) {
    return max_memory ? parse_memory_size(*max_memory) : available_memory();
}

std::string memory_text(std::uint64_t bytes) {
    static constexpr const char* kNames[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = static_cast<double>(bytes) / 1024.0;
    std::size_t unit = 0;
    while (value >= 1024.0 && unit + 1 < std::size(kNames)) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, kNames[unit]);
    return text;
}

MemoryEstimate estimate_info_memory(const std::filesystem::path& grid,
                                    const std::optional<std::filesystem::path>& solution, std::size_t field_count) {
    MemoryEstimate estimate;
    add_grid_file(estimate, grid);
    if (solution) add_solution_file(estimate, *solution);
    estimate.add("fields", saturating_multiply(grid_file_nodes(grid), field_count * kFieldBytesPerNode));
    return estimate;
}

MemoryEstimate estimate_render_memory(const SceneDescription& scene, int width, int height) {
    MemoryEstimate estimate;
    estimate.add("image", saturating_multiply(static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height),
                                              kImageBytesPerPixel));
    estimate_objects_memory(scene, estimate);
    return estimate;
}

void check_memory_budget(const MemoryEstimate& estimate, std::uint64_t limit, const std::filesystem::path& where) {
    if (estimate.bytes <= limit) return;
    throw InputError(SourceLocation(where),
                     "the work needs an estimated " + std::to_string(estimate.bytes) + " bytes (" +
                         memory_text(estimate.bytes) + ") of memory, more than the limit of " +
                         std::to_string(limit) + " bytes (" + memory_text(limit) + ")",
                     "a smaller input, or a larger --max-memory");
}

}  // namespace hexray
