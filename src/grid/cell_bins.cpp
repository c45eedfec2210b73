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

// Cells a parallel piece of the build takes: large enough to pay.
constexpr std::size_t kGrain = 4096;

struct Box {
    glm::dvec3 lo, hi;
};

Box widened_box(const BlockCells& cells, std::uint32_t cell) {
    const CellBounds b = cell_bounds(cells.corners(cell));
    const double margin = kCellBoxMargin * cells.size(cell);
    return {b.lo - margin, b.hi + margin};
}

// std::nextafter(f, up ? +inf : -inf) for a float that is not NaN and not
// already the infinity it moves towards (there: a NaN's bits), by its bits (nextafter is a libm
// call, and was a tenth of the bins' build): one step in the last place,
// away from zero where f's sign is the direction, towards it otherwise.
float next_float(float f, bool up) {
    if (f == 0.0f) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
    const auto bits = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>((f > 0.0f) == up ? bits + 1 : bits - 1);
}

// The float nearest d on the side of `towards` (never across d). Whether
// the conversion landed past d is a coin toss from one cell to the next,
// so the step is taken by a mask rather than a branch (mispredicted half
// the time, six times a cell, it was most of the boxes' pass); the step is
// computed either way and kept only where it is wanted.
float rounded_towards(double d, float towards) {
    const auto f = static_cast<float>(d);
    const bool past = towards < 0.0f ? static_cast<double>(f) > d : static_cast<double>(f) < d;
    const std::uint32_t keep_step = 0u - static_cast<std::uint32_t>(past);
    const auto stepped = std::bit_cast<std::uint32_t>(next_float(f, towards > 0.0f));
    return std::bit_cast<float>((stepped & keep_step) | (std::bit_cast<std::uint32_t>(f) & ~keep_step));
}

std::array<float, 6> outward_floats(const Box& b) {
    const float down = -std::numeric_limits<float>::infinity(), up = std::numeric_limits<float>::infinity();
    return {rounded_towards(b.lo.x, down), rounded_towards(b.lo.y, down), rounded_towards(b.lo.z, down),
            rounded_towards(b.hi.x, up),   rounded_towards(b.hi.y, up),   rounded_towards(b.hi.z, up)};
}

}  // namespace

