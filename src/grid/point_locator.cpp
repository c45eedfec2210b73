#include "grid/point_locator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "grid/row_inversion.h"

namespace hexray {
namespace {

double squared_distance(const glm::dvec3& a, const glm::dvec3& b) { return glm::dot(a - b, a - b); }

}  // namespace

const CellBins& PointLocator::bins() const {
    std::call_once(bins_once_, [&] { bins_ = std::make_unique<CellBins>(*cells_); });
    return *bins_;
}

void PointLocator::build_bins() const {
    if (cells_->usable_cell_count() > 0) bins();
}

CellIndex PointLocator::walk_to_nearest_node(CellIndex node, const glm::dvec3& p) const {
    const CurvilinearGrid& grid = cells_->grid();
    const CellRange& r = cells_->range();
    // Nodes of the carved cells: i0 ≤ i ≤ i1, and so on.
    const std::array<std::size_t, 3> lo{r.i0, r.j0, r.k0}, hi{r.i1, r.j1, r.k1};
    std::array<std::size_t, 3> at{node.i, node.j, node.k};
    double best = squared_distance(grid.point(at[0], at[1], at[2]), p);
    // Each move strictly shortens the distance, so the walk ends; nodes with
    // non-finite coordinates compare false and are never moved to.
    for (bool moved = true; moved;) {
        moved = false;
        std::array<std::size_t, 3> next = at;
        for (std::size_t axis = 0; axis < 3; ++axis)
            for (int step : {-1, 1}) {
                std::array<std::size_t, 3> n = at;
                if (step < 0 ? n[axis] == lo[axis] : n[axis] == hi[axis]) continue;
                n[axis] = step < 0 ? n[axis] - 1 : n[axis] + 1;
                if (const double d = squared_distance(grid.point(n[0], n[1], n[2]), p); d < best) {
                    best = d;
                    next = n;
                    moved = true;
                }
            }
        at = next;
    }
    return {at[0], at[1], at[2]};
}

// `cell` is moved to the neighbour only where there is one.
std::optional<std::uint32_t> PointLocator::neighbour_towards(CellIndex& cell, const glm::dvec3& local) const {
    const CellRange& r = cells_->range();
    const std::array<std::size_t, 3> lo{r.i0, r.j0, r.k0}, hi{r.i1, r.j1, r.k1};
    std::array<std::size_t, 3> n{cell.i, cell.j, cell.k};
    for (std::size_t a = 0; a < 3; ++a) {
        const double l = local[static_cast<glm::length_t>(a)];
        const int o = l < 0.0 ? -1 : l > 1.0 ? 1 : 0;
        if (o < 0 ? n[a] == lo[a] : o > 0 && n[a] + 1 == hi[a]) return std::nullopt;  // towards the boundary
        n[a] = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(n[a]) + o);
    }
    const std::uint32_t id = cells_->cell_id({n[0], n[1], n[2]});
    if (!cells_->usable(id)) return std::nullopt;
    cell = {n[0], n[1], n[2]};
    return id;
}

namespace {

// One cell along each axis the local coordinates leave [0, 1]³: the
// coordinates shifted to the neighbour's start Newton there.
void shift_hint(InversionHint& hint, const glm::dvec3& local) {
    for (glm::length_t a = 0; a < 3; ++a) hint.local[a] -= local[a] < 0.0 ? -1.0 : local[a] > 1.0 ? 1.0 : 0.0;
}

}  // namespace

// A few steps from cell to cell before R's walk: Newton's local coordinates
// in the previous cell, where they fall outside [0, 1]³, say which
// neighbour lies towards the point, and the shifted coordinates start
// Newton there.
std::optional<BlockLocation> PointLocator::step_cells(const glm::dvec3& p, std::uint32_t cell,
                                                      InversionHint& hint) const {
    CellIndex index = cells_->cell_index(cell);
    for (int step = 0; step < kCellSteps; ++step) {
        const auto local = cells_->map(cell).invert(p, hint);
        if (!local) return std::nullopt;
        if (within_cell(*local)) return BlockLocation{cell, CellContainment{glm::clamp(*local, 0.0, 1.0)}, hint};
        const auto next = neighbour_towards(index, *local);
        if (!next) return std::nullopt;
        shift_hint(hint, *local);
        cell = *next;
    }
    return std::nullopt;
}

