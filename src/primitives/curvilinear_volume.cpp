#include "primitives/curvilinear_volume.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/exact_predicates.h"
#include "grid/hex_cell.h"

namespace hexray {
namespace {

// Offsets to the neighbour across each face, kHexFaceCorners order.
constexpr int kFaceOffsets[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// Half the median over cells of their smallest non-zero edge: a step that
// resolves typical cells without a world step fixed for the whole grid.
double half_median_smallest_edge(const CurvilinearGrid& grid) {
    const GridDims d = grid.dims();
    std::vector<double> smallest;
    for (std::size_t k = 0; k + 1 < d.nz; ++k)
        for (std::size_t j = 0; j + 1 < d.ny; ++j)
            for (std::size_t i = 0; i + 1 < d.nx; ++i) {
                const auto nodes = cell_corner_nodes(grid, {i, j, k});
                double m = std::numeric_limits<double>::infinity();
                for (int c = 0; c < 8; ++c)
                    for (int axis = 0; axis < 3; ++axis) {
                        const int other = c | (1 << axis);
                        if (other == c) continue;
                        const double e = glm::length(grid.point(nodes[static_cast<std::size_t>(other)]) -
                                                     grid.point(nodes[static_cast<std::size_t>(c)]));
                        if (e > 0.0 && std::isfinite(e)) m = std::min(m, e);
                    }
                if (std::isfinite(m)) smallest.push_back(m);
            }
    if (smallest.empty()) return 1.0;
    auto mid = smallest.begin() + static_cast<std::ptrdiff_t>(smallest.size() / 2);
    std::nth_element(smallest.begin(), mid, smallest.end());
    return 0.5 * *mid;
}

double half_mean_edge(const CurvilinearGrid& grid, const std::array<std::size_t, 8>& nodes) {
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
        for (int axis = 0; axis < 3; ++axis)
            if (!(c & (1 << axis)))
                sum += glm::length(grid.point(nodes[static_cast<std::size_t>(c | (1 << axis))]) -
                                   grid.point(nodes[static_cast<std::size_t>(c)]));
    return 0.5 * sum / 12.0;
}

// +1 where triangle t's corners, ascending, wind outwards of the unit cube
// (their normal (b − a) × (c − a) points out), −1 where inwards.
const std::array<int, 12>& outward_winding() {
    static const std::array<int, 12> table = [] {
        std::array<int, 12> w{};
        const auto corner = [](int c) { return glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1); };
        const auto& triangles = cell_corner_triangles();
        for (std::size_t t = 0; t < 12; ++t) {
            const auto [a, b, c] = triangles[t];
            const glm::dvec3 n = glm::cross(corner(b) - corner(a), corner(c) - corner(a));
            const std::size_t face = t / 2;
            const double out = (face & 1) ? 1.0 : -1.0;
            w[t] = n[static_cast<glm::length_t>(face / 2)] * out > 0.0 ? 1 : -1;
        }
        return w;
    }();
    return table;
}

// +1 for a cell whose (i, j, k) map is right-handed, −1 for a mirrored one
// (a left-handed grid): the sign of its volume by the divergence theorem
// over its 12 triangles.
int cell_handedness(const CellCorners& corners) {
    const auto& triangles = cell_corner_triangles();
    double six_volume = 0.0;
    for (std::size_t t = 0; t < 12; ++t) {
        const auto [a, b, c] = triangles[t];
        const glm::dvec3 pa = corners[static_cast<std::size_t>(a)] - corners[0];
        const glm::dvec3 pb = corners[static_cast<std::size_t>(b)] - corners[0];
        const glm::dvec3 pc = corners[static_cast<std::size_t>(c)] - corners[0];
        six_volume += outward_winding()[t] * glm::dot(pa, glm::cross(pb, pc));
    }
    return six_volume < 0.0 ? -1 : 1;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The sampler's field index: 0 the opacity field, 1 the colour field.
std::size_t field_index(FieldRole role) { return role == FieldRole::color ? 1 : 0; }

}  // namespace

// A ray through a cell's edge or vertex may touch it over no length: such a
// span is left out, since its exit would sort before its entry and leave it
// open for the rest of the ray.
void CurvilinearVolume::add_span(double t_entry, double t_exit, std::uint32_t self, std::uint32_t cell,
                                 IntersectionList& list) const {
    if (!(t_exit > t_entry)) return;
    const double step = cell_step_.empty() ? 0.0 : cell_step_[cell];
    list.add({t_entry, self, cell, IntersectionKind::volume_entry, step, 0.0});
    list.add({t_exit, self, cell, IntersectionKind::volume_exit, 0.0, 0.0});
}

CurvilinearVolume::CurvilinearVolume(std::shared_ptr<const CurvilinearGrid> grid,
                                     const CurvilinearVolumeSettings& settings, VolumeStyle style)
    : BatchedVolume(std::move(style), !settings.color_field.empty(), 2e-4 * half_median_smallest_edge(*grid)),
      grid_(std::move(grid)),
      serial_([] {
          static std::atomic<std::uint64_t> made{0};
          return ++made;
      }()),
      sampler_({CurvilinearBlock{grid_.get(), std::nullopt}}, settings.field, settings.color_field,
               settings.interpolation),
      cells_(&sampler_.cells(0)),
      fields_{&grid_->field(settings.field),
              settings.color_field.empty() ? &grid_->field(settings.field) : &grid_->field(settings.color_field)},
      strategy_(settings.strategy),
      step_(settings.step > 0.0 ? settings.step : 0.0) {
    const std::size_t cells = grid_->cell_count();
    // Cell ids and first nodes are 32-bit (and ~0u means "no cell"): a grid
    // past that is refused by name rather than wrapped around.
    if (grid_->points().size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("a curvilinear volume holds at most 4294967294 nodes; this grid has " +
                                std::to_string(grid_->points().size()));
    zero_area_.assign(cells, 0);
    for (std::uint32_t c = 0; c < cells; ++c) {
        if (!cell_usable(c)) continue;
        const auto triangles = cell_triangles(*grid_, cell_index(c));
        for (std::size_t t = 0; t < 12; ++t)
            if (is_zero_area_triangle(grid_->point(triangles[t][0]), grid_->point(triangles[t][1]),
                                      grid_->point(triangles[t][2])))
                zero_area_[c] = static_cast<std::uint16_t>(zero_area_[c] | (1u << t));
    }
    if (step_ == 0.0) {
        cell_step_.assign(cells, 0.0f);
        for (std::uint32_t c = 0; c < cells; ++c)
            if (cell_usable(c)) cell_step_[c] = static_cast<float>(half_mean_edge(*grid_, cell_corner_nodes(*grid_, cell_index(c))));
    }
    find_boundary_faces();
}

std::size_t CurvilinearVolume::table_bytes_per_cell() {
    return sizeof(std::uint8_t) + sizeof(std::uint16_t) + sizeof(float) + 2 * sizeof(BoundaryFace) + CurvilinearSampler::table_bytes_per_cell();
}

std::size_t CurvilinearVolume::usable_cell_count() const {
    return cells().usable_cell_count();
}

std::array<std::size_t, 8> CurvilinearVolume::corner_nodes(std::uint32_t cell) const {
    std::array<std::size_t, 8> nodes;
    const std::size_t first = first_node(cell);
    for (std::size_t c = 0; c < 8; ++c) nodes[c] = first + cells().corner_offset(c);
    return nodes;
}

std::optional<std::uint32_t> CurvilinearVolume::neighbour(std::uint32_t cell, int face) const {
    const CellIndex c = cell_index(cell);
    const long i = static_cast<long>(c.i) + kFaceOffsets[face][0];
    const long j = static_cast<long>(c.j) + kFaceOffsets[face][1];
    const long k = static_cast<long>(c.k) + kFaceOffsets[face][2];
    if (i < 0 || j < 0 || k < 0 || i >= static_cast<long>(cells().cells_along(0)) ||
        j >= static_cast<long>(cells().cells_along(1)) || k >= static_cast<long>(cells().cells_along(2)))
        return std::nullopt;
    const std::uint32_t n = cell_id({static_cast<std::size_t>(i), static_cast<std::size_t>(j), static_cast<std::size_t>(k)});
    if (!cell_usable(n)) return std::nullopt;
    return n;
}

void CurvilinearVolume::find_boundary_faces() {
    open_faces_.assign(cells().cell_count(), 0);
    for (std::uint32_t c = 0; c < cells().cell_count(); ++c) {
        if (!cell_usable(c)) continue;
        for (int f = 0; f < 6; ++f) {
            if (neighbour(c, f)) {
                open_faces_[c] = static_cast<std::uint8_t>(open_faces_[c] | (1u << f));
                continue;
            }
            CellCorners corners{};
            const auto nodes = corner_nodes(c);
            for (std::size_t k = 0; k < 8; ++k) corners[k] = grid_->point(nodes[k]);
            const int hand = cell_handedness(corners);
            std::uint8_t outward = 0;
            for (int h = 0; h < 2; ++h)
                if (hand * outward_winding()[static_cast<std::size_t>(2 * f + h)] > 0) outward |= static_cast<std::uint8_t>(1u << h);
            boundary_faces_.push_back({c, static_cast<std::uint8_t>(f), outward});
        }
    }
}

// Footprints are clipped at the eye plane (screen_footprint.h), so cells
// and faces behind the eye or outside the view are never candidates. The
// walk's elements are the boundary faces and, after them, the cells a ray
// may start in (start_cells).
Bounds CurvilinearVolume::world_bounds() const {
    Bounds b;
    for (std::size_t n = 0; n < grid_->node_count(); ++n)
        if (grid_->is_valid(n)) b.add(grid_->points()[n]);
    return b;
}

std::vector<ScreenFootprint> CurvilinearVolume::prepare(const Camera& camera) {
    std::vector<FootprintPoint> points;
    points.reserve(grid_->node_count());
    for (const auto& p : grid_->points()) points.push_back(footprint_point(camera, p));
    const auto cell_footprint = [&](std::uint32_t c) {
        FootprintBuilder b(camera);
        for (std::size_t n : corner_nodes(c)) b.add(points[n]);
        return b.finish();
    };
    std::vector<ScreenFootprint> footprints;
    if (strategy_ == CellStrategy::scanline) {
        footprints.resize(cells().cell_count());
        for (std::uint32_t c = 0; c < cells().cell_count(); ++c)
            if (cell_usable(c)) footprints[c] = cell_footprint(c);
        return footprints;
    }
    footprints.reserve(boundary_faces_.size());
    for (const BoundaryFace& face : boundary_faces_) {
        const auto nodes = corner_nodes(face.cell);
        FootprintBuilder b(camera);
        for (int corner : kHexFaceCorners[face.face]) b.add(points[nodes[static_cast<std::size_t>(corner)]]);
        footprints.push_back(b.finish());
    }
    find_start_cells(camera, points);
    for (std::uint32_t c : start_cells_) footprints.push_back(cell_footprint(c));
    return footprints;
}

// Rays leave a perspective eye, or an orthographic camera's eye plane, so a
// ray can only start inside a cell that reaches across that plane (and, for
// a perspective camera, whose box holds the eye). Which of them holds a
// ray's origin is decided per ray by the parity of its crossings, the rule
// the scanline strategy's cells follow too.
void CurvilinearVolume::find_start_cells(const Camera& camera, const std::vector<FootprintPoint>& points) {
    start_cells_.clear();
    for (std::uint32_t c = 0; c < cells().cell_count(); ++c) {
        if (!cell_usable(c)) continue;
        ViewPoint lo{kInfinity, kInfinity, kInfinity}, hi{-kInfinity, -kInfinity, -kInfinity};
        for (std::size_t n : corner_nodes(c)) {
            const ViewPoint& v = points[n].view;
            lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.depth, v.depth)};
            hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.depth, v.depth)};
        }
        // A margin of rounding: a cell that merely touches the plane or the eye is kept.
        const double margin = 1e-9 * std::max({hi.x - lo.x, hi.y - lo.y, hi.depth - lo.depth});
        if (!(lo.depth <= margin && hi.depth > 0.0)) continue;
        if (camera.perspective() && !(lo.x <= margin && hi.x >= -margin && lo.y <= margin && hi.y >= -margin)) continue;
        start_cells_.push_back(c);
    }
}

