#include "grid/curvilinear_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexray {
namespace {

// Location counts in a few cache lines, each thread adding to its own: no
// lock and little sharing in the inner loop of a parallel resampling.
struct alignas(64) CountShard {
    std::atomic<std::uint64_t> walk{0}, fallback{0}, outside{0};
};
constexpr std::size_t kCountShards = 16;

std::size_t this_threads_shard() {
    static std::atomic<std::size_t> threads_seen{0};
    thread_local const std::size_t shard = threads_seen.fetch_add(1, std::memory_order_relaxed) % kCountShards;
    return shard;
}

// weighted_sum(trilinear_weights(l), values), inlined for sample_row's
// inner loop (the two calls were a tenth of its time): the same products
// in the same order, so the same bits.
inline double isoparametric_value(const glm::dvec3& l, const CornerValues& values) {
    const double x[2] = {1.0 - l.x, l.x}, y[2] = {1.0 - l.y, l.y}, z[2] = {1.0 - l.z, l.z};
    double s = 0.0;
    for (std::size_t c = 0; c < 8; ++c) s += x[c & 1] * y[(c >> 1) & 1] * z[(c >> 2) & 1] * values[c];
    return s;
}

// Nearest corner or R §4.2's inverse distance, from the cell's corners alone.
double corner_interpolation(Interpolation method, const CellCorners& corners, const CornerValues& values,
                            const glm::dvec3& p) {
    if (method == Interpolation::nearest) {
        std::size_t best = 0;
        double best_squared = glm::dot(corners[0] - p, corners[0] - p);
        for (std::size_t c = 1; c < 8; ++c)
            if (const double d = glm::dot(corners[c] - p, corners[c] - p); d < best_squared) {
                best = c;
                best_squared = d;
            }
        return values[best];
    }
    return weighted_sum(inverse_distance_weights(corners, p), values);
}

}  // namespace

// Physical trilinear fits, made on first use; per field, and only for
// `trilinear`, the one method that uses them.
struct LazyFit {
    std::once_flag once;
    std::optional<PhysicalTrilinear> fit;
};

struct CurvilinearSampler::Block {
    Block(const CurvilinearBlock& block, std::string_view field, std::string_view second_field)
        : fields{&block.grid->field(field), second_field.empty() ? &block.grid->field(field)
                                                                 : &block.grid->field(second_field)},
          cells(*block.grid, {fields[0], fields[1]}, block.carve),
          locator(cells) {}

    std::array<const NamedField*, 2> fields;
    BlockCells cells;
    PointLocator locator;  // refers to `cells`: a Block never moves (held by pointer)
    std::array<std::unique_ptr<LazyFit[]>, 2> fits;  // fits[1] empty where field 1 is field 0
};

struct CurvilinearSampler::Shared {
    InterpolationCounters interpolation;
    std::array<CountShard, kCountShards> counts;
};

// What sampling needs of one cell, gathered once for all the samples, colour
// lookups and gradients taken in it rather than once for each: every thread
// keeps the last cell it sampled, and the last point it inverted there (the
// colour field and the gradient ask for the sample's point again).
struct CurvilinearSampler::SampledCell {
    std::uint64_t sampler = 0;  // the owner's serial_; 0: none yet
    std::uint32_t block = 0;
    std::uint32_t cell = 0;
    CellCorners corners{};
    TrilinearMap map;
    std::array<CornerValues, 2> values{};  // by field index
    bool has_inverted = false;
    glm::dvec3 inverted_point{0.0};
    glm::dvec3 inverted_local{0.0};

    std::optional<glm::dvec3> local_coordinates(const glm::dvec3& p, InversionHint& hint) {
        if (has_inverted && p == inverted_point) return inverted_local;
        const auto local = map.invert(p, hint);
        has_inverted = local.has_value();
        if (local) {
            inverted_point = p;
            inverted_local = *local;
        }
        return local;
    }
};

CurvilinearSampler::CurvilinearSampler(std::vector<CurvilinearBlock> blocks, std::string_view field,
                                       Interpolation method)
    : CurvilinearSampler(std::move(blocks), field, {}, method) {}

CurvilinearSampler::CurvilinearSampler(std::vector<CurvilinearBlock> blocks, std::string_view field,
                                       std::string_view second_field, Interpolation method)
    : shared_(std::make_unique<Shared>()), method_(method) {
    static std::atomic<std::uint64_t> samplers_made{0};
    serial_ = ++samplers_made;
    for (const CurvilinearBlock& b : blocks) {
        auto block = std::make_unique<Block>(b, field, second_field);
        if (method == Interpolation::trilinear) {
            block->fits[0].reset(new LazyFit[block->cells.cell_count()]);
            if (block->fields[1] != block->fields[0]) block->fits[1].reset(new LazyFit[block->cells.cell_count()]);
        }
        blocks_.push_back(std::move(block));
    }
}