namespace {

// Where owner() keeps the cell found without looking at its neighbours.
bool strictly_inside(const glm::dvec3& l) {
    const double t = kContainmentTolerance;
    return l.x > t && l.y > t && l.z > t && l.x < 1.0 - t && l.y < 1.0 - t && l.z < 1.0 - t;
}

// Newton's first guess from the last point; beyond this far outside the
// cell it is taken as the way to the neighbour without refining it there.
// The guess is off by about the square of the step in local units times
// the cell's curvature, well below this on any cell a row crosses in a few
// steps; a wrong neighbour costs only a step back.
constexpr double kClearlyOutside = 0.02;

bool clearly_outside(const glm::dvec3& l) {
    return glm::any(glm::lessThan(l, glm::dvec3(-kClearlyOutside))) ||
           glm::any(glm::greaterThan(l, glm::dvec3(1.0 + kClearlyOutside)));
}

}  // namespace

void PointLocator::move_walk(CellWalk& walk, std::uint32_t cell, const InversionHint& hint) const {
    if (walk.cell != cell) {
        walk.maps[walk.current] = cells_->map(cell);
        walk.index = cells_->cell_index(cell);
    }
    walk.cell = cell;
    walk.hint = hint;
    walk.has_before = false;
}

namespace {

// The next point's local coordinates from the last two of a row in one cell,
// where the step to p is the step before it (to rounding); else from the
// last one and J⁻¹ (the tangent).
glm::dvec3 predicted_local(const glm::dvec3& p, const CellWalk& walk) {
    const InversionHint& h = walk.hint;
    if (walk.has_before) {
        const glm::dvec3 step = p - h.world, before = h.world - walk.before_world;
        if (glm::dot(step - before, step - before) <= 1e-18 * glm::dot(step, step)) return 2.0 * h.local - walk.before_local;
    }
    return h.local + h.inverse_jacobian * (p - h.world);
}

}  // namespace

std::optional<BlockLocation> PointLocator::step_within(const glm::dvec3& p, CellWalk& walk) const {
    if (!advance_within(p, walk)) return std::nullopt;
    return BlockLocation{walk.cell, CellContainment{walk.hint.local}, walk.hint};
}

namespace {

// Member by member: the whole struct's copy was a `rep movs`, slow on the
// VMs measured (a fifth of advance_within's time once).
void copy_hint(InversionHint& to, const InversionHint& from) {
    to.local = from.local;
    to.world = from.world;
    to.inverse_jacobian[0] = from.inverse_jacobian[0];
    to.inverse_jacobian[1] = from.inverse_jacobian[1];
    to.inverse_jacobian[2] = from.inverse_jacobian[2];
}

}  // namespace

bool PointLocator::advance_within(const glm::dvec3& p, CellWalk& walk) const {
    if (walk.cell >= cells_->cell_count() || !cells_->usable(walk.cell)) return false;
    // The usual case: a step along an output row leaves the cell. The guess
    // from the last point says so, and where it says so clearly, Newton
    // there would only confirm it.
    const glm::dvec3 guess = predicted_local(p, walk);
    InversionHint hint;  // Newton's state, carried into the neighbours
    glm::dvec3 local;
    if (clearly_outside(guess) && walk.hint.inverse_jacobian != glm::dmat3(0.0)) {
        copy_hint(hint, walk.hint);
        hint.local = guess;
        hint.world = p;
        local = guess;
    } else {
        // In walk's own cell (most points of a row): inverted on walk.hint
        // itself, the point before kept for the secant and for a return to
        // it. Inverted on a copy that was then copied back, the copy was
        // read again at once in wider pieces than invert_along_row had
        // stored it in, and each such load waited for the stores to retire
        // (a third of this function's time).
        InversionHint before;
        copy_hint(before, walk.hint);
        const auto inverted = invert_along_row(walk.map(), p, walk.hint, &guess);
        if (!inverted) return false;  // walk.hint as it was
        if (strictly_inside(*inverted) && !cells_->collapsed(walk.cell)) {
            walk.has_before = true;  // the last point is in this cell too
            walk.before_local = before.local;
            walk.before_world = before.world;
            return true;
        }
        copy_hint(hint, walk.hint);
        copy_hint(walk.hint, before);
        if (within_cell(*inverted)) return false;  // near a face: owner()'s rule decides
        local = *inverted;
    }
    return advance_into_neighbours(p, walk, hint, local);
}