void CurvilinearVolume::hit_cell(const RayTriangleFrame& frame, std::uint32_t cell, std::vector<CellHit>& hits,
                                 int only_face) const {
    hits.clear();
    const auto corners = corner_nodes(cell);
    // Each corner projected once for the cell's triangles; a corner's
    // projection depends only on the corner, so neighbours agree bit for bit,
    // and each triangle's corners come in ascending node order in both cells
    // of a face (cell_corner_triangles).
    std::array<ProjectedVertex, 8> projected;
    if (only_face < 0)
        for (std::size_t c = 0; c < 8; ++c) projected[c] = project_vertex(frame, grid_->point(corners[c]));
    else  // a boundary face: its 4 corners are all its 2 triangles use
        for (int c : kHexFaceCorners[static_cast<std::size_t>(only_face)])
            projected[static_cast<std::size_t>(c)] = project_vertex(frame, grid_->point(corners[static_cast<std::size_t>(c)]));
    const auto& triangles = cell_corner_triangles();
    const std::size_t first = only_face < 0 ? 0 : 2 * static_cast<std::size_t>(only_face);
    const std::size_t end = only_face < 0 ? 12 : first + 2;
    for (std::size_t t = first; t < end; ++t) {
        if (zero_area_[cell] & (1u << t)) continue;  // decided exactly, once
        const CornerTriangle& c = triangles[t];
        const ProjectedVertex &a = projected[static_cast<std::size_t>(c[0])], &b = projected[static_cast<std::size_t>(c[1])],
                              &d = projected[static_cast<std::size_t>(c[2])];
        const EdgeFunction u = edge_function(b, d), v = edge_function(d, a), w = edge_function(a, b);
        if (u.sign == 0 || u.sign != v.sign || u.sign != w.sign) continue;
        const auto hit = hit_from_edges(frame, a, b, d, u.value, v.value, w.value, u.sign);
        if (hit) hits.push_back({hit->t, static_cast<int>(t), u.sign});
    }
    if (hits.size() > 1)
        std::sort(hits.begin(), hits.end(), [](const CellHit& x, const CellHit& y) { return x.t < y.t; });
}