std::array<std::size_t, 3> CellBins::bin_of(const glm::dvec3& p) const {
    std::array<std::size_t, 3> b{};
    // floor(f) clamped to [0, last], without the floor: for f >= 0,
    // floor(f) >= last exactly where f >= last, and below that the
    // truncation is the floor.
    for (glm::length_t a = 0; a < 3; ++a) {
        const double f = (p[a] - lo_[a]) * bins_per_unit_[a];
        const std::size_t last = n_[static_cast<std::size_t>(a)] - 1;
        b[static_cast<std::size_t>(a)] = !(f >= 0.0) ? 0 : f >= static_cast<double>(last) ? last : static_cast<std::size_t>(f);  // NaN: 0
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

// A cell's bins, lo and hi along each axis (at most 1024 bins an axis).
struct CellBins::BinRange {
    std::array<std::uint16_t, 3> lo, hi;
    std::size_t bin_count() const {
        return std::size_t{hi[0] - lo[0] + 1u} * (hi[1] - lo[1] + 1u) * (hi[2] - lo[2] + 1u);
    }
};

CellBins::BinRange CellBins::bins_of(const std::array<float, 6>& box) const {
    const auto lo = bin_of({box[0], box[1], box[2]}), hi = bin_of({box[3], box[4], box[5]});
    const auto narrow = [](std::size_t b) { return static_cast<std::uint16_t>(b); };
    return {{narrow(lo[0]), narrow(lo[1]), narrow(lo[2])}, {narrow(hi[0]), narrow(hi[1]), narrow(hi[2])}};
}

CellBins::CellBins(const BlockCells& cells) {
    if (cells.usable_cell_count() == 0) return;
    const double margin = kCellBoxMargin * glm::length(cells.bounds_max() - cells.bounds_min());
    lo_ = cells.bounds_min() - margin;
    hi_ = cells.bounds_max() + margin;
    const std::size_t cell_count = cells.cell_count();
    // Each usable cell's widened box once (eight corners and a size each),
    // kept in floats rounded outwards; cells are filed by those, which hold
    // the exact boxes, so every bin a cell's exact box meets lists it (and
    // perhaps a bin more, which only adds a candidate that box_holds turns
    // away). In parallel, kGrain cells a piece.
    constexpr std::array<float, 6> kEmpty{0.0f, 0.0f, 0.0f, -1.0f, -1.0f, -1.0f};
    boxes_.resize(cell_count);
    std::vector<BinRange> ranges(cell_count);
    // Each box's bins in the same pass as the box (one pass over the cells,
    // not two), for about one bin per cell.
    std::size_t target = cells.usable_cell_count();
    choose_bins(target);
    std::size_t entries = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, cell_count, kGrain), std::size_t{0},
        [&](const tbb::blocked_range<std::size_t>& cs, std::size_t sum) {
            for (std::size_t c = cs.begin(); c < cs.end(); ++c) {
                const auto id = static_cast<std::uint32_t>(c);
                if (!cells.usable(id)) {
                    boxes_[c] = kEmpty;
                    continue;
                }
                boxes_[c] = outward_floats(widened_box(cells, id));
                ranges[c] = bins_of(boxes_[c]);
                sum += ranges[c].bin_count();
            }
            return sum;
        },
        std::plus<>());
    // Cells as large as the block (a tangled grid, a hostile file) would be
    // filed in every bin: fewer, larger bins keep the entries linear in the
    // cells.
    const std::size_t most_entries = 64 * cells.usable_cell_count() + (std::size_t{1} << 20);
    while (entries > most_entries && target != 1) {
        target = std::max<std::size_t>(1, target / 8);
        choose_bins(target);
        entries = rebin(cells, ranges);
    }
    file_cells(cells, ranges);
}

// Every usable cell's bins again, after choose_bins chose fewer: the entries.
std::size_t CellBins::rebin(const BlockCells& cells, std::vector<BinRange>& ranges) const {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, cells.cell_count(), kGrain), std::size_t{0},
        [&](const tbb::blocked_range<std::size_t>& cs, std::size_t sum) {
            for (std::size_t c = cs.begin(); c < cs.end(); ++c)
                if (cells.usable(static_cast<std::uint32_t>(c))) {
                    ranges[c] = bins_of(boxes_[c]);
                    sum += ranges[c].bin_count();
                }
            return sum;
        },
        std::plus<>());
}

// Two passes over the cells: count each bin's cells, then file them, in
// ascending cell order within every bin.
void CellBins::file_cells(const BlockCells& cells, const std::vector<BinRange>& ranges) {
    const std::size_t bins = n_[0] * n_[1] * n_[2];
    const auto cell_count = static_cast<std::uint32_t>(cells.cell_count());
    std::vector<std::size_t> count(bins + 1, 0);
    const auto for_each_bin = [&](const BinRange& r, auto&& visit) {
        for (std::size_t k = r.lo[2]; k <= r.hi[2]; ++k)
            for (std::size_t j = r.lo[1]; j <= r.hi[1]; ++j) {
                const std::size_t row = n_[0] * (j + n_[1] * k);
                for (std::size_t i = r.lo[0]; i <= r.hi[0]; ++i) visit(row + i);
            }
    };
    for (std::uint32_t c = 0; c < cell_count; ++c)
        if (cells.usable(c)) for_each_bin(ranges[c], [&](std::size_t b) { ++count[b + 1]; });
    for (std::size_t b = 0; b < bins; ++b) count[b + 1] += count[b];
    start_ = count;
    cells_.resize(start_.back());
    for (std::uint32_t c = 0; c < cell_count; ++c)
        if (cells.usable(c)) for_each_bin(ranges[c], [&](std::size_t b) { cells_[count[b]++] = c; });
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