// advance_within's steps past walk's cell, from the local coordinates
// there: at most kCellSteps − 1 cells on.
bool PointLocator::advance_into_neighbours(const glm::dvec3& p, CellWalk& walk, InversionHint& hint,
                                           glm::dvec3 local) const {
    CellIndex index = walk.index;
    const std::size_t map = 1 - walk.current;  // a neighbour's map goes in the other slot, walk's own stays
    for (int step = 1; step < kCellSteps; ++step) {
        const auto next = neighbour_towards(index, local);
        if (!next) return false;
        shift_hint(hint, local);
        const std::uint32_t cell = *next;
        walk.maps[map] = cells_->map(cell);
        // The hint's J⁻¹ must be this cell's: the carried one is another
        // cell's, which says nothing of this one (it may be flat), so it is
        // rebuilt here at the shifted coordinates (Newton's first step)
        // before the chord method corrects with it.
        const auto inverse = inverse_jacobian_at(walk.maps[map], hint.local);
        hint.inverse_jacobian = inverse ? *inverse : glm::dmat3(0.0);  // zero: Newton decides
        const auto inverted = invert_along_row(walk.maps[map], p, hint);
        if (!inverted) return false;
        local = *inverted;
        if (strictly_inside(local) && !cells_->collapsed(cell)) {
            walk.has_before = false;
            walk.cell = cell;
            walk.index = index;
            walk.current = map;
            copy_hint(walk.hint, hint);
            return true;
        }
        if (within_cell(local)) return false;
    }
    return false;
}

std::optional<BlockLocation> PointLocator::from_walk(const glm::dvec3& p, std::uint32_t previous,
                                                     const InversionHint& hint) const {
    // Near the previous cell (output points closer together than cells, or
    // a few cells on): step there from cell to cell.
    if (cells_->box_holds(previous, p, 1.0)) {
        InversionHint carried = hint;
        if (const auto found = step_cells(p, previous, carried)) return found;
    }
    // R's walk from the previous cell's corner nearest p.
    const CurvilinearGrid& grid = cells_->grid();
    const CellIndex c = cells_->cell_index(previous);
    CellIndex start = c;
    double best = squared_distance(grid.point(c.i, c.j, c.k), p);
    for (std::size_t k = 1; k < 8; ++k) {
        const CellIndex n{c.i + (k & 1), c.j + ((k >> 1) & 1), c.k + ((k >> 2) & 1)};
        if (const double d = squared_distance(grid.point(n.i, n.j, n.k), p); d < best) {
            best = d;
            start = n;
        }
    }
    const CellIndex node = walk_to_nearest_node(start, p);
    // The cells around the node, in ascending id order.
    const CellRange& r = cells_->range();
    for (std::size_t dk = 0; dk < 2; ++dk)
        for (std::size_t dj = 0; dj < 2; ++dj)
            for (std::size_t di = 0; di < 2; ++di) {
                const CellIndex cell{node.i + di - 1, node.j + dj - 1, node.k + dk - 1};
                // Unsigned wrap-around below 0 fails the range test too.
                if (cell.i < r.i0 || cell.i >= r.i1 || cell.j < r.j0 || cell.j >= r.j1 || cell.k < r.k0 ||
                    cell.k >= r.k1)
                    continue;
                const std::uint32_t id = cells_->cell_id(cell);
                if (!cells_->usable(id)) continue;
                InversionHint fresh;
                if (const auto at = cells_->contains(id, p, fresh)) return BlockLocation{id, *at, fresh};
            }
    return std::nullopt;  // a local minimum (R's Figure 1), or p is outside
}