void CurvilinearVolume::intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                                  IntersectionList& list) const {
    if (strategy_ == CellStrategy::scanline) intersect_cells(ray, candidates, self, list);
    else walk_from_boundary(ray, candidates, self, list);
}

void CurvilinearVolume::intersect_cells(const Ray& ray, std::span<const ElementId> cells, std::uint32_t self,
                                        IntersectionList& list) const {
    const RayTriangleFrame frame(ray);
    thread_local std::vector<CellHit> hits;
    for (ElementId cell : cells) {
        hit_cell(frame, cell, hits);
        // An odd count: the ray starts inside the cell. A non-convex cell
        // gives more than two hits: consecutive hits pair into spans.
        std::size_t first = 0;
        if (hits.size() % 2 == 1) {
            add_span(ray.t_min, hits[0].t, self, cell, list);
            first = 1;
        }
        for (std::size_t h = first; h + 1 < hits.size(); h += 2) add_span(hits[h].t, hits[h + 1].t, self, cell, list);
    }
}

CurvilinearVolume::WalkedCell CurvilinearVolume::walked_cell(const RayTriangleFrame& frame, std::uint32_t cell) const {
    WalkedCell walked{cell, first_node(cell), {}};
    for (std::size_t k = 0; k < 8; ++k)
        walked.corners[k] = project_vertex(frame, grid_->point(walked.first_node + cells().corner_offset(k)));
    return walked;
}

