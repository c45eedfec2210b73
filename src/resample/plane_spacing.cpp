#include "resample/plane_spacing.h"

#include <algorithm>
#include <cmath>

namespace hexray {

std::vector<double> constant_planes(double min, double max, std::size_t n) {
    std::vector<double> planes(n, min);
    if (n < 2) return planes;
    const double step = (max - min) / static_cast<double>(n - 1);
    for (std::size_t p = 0; p < n; ++p) planes[p] = min + static_cast<double>(p) * step;
    return planes;
}

namespace {

// Unique coordinates per bin (M keeps a linked list of unique values per bin;
// sorting once and skipping repeats counts the same).
std::vector<std::size_t> unique_counts_per_bin(std::span<const double> coords, double min, double max,
                                               std::size_t bins) {
    std::vector<double> sorted;
    sorted.reserve(coords.size());
    for (double c : coords)
        if (c >= min && c <= max) sorted.push_back(c);
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::vector<std::size_t> counts(bins, 0);
    const double width = (max - min) / static_cast<double>(bins);
    for (double c : sorted) {
        const auto b = static_cast<std::size_t>(std::floor((c - min) / width));
        ++counts[std::min(b, bins - 1)];
    }
    return counts;
}

}  // namespace

std::vector<double> variable_planes(std::span<const double> coords, double min, double max, std::size_t n,
                                    bool force_range) {
    if (!(min < max) || n < 2) return {min};
    const std::size_t bins = std::max<std::size_t>(1, n / 2);
    const std::vector<std::size_t> counts = unique_counts_per_bin(coords, min, max, bins);
    std::size_t total = 0;
    for (std::size_t c : counts) total += c;
    const double width = (max - min) / static_cast<double>(bins);
    std::vector<double> planes;
    if (force_range) planes.push_back(min);
    for (std::size_t b = 0; b < bins && total > 0; ++b) {
        if (counts[b] == 0) continue;
        const auto np = static_cast<std::size_t>(
            std::floor(static_cast<double>(counts[b]) / static_cast<double>(total) * static_cast<double>(n) + 0.5));
        const double lo = min + static_cast<double>(b) * width;
        for (std::size_t p = 0; p < np; ++p) {
            const double plane = lo + static_cast<double>(p) * (width / static_cast<double>(np));
            if (planes.empty() || plane > planes.back()) planes.push_back(plane);
        }
    }
    if (force_range && planes.back() < max) planes.push_back(max);
    if (planes.empty()) planes.push_back(min);
    return planes;
}

}  // namespace hexray