// The lowest cell with local coordinates at p; where only cells without
// them (collapsed at p: Newton failed) hold it, the lowest of those.
std::optional<BlockLocation> PointLocator::from_bins(const glm::dvec3& p) const {
    std::optional<BlockLocation> collapsed;
    for (std::uint32_t cell : bins().candidates(p)) {
        InversionHint fresh;
        const auto at = cells_->contains(cell, p, fresh);
        if (!at) continue;
        if (at->local) return BlockLocation{cell, *at, fresh, LocatorPath::fallback};
        if (!collapsed) collapsed = BlockLocation{cell, *at, fresh, LocatorPath::fallback};
    }
    return collapsed;
}

std::optional<BlockLocation> PointLocator::owner(const glm::dvec3& p, BlockLocation found) const {
    if (found.path == LocatorPath::fallback) return found;  // the bins' first is the lowest already
    if (!found.at.local || cells_->collapsed(found.cell)) return from_bins(p);
    const glm::dvec3& l = *found.at.local;
    const double t = kContainmentTolerance;
    // Offsets to the cells that may share the point's face, edge or vertex.
    std::array<std::array<int, 3>, 3> offsets{};
    std::array<std::size_t, 3> count{};
    for (glm::length_t a = 0; a < 3; ++a) {
        auto& o = offsets[static_cast<std::size_t>(a)];
        auto& n = count[static_cast<std::size_t>(a)];
        if (l[a] <= t) o[n++] = -1;
        o[n++] = 0;
        if (l[a] >= 1.0 - t) o[n++] = 1;
    }
    if (count[0] * count[1] * count[2] == 1) return found;  // strictly inside
    const CellIndex c = cells_->cell_index(found.cell);
    const CellRange& r = cells_->range();
    const std::array<std::size_t, 3> lo{r.i0, r.j0, r.k0}, hi{r.i1, r.j1, r.k1}, at{c.i, c.j, c.k};
    // The sharing cells in ascending id order (k, then j, then i offsets,
    // each ascending); where one is missing, p is on the usable cells'
    // boundary, where a cell with an unrelated id (across a seam) may share it.
    std::array<std::uint32_t, 27> sharing{};
    std::size_t shared = 0;
    for (std::size_t ok = 0; ok < count[2]; ++ok)
        for (std::size_t oj = 0; oj < count[1]; ++oj)
            for (std::size_t oi = 0; oi < count[0]; ++oi) {
                const std::array<int, 3> o{offsets[0][oi], offsets[1][oj], offsets[2][ok]};
                std::array<std::size_t, 3> n{};
                for (std::size_t a = 0; a < 3; ++a) {
                    n[a] = at[a] + static_cast<std::size_t>(o[a]);  // wraps below 0: caught next
                    if (n[a] < lo[a] || n[a] >= hi[a]) return from_bins(p);
                }
                const std::uint32_t id = cells_->cell_id({n[0], n[1], n[2]});
                if (!cells_->usable(id)) return from_bins(p);
                sharing[shared++] = id;
            }
    for (std::size_t s = 0; s < shared && sharing[s] < found.cell; ++s) {
        InversionHint fresh;
        if (const auto in = cells_->contains(sharing[s], p, fresh)) {
            if (!in->local || cells_->collapsed(sharing[s])) return from_bins(p);
            return BlockLocation{sharing[s], *in, fresh};
        }
    }
    return found;
}

bool PointLocator::may_hold(const glm::dvec3& p) const {
    // Far from every usable cell (another block's point, say): no reason to
    // build the bins; then the bins, where no cell's box holds p (outside
    // the grid, in a hole).
    const glm::dvec3 margin(kCellBoxMargin * glm::length(cells_->bounds_max() - cells_->bounds_min()));
    if (cells_->usable_cell_count() == 0 || !std::isfinite(p.x + p.y + p.z) || glm::any(glm::lessThan(p, cells_->bounds_min() - margin)) ||
        glm::any(glm::greaterThan(p, cells_->bounds_max() + margin)))
        return false;
    return bins().some_box_holds(p);
}

std::optional<BlockLocation> PointLocator::locate(const glm::dvec3& p, std::optional<std::uint32_t> previous,
                                                  const InversionHint& hint) const {
    if (!may_hold(p)) return std::nullopt;  // no walk
    if (previous && *previous < cells_->cell_count() && cells_->usable(*previous))
        if (auto found = from_walk(p, *previous, hint)) return owner(p, *found);
    return from_bins(p);
}

}  // namespace hexray