// Where a ray crosses several triangles at one depth (through a vertex or an
// edge), the order it crosses them in is the perturbed ray's (ray_triangle.h:
// the origin moved by (ε, ε²) in the ray's frame): there each crossing's depth
// moves by the slope of its triangle's plane, z = z0 + gx·x + gy·y, so ties
// are broken by gx, then gy. Depths that agree to rounding (an edge's
// crossing computed from different third corners) count as a tie.
bool CurvilinearVolume::crossed_before(const WalkedCell& cell, const ExitHit& a, const ExitHit& b) {
    double deepest = 0.0;
    for (const ProjectedVertex& v : cell.corners) deepest = std::max(deepest, std::abs(v.z));
    if (std::abs(a.t - b.t) > 1e-12 * deepest) return a.t < b.t;
    const auto slope = [&](int triangle) {
        if (triangle < 0) return std::array<double, 2>{-std::numeric_limits<double>::infinity(), 0.0};  // the ray's start
        const CornerTriangle& c = cell_corner_triangles()[static_cast<std::size_t>(triangle)];
        const ProjectedVertex &p = cell.corners[static_cast<std::size_t>(c[0])], &q = cell.corners[static_cast<std::size_t>(c[1])],
                              &r = cell.corners[static_cast<std::size_t>(c[2])];
        const glm::dvec3 n = glm::cross(glm::dvec3(q.x - p.x, q.y - p.y, q.z - p.z), glm::dvec3(r.x - p.x, r.y - p.y, r.z - p.z));
        return std::array<double, 2>{-n.x / n.z, -n.y / n.z};
    };
    return slope(a.triangle) < slope(b.triangle);
}