CurvilinearSampler::CurvilinearSampler(CurvilinearSampler&&) noexcept = default;
CurvilinearSampler& CurvilinearSampler::operator=(CurvilinearSampler&&) noexcept = default;
CurvilinearSampler::~CurvilinearSampler() = default;

std::size_t CurvilinearSampler::block_count() const { return blocks_.size(); }
const BlockCells& CurvilinearSampler::cells(std::uint32_t block) const { return blocks_[block]->cells; }
const InterpolationCounters& CurvilinearSampler::interpolation_counters() const { return shared_->interpolation; }

std::size_t CurvilinearSampler::table_bytes_per_cell() {
    return sizeof(std::uint32_t) + sizeof(std::uint8_t) + sizeof(float) + 2 * sizeof(LazyFit);
}

glm::dvec3 CurvilinearSampler::bounds_min() const {
    glm::dvec3 lo(std::numeric_limits<double>::infinity());
    for (const auto& b : blocks_)
        if (b->cells.usable_cell_count() > 0) lo = glm::min(lo, b->cells.bounds_min());
    return blocks_.empty() || !std::isfinite(lo.x) ? glm::dvec3(0.0) : lo;
}

glm::dvec3 CurvilinearSampler::bounds_max() const {
    glm::dvec3 hi(-std::numeric_limits<double>::infinity());
    for (const auto& b : blocks_)
        if (b->cells.usable_cell_count() > 0) hi = glm::max(hi, b->cells.bounds_max());
    return blocks_.empty() || !std::isfinite(hi.x) ? glm::dvec3(0.0) : hi;
}

LocationCounts CurvilinearSampler::location_counts() const {
    LocationCounts sum;
    for (const CountShard& s : shared_->counts) {
        sum.walk += s.walk.load(std::memory_order_relaxed);
        sum.fallback += s.fallback.load(std::memory_order_relaxed);
        sum.outside += s.outside.load(std::memory_order_relaxed);
    }
    return sum;
}

void CurvilinearSampler::prepare_location() const {
    for (const auto& b : blocks_) b->locator.build_bins();
}

// Whether a block before `block` may hold p: then it answers first, and the
// fast path, which looks only at `block`, must leave p to locate().
bool CurvilinearSampler::earlier_block_may_hold(std::uint32_t block, const glm::dvec3& p) const {
    for (std::uint32_t b = 0; b < block; ++b) {
        const BlockCells& c = blocks_[b]->cells;
        const glm::dvec3 margin(kCellBoxMargin * glm::length(c.bounds_max() - c.bounds_min()));
        if (!glm::any(glm::lessThan(p, c.bounds_min() - margin)) && !glm::any(glm::greaterThan(p, c.bounds_max() + margin)))
            return true;
    }
    return false;
}

std::optional<PointLocation> CurvilinearSampler::locate(const glm::dvec3& p, LocatorHint& hint) const {
    CountShard& counts = shared_->counts[this_threads_shard()];
    if (hint.has_previous && !earlier_block_may_hold(hint.previous.block, p))
        if (blocks_[hint.previous.block]->locator.advance_within(p, hint.walk)) {
            counts.walk.fetch_add(1, std::memory_order_relaxed);
            hint.previous.cell = hint.walk.cell;
            hint.previous.local = hint.walk.hint.local;
            hint.previous.has_local = true;
            return hint.previous;
        }
    return locate_by_walk_or_bins(p, hint);
}

std::optional<PointLocation> CurvilinearSampler::locate_by_walk_or_bins(const glm::dvec3& p, LocatorHint& hint) const {
    CountShard& counts = shared_->counts[this_threads_shard()];
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
        const std::optional<std::uint32_t> previous =
            hint.has_previous && hint.previous.block == b ? std::optional(hint.previous.cell) : std::nullopt;
        const auto found = blocks_[b]->locator.locate(p, previous, hint.walk.hint);
        if (!found) continue;
        (found->path == LocatorPath::walk ? counts.walk : counts.fallback).fetch_add(1, std::memory_order_relaxed);
        PointLocation at{b, found->cell, found->at.local.value_or(glm::dvec3(0.5)), found->at.local.has_value()};
        if (!hint.has_previous || hint.previous.block != b) hint.walk.cell = ~0u;  // its map is another block's
        hint.has_previous = true;
        hint.previous = at;
        // Newton's state where Newton ran; a collapsed cell's starts afresh.
        blocks_[b]->locator.move_walk(hint.walk, found->cell, found->at.local ? found->hint : InversionHint{});
        return at;
    }
    counts.outside.fetch_add(1, std::memory_order_relaxed);
    return std::nullopt;
}

