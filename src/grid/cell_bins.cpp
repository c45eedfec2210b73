#include "grid/cell_bins.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <functional>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace hexray {
namespace {

struct Box {
    glm::dvec3 lo, hi;
};

Box widened_box(const BlockCells& cells, std::uint32_t cell) {
    const CellCorners c = cells.corners(cell);
    Box b{c[0], c[0]};
    for (const auto& p : c) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    const double margin = kCellBoxMargin * cells.size(cell);
    return {b.lo - margin, b.hi + margin};
}

// std::nextafter(f, up ? +inf : -inf) for a float that is not NaN and not
// already the infinity it moves towards, by its bits (nextafter is a libm
// call, and was a tenth of the bins' build): one step in the last place,
// away from zero where f's sign is the direction, towards it otherwise.
float next_float(float f, bool up) {
    if (f == 0.0f) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
    const auto bits = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>((f > 0.0f) == up ? bits + 1 : bits - 1);
}

// The float nearest d on the side of `towards` (never across d).
float rounded_towards(double d, float towards) {
    const auto f = static_cast<float>(d);
    if (towards < 0.0f ? static_cast<double>(f) > d : static_cast<double>(f) < d) return next_float(f, towards > 0.0f);
    return f;
}

std::array<float, 6> outward_floats(const Box& b) {
    const float down = -std::numeric_limits<float>::infinity(), up = std::numeric_limits<float>::infinity();
    return {rounded_towards(b.lo.x, down), rounded_towards(b.lo.y, down), rounded_towards(b.lo.z, down),
            rounded_towards(b.hi.x, up),   rounded_towards(b.hi.y, up),   rounded_towards(b.hi.z, up)};
}

}  // namespace

std::array<std::size_t, 3> CellBins::bin_of(const glm::dvec3& p) const {
    std::array<std::size_t, 3> b{};
    for (glm::length_t a = 0; a < 3; ++a) {
        const double f = std::floor((p[a] - lo_[a]) * bins_per_unit_[a]);
        const auto last = static_cast<double>(n_[static_cast<std::size_t>(a)] - 1);
        b[static_cast<std::size_t>(a)] = static_cast<std::size_t>(f >= 0.0 ? std::min(f, last) : 0.0);  // NaN: 0
    }
    return b;
}

// About one bin per cell, the bins as near cubes as the bounds allow; an
// axis the block does not extend along (a flat block) gets one bin.
void CellBins::choose_bins(std::size_t cells) {
    const glm::dvec3 extent = hi_ - lo_;
    double volume = 1.0;
    int extended = 0;
    for (glm::length_t a = 0; a < 3; ++a)
        if (extent[a] > 0.0) {
            volume *= extent[a];
            ++extended;
        }
    const double per_unit = extended ? std::pow(static_cast<double>(cells) / volume, 1.0 / extended) : 0.0;
    for (glm::length_t a = 0; a < 3; ++a) {
        const double n = extent[a] > 0.0 ? std::clamp(std::round(extent[a] * per_unit), 1.0, 1024.0) : 1.0;
        n_[static_cast<std::size_t>(a)] = static_cast<std::size_t>(n);
        bins_per_unit_[a] = extent[a] > 0.0 ? n / extent[a] : 0.0;
    }
}

CellBins::CellBins(const BlockCells& cells) {
    if (cells.usable_cell_count() == 0) return;
    const double margin = kCellBoxMargin * glm::length(cells.bounds_max() - cells.bounds_min());
    lo_ = cells.bounds_min() - margin;
    hi_ = cells.bounds_max() + margin;
    const auto cell_count = static_cast<std::uint32_t>(cells.cell_count());
    // Each usable cell's widened box once (eight corners and a size each),
    // and its bin range once per choice of bins: the passes below reuse them.
    std::vector<std::uint32_t> usable;
    usable.reserve(cells.usable_cell_count());
    for (std::uint32_t c = 0; c < cell_count; ++c)
        if (cells.usable(c)) usable.push_back(c);
    std::vector<Box> boxes(usable.size());
    boxes_.assign(cell_count, {0.0f, 0.0f, 0.0f, -1.0f, -1.0f, -1.0f});  // unusable: empty
    // Each cell's box on its own: in parallel, in pieces large enough to pay.
    constexpr std::size_t kGrain = 4096;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, usable.size(), kGrain), [&](const tbb::blocked_range<std::size_t>& us) {
        for (std::size_t u = us.begin(); u < us.end(); ++u) {
            boxes[u] = widened_box(cells, usable[u]);
            boxes_[usable[u]] = outward_floats(boxes[u]);
        }
    });
    std::vector<std::array<std::array<std::size_t, 3>, 2>> ranges(usable.size());
    // Cells as large as the block (a tangled grid, a hostile file) would be
    // filed in every bin: fewer, larger bins keep the entries linear in the
    // cells.
    const std::size_t most_entries = 64 * cells.usable_cell_count() + (std::size_t{1} << 20);
    for (std::size_t target = cells.usable_cell_count();; target = std::max<std::size_t>(1, target / 8)) {
        choose_bins(target);
        const std::size_t entries = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, usable.size(), kGrain), std::size_t{0},
            [&](const tbb::blocked_range<std::size_t>& us, std::size_t sum) {
                for (std::size_t u = us.begin(); u < us.end(); ++u) {
                    ranges[u] = {bin_of(boxes[u].lo), bin_of(boxes[u].hi)};
                    const auto& [lo, hi] = ranges[u];
                    sum += (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
                }
                return sum;
            },
            std::plus<>());
        if (entries <= most_entries || target == 1) break;
    }
    const std::size_t bins = n_[0] * n_[1] * n_[2];
    // Two passes over the cells: count each bin's cells, then file them, in
    // ascending cell order within every bin.
    std::vector<std::size_t> count(bins + 1, 0);
    const auto for_each_bin = [&](std::size_t u, auto&& visit) {
        const auto& [lo, hi] = ranges[u];
        for (std::size_t k = lo[2]; k <= hi[2]; ++k)
            for (std::size_t j = lo[1]; j <= hi[1]; ++j)
                for (std::size_t i = lo[0]; i <= hi[0]; ++i) visit(i + n_[0] * (j + n_[1] * k));
    };
    for (std::size_t u = 0; u < usable.size(); ++u) for_each_bin(u, [&](std::size_t b) { ++count[b + 1]; });
    for (std::size_t b = 0; b < bins; ++b) count[b + 1] += count[b];
    start_ = count;
    cells_.resize(start_.back());
    for (std::size_t u = 0; u < usable.size(); ++u) for_each_bin(u, [&](std::size_t b) { cells_[count[b]++] = usable[u]; });
}

std::span<const std::uint32_t> CellBins::candidates(const glm::dvec3& p) const {
    if (start_.empty() || !std::isfinite(p.x + p.y + p.z) || glm::any(glm::lessThan(p, lo_)) || glm::any(glm::greaterThan(p, hi_))) return {};
    const auto b = bin_of(p);
    const std::size_t bin = b[0] + n_[0] * (b[1] + n_[1] * b[2]);
    return {cells_.data() + start_[bin], cells_.data() + start_[bin + 1]};
}

bool CellBins::some_box_holds(const glm::dvec3& p) const {
    for (std::uint32_t cell : candidates(p)) {
        const std::array<float, 6>& b = boxes_[cell];
        // Compared as doubles: a float box rounded outwards holds every
        // double its exact box holds.
        if (p.x >= b[0] && p.y >= b[1] && p.z >= b[2] && p.x <= b[3] && p.y <= b[4] && p.z <= b[5]) return true;
    }
    return false;
}

}  // namespace hexray