// The exit may lie on the entry's face where a non-planar face folds, so
// only the entry triangle itself is left out. A non-convex cell may be hit
// more than twice: the first crossing after the entry's, in the perturbed
// ray's order, is where the ray leaves. The sign tests decide exactly, and
// consistently between neighbours, which triangles the ray crosses; the
// depths are only rounded, and ill-conditioned where a ray in a face's plane
// sees the face nearly edge-on. So where no crossing follows the entry's the
// latest one is the exit, at the entry's depth: the walk goes on rather than
// lose the rest of the ray, and since each span starts where the last ended
// their lengths add up to the distance between the ray's boundary entry and
// exit, which are well conditioned. Each of the 18 edges' functions is
// evaluated once, lower corner to higher; a triangle takes them with the sign
// its own orientation gives, the same values intersect_projected would compute.
std::optional<CurvilinearVolume::ExitHit> CurvilinearVolume::find_exit(const RayTriangleFrame& frame,
                                                                       const WalkedCell& cell, int entry_triangle,
                                                                       double t_entry) const {
    // The constant tables, so the loops unroll over fixed corners and bits.
    constexpr const auto& triangles = kCellCornerTriangles;
    constexpr const auto& edges = kCellCornerEdges;
    constexpr const auto& of_triangle = kTriangleEdges;
    // edge_function's value and sign, with the signs gathered as bit masks
    // without a branch per edge: only an edge function that is exactly zero
    // (or NaN) takes perturbed_sign's branches, and that is rare.
    std::array<double, kCellEdgeCount> e;
#pragma GCC unroll 18
    for (std::size_t i = 0; i < kCellEdgeCount; ++i)
        e[i] = edge_value(cell.corners[static_cast<std::size_t>(edges[i][0])],
                          cell.corners[static_cast<std::size_t>(edges[i][1])]);
    unsigned positive = 0, negative = 0;  // bit i: edge i's perturbed sign
#pragma GCC unroll 18
    for (std::size_t i = 0; i < kCellEdgeCount; ++i) {
        positive |= static_cast<unsigned>(e[i] > 0.0) << i;
        negative |= static_cast<unsigned>(e[i] < 0.0) << i;
    }
    constexpr unsigned kAllEdges = (1u << kCellEdgeCount) - 1;
    for (unsigned zero = ~(positive | negative) & kAllEdges; zero != 0; zero &= zero - 1) {
        const auto i = static_cast<std::size_t>(std::countr_zero(zero));
        const int sign = detail::perturbed_sign(e[i], cell.corners[static_cast<std::size_t>(edges[i][0])],
                                                cell.corners[static_cast<std::size_t>(edges[i][1])]);
        positive |= static_cast<unsigned>(sign > 0) << i;
        negative |= static_cast<unsigned>(sign < 0) << i;
    }
    unsigned skipped = zero_area_[cell.id];  // zero area: decided exactly, once
    if (entry_triangle >= 0) skipped |= 1u << entry_triangle;
    // The triangles whose three edge functions share a non-zero sign
    // (u = E(b→c), v = E(c→a) = −E(a→c), w = E(a→b)), found without a
    // branch per triangle: which ones the ray crosses is unpredictable. With
    // a→c's bit flipped, a triangle's three non-zero signs agree where its
    // bits of `positive` are all set (up) or all clear (down).
    const unsigned nonzero = positive | negative;
    unsigned candidates = 0;
#pragma GCC unroll 12
    for (std::size_t t = 0; t < 12; ++t) {
        const auto [ab, ac, bc] = of_triangle[t];
        const unsigned mask = (1u << ab) | (1u << ac) | (1u << bc);
        const unsigned agreed = (positive ^ (1u << ac)) & mask;
        const bool crossed = (nonzero & mask) == mask && (agreed == 0 || agreed == mask);
        candidates |= static_cast<unsigned>(crossed) << t;
    }
    candidates &= ~skipped;
    std::array<ExitHit, 12> crossed;
    std::size_t count = 0;
    for (; candidates != 0; candidates &= candidates - 1) {
        const auto t = static_cast<std::size_t>(std::countr_zero(candidates));
        const auto [ab, ac, bc] = of_triangle[t];
        const int sign = (positive >> bc) & 1u ? 1 : -1;  // a candidate's signs are all non-zero
        const CornerTriangle& c = triangles[t];
        const auto hit = hit_from_edges(frame, cell.corners[static_cast<std::size_t>(c[0])],
                                        cell.corners[static_cast<std::size_t>(c[1])],
                                        cell.corners[static_cast<std::size_t>(c[2])], e[bc], -e[ac], e[ab], sign);
        if (hit) crossed[count++] = ExitHit{hit->t, static_cast<int>(t)};
    }
    if (count == 0) return std::nullopt;
    if (count == 1) return ExitHit{std::max(crossed[0].t, t_entry), crossed[0].triangle};  // a convex cell's one way out
    const ExitHit entry{t_entry, entry_triangle};
    std::optional<ExitHit> next;
    ExitHit latest = crossed[0];
    for (std::size_t i = 0; i < count; ++i) {
        if (crossed_before(cell, entry, crossed[i]) && (!next || crossed_before(cell, crossed[i], *next))) next = crossed[i];
        if (crossed_before(cell, latest, crossed[i])) latest = crossed[i];
    }
    ExitHit exit = next ? *next : latest;
    exit.t = std::max(exit.t, t_entry);
    return exit;
}