CurvilinearSampler::SampledCell& CurvilinearSampler::sampled_cell(std::uint32_t block, std::uint32_t cell) const {
    thread_local SampledCell last;
    if (last.sampler == serial_ && last.cell == cell && last.block == block) return last;
    const Block& b = *blocks_[block];
    last.sampler = serial_;
    last.block = block;
    last.cell = cell;
    last.corners = b.cells.corners(cell);
    last.map = TrilinearMap(last.corners, b.cells.size(cell));
    last.values[0] = b.cells.values(cell, *b.fields[0]);
    last.values[1] = b.fields[1] == b.fields[0] ? last.values[0] : b.cells.values(cell, *b.fields[1]);
    last.has_inverted = false;
    return last;
}

void CurvilinearSampler::carry_hint(std::uint32_t block, std::uint32_t cell, std::uint32_t& hint_cell,
                                    InversionHint& hint) const {
    if (hint_cell == cell) return;
    const std::uint32_t previous = hint_cell;
    hint_cell = cell;
    if (previous != ~0u) {
        // A face neighbour's id differs by one stride (a jump of one stride
        // that wraps to the next row is no neighbour, but then the guess is
        // merely poor: Newton falls back to the centre).
        const std::int64_t step = std::int64_t{previous} - std::int64_t{cell};
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const auto stride = static_cast<std::int64_t>(blocks_[block]->cells.cell_stride(axis));
            if (step == stride || step == -stride) {
                hint.local[static_cast<glm::length_t>(axis)] += step > 0 ? 1.0 : -1.0;
                return;
            }
        }
    }
    hint = InversionHint{};
}

const PhysicalTrilinear* CurvilinearSampler::trilinear_fit(std::uint32_t block, std::uint32_t cell,
                                                           std::size_t field) const {
    const Block& b = *blocks_[block];
    const std::size_t slot = b.fits[1] ? field : 0;  // field 1 is field 0: one fit serves both
    LazyFit& lazy = b.fits[slot][cell];
    std::call_once(lazy.once, [&] {
        lazy.fit = PhysicalTrilinear::fit(b.cells.corners(cell), b.cells.values(cell, *b.fields[slot]));
        ++shared_->interpolation.trilinear_fits;
        if (!lazy.fit) ++shared_->interpolation.singular_fits;
    });
    return lazy.fit ? &*lazy.fit : nullptr;
}

double CurvilinearSampler::cell_value(std::uint32_t block, std::uint32_t cell, const glm::dvec3& p, std::size_t field,
                                      std::uint32_t* hint_cell, InversionHint* hint) const {
    Interpolation method = method_;
    if (method == Interpolation::trilinear) {
        if (const PhysicalTrilinear* fit = trilinear_fit(block, cell, field)) return (*fit)(p);
        method = Interpolation::isoparametric;  // singular or ill-conditioned: the documented fallback
    }
    SampledCell& sampled = sampled_cell(block, cell);
    const CornerValues& values = sampled.values[field];
    if (method == Interpolation::isoparametric) {
        InversionHint fresh;
        if (hint_cell && hint) carry_hint(block, cell, *hint_cell, *hint);
        if (const auto local = sampled.local_coordinates(p, hint ? *hint : fresh))
            return weighted_sum(trilinear_weights(*local), values);
        ++shared_->interpolation.failed_inversions;
        method = Interpolation::inverse_distance;
    }
    return corner_interpolation(method, sampled.corners, values, p);
}

std::optional<glm::dvec3> CurvilinearSampler::cell_gradient(std::uint32_t block, std::uint32_t cell,
                                                            const glm::dvec3& p) const {
    if (method_ == Interpolation::trilinear)
        if (const PhysicalTrilinear* fit = trilinear_fit(block, cell, 0)) return fit->gradient(p);
    if (method_ == Interpolation::trilinear || method_ == Interpolation::isoparametric) {
        SampledCell& sampled = sampled_cell(block, cell);
        InversionHint fresh;
        if (const auto local = sampled.local_coordinates(p, fresh))
            return isoparametric_gradient(sampled.map, sampled.values[0], *local);
    }
    return std::nullopt;
}

// As cell_value, but with the local coordinates locate() already found, so
// Newton does not run twice.
double CurvilinearSampler::value_at(const PointLocation& at, const glm::dvec3& p, std::size_t field) const {
    Interpolation method = method_;
    if (method == Interpolation::trilinear) {
        if (const PhysicalTrilinear* fit = trilinear_fit(at.block, at.cell, field)) return (*fit)(p);
        method = Interpolation::isoparametric;
    }
    const Block& b = *blocks_[at.block];
    if (method == Interpolation::isoparametric) {
        // The values alone: no map to build.
        if (at.has_local) return weighted_sum(trilinear_weights(at.local), b.cells.values(at.cell, *b.fields[field]));
        ++shared_->interpolation.failed_inversions;
        method = Interpolation::inverse_distance;
    }
    const SampledCell& sampled = sampled_cell(at.block, at.cell);
    return corner_interpolation(method, sampled.corners, sampled.values[field], p);
}