// Into the neighbour across `face`: the 4 corners of the shared face keep
// their projections (bit for bit the ones the neighbour would compute), the
// other 4 are projected.
void CurvilinearVolume::step_across(const RayTriangleFrame& frame, int face, WalkedCell& cell) const {
    const auto axis = static_cast<std::size_t>(face / 2);
    const std::size_t bit = std::size_t{1} << axis;
    const bool up = (face & 1) != 0;
    if (up) {
        cell.id += static_cast<std::uint32_t>(cells().cell_stride(axis));
        cell.first_node += cells().node_stride(axis);
    } else {
        cell.id -= static_cast<std::uint32_t>(cells().cell_stride(axis));
        cell.first_node -= cells().node_stride(axis);
    }
    // In place, without a branch per corner: the exit face's corners become
    // the new cell's opposite face (the axis bit flipped), then the exit
    // face's corners are the new ones.
    const auto& shared = kHexFaceCorners[static_cast<std::size_t>(face)];
#pragma GCC unroll 4
    for (const int c : shared) cell.corners[static_cast<std::size_t>(c) ^ bit] = cell.corners[static_cast<std::size_t>(c)];
#pragma GCC unroll 4
    for (const int c : shared)
        cell.corners[static_cast<std::size_t>(c)] =
            project_vertex(frame, grid_->point(cell.first_node + cells().corner_offset(static_cast<std::size_t>(c))));
}

double CurvilinearVolume::walk_cells(const RayTriangleFrame& frame, WalkedCell cell, int entry_triangle,
                                     double t_entry, std::uint32_t self, IntersectionList& list) const {
    const auto& across = triangles_across_faces();
    for (std::size_t steps = 0; steps <= cells().cell_count(); ++steps) {
        const auto exit = find_exit(frame, cell, entry_triangle, t_entry);
        if (!exit) return t_entry;  // no way out (every other face seen edge-on): the walk ends
        add_span(t_entry, exit->t, self, cell.id, list);
        const int face = exit->triangle / 2;
        if (!(open_faces_[cell.id] & (1u << face))) return exit->t;  // out through a boundary face
        step_across(frame, face, cell);
        entry_triangle = across[static_cast<std::size_t>(exit->triangle)];
        t_entry = exit->t;
    }
    return t_entry;
}

// A ray crosses a triangle wound outwards from outside exactly where its
// perturbed edge functions are positive (Woop's determinant is minus the
// projected normal's depth component).
bool CurvilinearVolume::enters(const BoundaryFace& face, const CellHit& hit) {
    const bool wound_out = (face.outward >> (hit.triangle & 1)) & 1u;
    return (hit.sign > 0) == wound_out;
}

void CurvilinearVolume::walk_from_boundary(const Ray& ray, std::span<const ElementId> faces, std::uint32_t self,
                                           IntersectionList& list) const {
    const RayTriangleFrame frame(ray);
    struct BoundaryHit {
        CellHit hit;
        std::uint32_t cell;
    };
    thread_local std::vector<BoundaryHit> entries;
    thread_local std::vector<CellHit> hits;
    thread_local std::vector<ElementId> starts;
    entries.clear();
    starts.clear();
    for (ElementId f : faces) {
        if (f >= boundary_faces_.size()) {
            starts.push_back(start_cells_[f - boundary_faces_.size()]);
            continue;
        }
        const BoundaryFace& face = boundary_faces_[f];
        hit_cell(frame, face.cell, hits, face.face);
        // Only entries start a walk: a ray leaving through a boundary face
        // was walked out of it, and is never walked back into its cell.
        for (const CellHit& h : hits)
            if (enters(face, h)) entries.push_back({h, face.cell});
    }
    std::sort(entries.begin(), entries.end(), [](const BoundaryHit& a, const BoundaryHit& b) {
        return std::tie(a.hit.t, a.cell) < std::tie(b.hit.t, b.cell);
    });
    double done = -std::numeric_limits<double>::infinity();
    if (const auto start = start_cell(frame, starts))  // the ray starts inside the grid
        done = walk_cells(frame, walked_cell(frame, *start), -1, ray.t_min, self, list);
    for (const BoundaryHit& e : entries) {
        if (e.hit.t < done) continue;  // passed while walking (equal: across a seam, the other side)
        done = std::max(done, walk_cells(frame, walked_cell(frame, e.cell), e.hit.triangle, e.hit.t, self, list));
    }
}

// A ray starts in the cell it crosses an odd number of times (past t_min):
// the perturbed crossings make that exactly one cell where the origin lies
// on a shared face, edge or vertex, the one the ray goes into.
std::optional<std::uint32_t> CurvilinearVolume::start_cell(const RayTriangleFrame& frame,
                                                           std::span<const ElementId> starts) const {
    thread_local std::vector<CellHit> hits;
    for (ElementId cell : starts) {
        hit_cell(frame, cell, hits);
        if (hits.size() % 2 == 1) return cell;
    }
    return std::nullopt;
}

glm::dvec3 CurvilinearVolume::gradient_at(const glm::dvec3& world, std::uint32_t element) const {
    if (const auto g = sampler_.cell_gradient(0, element, world)) return *g;
    return central_differences(*this, world, element);
}

std::optional<double> CurvilinearVolume::value_at(const glm::dvec3& world, std::uint32_t element,
                                                  FieldRole role, VolumeRayState* state) const {
    if (!state) return sampler_.cell_value(0, element, world, field_index(role));
    return sampler_.cell_value(0, element, world, field_index(role), &state->hint_element, &state->hint);
}