std::optional<double> CurvilinearSampler::value(const glm::dvec3& p, LocatorHint& hint, std::size_t field) const {
    const auto at = locate(p, hint);
    if (!at) return std::nullopt;
    return value_at(*at, p, field);
}

std::optional<CurvilinearSampler::ValueAndGradient> CurvilinearSampler::value_and_gradient(const glm::dvec3& p,
                                                                                          LocatorHint& hint) const {
    const auto at = locate(p, hint);
    if (!at) return std::nullopt;
    const double v = value_at(*at, p, 0);
    if (method_ == Interpolation::trilinear)
        if (const PhysicalTrilinear* fit = trilinear_fit(at->block, at->cell, 0)) return ValueAndGradient{v, fit->gradient(p)};
    if ((method_ == Interpolation::trilinear || method_ == Interpolation::isoparametric) && at->has_local) {
        const SampledCell& sampled = sampled_cell(at->block, at->cell);
        return ValueAndGradient{v, isoparametric_gradient(sampled.map, sampled.values[0], at->local)};
    }
    const double h = 1e-3 * blocks_[at->block]->cells.size(at->cell);
    glm::dvec3 g(0.0);
    for (glm::length_t a = 0; a < 3; ++a) {
        glm::dvec3 e(0.0);
        e[a] = h;
        g[a] = (cell_value(at->block, at->cell, p + e, 0) - cell_value(at->block, at->cell, p - e, 0)) / (2.0 * h);
    }
    return ValueAndGradient{v, g};
}

void CurvilinearSampler::sample_row(const SampleRow& row, LocatorHint& hint, std::span<float> values,
                                    std::span<std::uint8_t> valid, std::size_t field) const {
    std::uint64_t fast = 0, outside = 0;
    // The corner values of the last cell the fast path answered in: a row
    // crosses a cell in a few points, each needing the same eight.
    std::uint32_t cached_block = ~0u, cached_cell = ~0u;
    CornerValues corner_values{};
    // Past the grid's edge a row stays outside for a run of points: there a
    // point no block may hold (PointLocator::may_hold) is outside without
    // the fast path's steps towards it from the last cell found, which must
    // fail (a cell it ends in holds p, so its box does), and without
    // locate(), which would ask may_hold first and answer the same.
    bool last_outside = false;
    const auto no_block_may_hold = [&](const glm::dvec3& p) {
        return std::none_of(blocks_.begin(), blocks_.end(), [&](const auto& b) { return b->locator.may_hold(p); });
    };
    for (std::size_t n = 0; n < row.count; ++n) {
        const std::size_t i = row.forward ? n : row.count - 1 - n;
        // OutputBox::node's arithmetic, so points and output planes agree bit for bit.
        const glm::dvec3 p(row.x0 + static_cast<double>(i) * row.dx, row.y, row.z);
        if (last_outside && no_block_may_hold(p)) {
            ++outside;
            continue;
        }
        std::optional<double> v;
        if (hint.has_previous && !earlier_block_may_hold(hint.previous.block, p)) {
            const Block& b = *blocks_[hint.previous.block];
            if (b.locator.advance_within(p, hint.walk)) {
                ++fast;
                hint.previous.cell = hint.walk.cell;
                hint.previous.local = hint.walk.hint.local;
                hint.previous.has_local = true;
                if (method_ == Interpolation::isoparametric) {
                    if (hint.walk.cell != cached_cell || hint.previous.block != cached_block) {
                        cached_block = hint.previous.block;
                        cached_cell = hint.walk.cell;
                        corner_values = b.cells.values(cached_cell, *b.fields[field]);
                    }
                    v = isoparametric_value(hint.previous.local, corner_values);
                } else {
                    v = value_at(hint.previous, p, field);
                }
            }
        }
        if (!v)
            if (const auto at = locate_by_walk_or_bins(p, hint)) v = value_at(*at, p, field);
        last_outside = !v;
        if (v && std::isfinite(*v)) {
            values[i] = static_cast<float>(*v);
            valid[i] = 1;
        }
    }
    CountShard& counts = shared_->counts[this_threads_shard()];
    counts.walk.fetch_add(fast, std::memory_order_relaxed);
    if (outside) counts.outside.fetch_add(outside, std::memory_order_relaxed);
}

}  // namespace hexray