const CurvilinearVolume::ChordCell& CurvilinearVolume::chord_cell(std::uint32_t cell) const {
    thread_local ChordCell last;
    if (last.volume == serial_ && last.cell == cell) return last;
    last.volume = serial_;
    last.cell = cell;
    // BlockCells' gathers and the map are inline: no calls or copies for the
    // one cell a ray crosses, every time.
    last.map = cells().map(cell);
    last.fields[0] = corner_monomials(cells().values(cell, *fields_[0]));
    // The colour field's only where cubics are asked for it (has_color_field).
    if (has_color_field())
        last.fields[1] = fields_[1] != fields_[0] ? corner_monomials(cells().values(cell, *fields_[1])) : last.fields[0];
    return last;
}

bool CurvilinearVolume::cubics_along(const Ray& ray, std::uint32_t element, double ta, double tb, double tolerance,
                                     VolumeRayState& state, SegmentCubic& opacity, SegmentCubic& color) const {
    if (sampler_.method() == Interpolation::isoparametric)
        return isoparametric_cubics(ray, element, ta, tb, tolerance, state, opacity, color);
    if (sampler_.method() != Interpolation::trilinear) return false;
    const PhysicalTrilinear* f0 = sampler_.cell_fit(0, element, 0);
    const PhysicalTrilinear* f1 = has_color_field() ? sampler_.cell_fit(0, element, 1) : f0;
    if (!f0 || !f1) return false;  // singular: the isoparametric fallback, point by point
    const glm::dvec3 p0 = ray.at(ta), p1 = ray.at(tb);
    opacity = cubic_along(*f0, p0, p1);
    color = has_color_field() ? cubic_along(*f1, p0, p1) : opacity;
    return true;
}

namespace {

// ∇ in local coordinates of a trilinear polynomial given by its monomials.
glm::dvec3 local_gradient(const TrilinearMonomials& m, const glm::dvec3& l) {
    return {m[1] + m[4] * l.y + m[5] * l.z + m[7] * l.y * l.z, m[2] + m[4] * l.x + m[6] * l.z + m[7] * l.x * l.z,
            m[3] + m[5] * l.x + m[6] * l.y + m[7] * l.x * l.y};
}

}  // namespace

bool CurvilinearVolume::isoparametric_cubics(const Ray& ray, std::uint32_t element, double ta, double tb,
                                             double tolerance, VolumeRayState& state, SegmentCubic& opacity,
                                             SegmentCubic& color) const {
    const ChordCell& cell = chord_cell(element);
    const glm::dvec3 p0 = ray.at(ta), p1 = ray.at(tb);
    sampler_.carry_hint(0, element, state.hint_element, state.hint);
    // Entering from a face neighbour's stretch that ended here, the hint
    // already holds this point's local coordinates, carried across the face
    // (Newton's answer there, within its tolerance): no solve, once the map
    // confirms them (a stride apart is not always a neighbour).
    const auto close = [&](const glm::dvec3& l) {
        const glm::dvec3 r = p0 - cell.map(l);
        return glm::dot(r, r) <= 1e-18 * cell.map.size() * cell.map.size();
    };
    const bool carried = state.hint.world == p0 && state.hint.inverse_jacobian != glm::dmat3(0.0) && close(state.hint.local);
    const auto l0 = carried ? std::optional(state.hint.local) : cell.map.invert(p0, state.hint);
    if (!l0) return false;
    const auto l1 = cell.map.invert(p1, state.hint);
    if (!l1) return false;
    // How far the chord's middle is from the ray's: the first Newton step
    // from it, through J⁻¹ at the back (close by), and what that step would
    // change in each field.
    const glm::dvec3 middle = 0.5 * (*l0 + *l1);
    const glm::dvec3 step = state.hint.inverse_jacobian * (0.5 * (p0 + p1) - cell.map(middle));
    for (int f = 0; f < (has_color_field() ? 2 : 1); ++f)
        if (!(std::abs(glm::dot(local_gradient(cell.fields[static_cast<std::size_t>(f)], middle), step)) <= tolerance))
            return false;
    opacity = cubic_along(cell.fields[0], *l0, *l1 - *l0);
    color = has_color_field() ? cubic_along(cell.fields[1], *l0, *l1 - *l0) : opacity;
    return true;
}

}  // namespace hexray
