#include "grid/cell_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "core/exact_predicates.h"
#include "grid/hex_cell.h"

namespace hexray {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

Point to_cgal(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

bool is_finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// What the predicates say about one cell before the grid's handedness is known.
struct CellFacts {
    bool non_finite = false;
    bool touches_invalid = false;
    bool degenerate = false;
    bool nonplanar_face = false;
    bool nonconvex = false;
    std::uint8_t positive_corners = 0, negative_corners = 0, zero_corners = 0;
};

struct CellCorners {
    std::array<std::size_t, 8> nodes{};
    std::array<Point, 8> points;
};

bool has_zero_length_edge(const CellCorners& c) {
    for (int bit : {1, 2, 4})
        for (int corner = 0; corner < 8; ++corner)
            if ((corner & bit) == 0 && c.points[static_cast<std::size_t>(corner)] ==
                                           c.points[static_cast<std::size_t>(corner | bit)])
                return true;
    return false;
}

bool has_nonplanar_face(const CellCorners& c) {
    for (const auto& face : kHexFaceCorners) {
        const auto p = [&](int v) {
            return c.points[static_cast<std::size_t>(face[static_cast<std::size_t>(v)])];
        };
        if (!CGAL::coplanar(p(0), p(1), p(2), p(3))) return true;
    }
    return false;
}

// Corner c's tetrahedron (c, c^1, c^2, c^4), its orientation corrected by the
// parity of c so that every corner of a right-handed cell is positive.
CGAL::Orientation corner_sign(const CellCorners& c, std::size_t corner) {
    const CGAL::Orientation o = CGAL::orientation(c.points[corner], c.points[corner ^ 1u],
                                                  c.points[corner ^ 2u], c.points[corner ^ 4u]);
    return std::popcount(corner) % 2 == 0 ? o : CGAL::opposite(o);
}

void count_corner_signs(const CellCorners& c, CellFacts& facts) {
    for (std::size_t corner = 0; corner < 8; ++corner) {
        const CGAL::Orientation o = corner_sign(c, corner);
        if (o == CGAL::POSITIVE)
            ++facts.positive_corners;
        else if (o == CGAL::NEGATIVE)
            ++facts.negative_corners;
        else
            ++facts.zero_corners;
    }
}

// The 12 triangles of hex_cell.h, judged as the renderer meets them: any with
// zero area makes the cell degenerate; any whose plane has corners strictly on
// both sides makes it non-convex.
void judge_triangles(const CurvilinearGrid& grid, const CellIndex& index, const CellCorners& c,
                     CellFacts& facts) {
    for (const NodeTriangle& t : cell_triangles(grid, index)) {
        const glm::dvec3 &a = grid.point(t[0]), &b = grid.point(t[1]), &d = grid.point(t[2]);
        if (is_zero_area_triangle(a, b, d)) {
            facts.degenerate = true;
            continue;
        }
        if (facts.nonconvex) continue;
        bool above = false, below = false;
        for (std::size_t corner = 0; corner < 8; ++corner) {
            if (std::find(t.begin(), t.end(), c.nodes[corner]) != t.end()) continue;
            const CGAL::Orientation o =
                CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(d), c.points[corner]);
            above = above || o == CGAL::POSITIVE;
            below = below || o == CGAL::NEGATIVE;
        }
        facts.nonconvex = above && below;
    }
}

CellFacts judge_cell(const CurvilinearGrid& grid, const CellIndex& index) {
    CellFacts facts;
    CellCorners c;
    c.nodes = cell_corner_nodes(grid, index);
    for (std::size_t corner = 0; corner < 8; ++corner) {
        const glm::dvec3& p = grid.point(c.nodes[corner]);
        facts.touches_invalid = facts.touches_invalid || !grid.is_valid(c.nodes[corner]);
        facts.non_finite = facts.non_finite || !is_finite(p);
        c.points[corner] = to_cgal(is_finite(p) ? p : glm::dvec3(0.0));
    }
    if (facts.non_finite) return facts;  // exact predicates need real numbers
    facts.degenerate = has_zero_length_edge(c);
    facts.nonplanar_face = has_nonplanar_face(c);
    judge_triangles(grid, index, c, facts);
    count_corner_signs(c, facts);
    return facts;
}

Handedness detect_handedness(const std::vector<CellFacts>& facts) {
    std::size_t positive = 0, negative = 0;
    for (const CellFacts& f : facts) {
        positive += f.positive_corners;
        negative += f.negative_corners;
    }
    return negative > positive ? Handedness::left : Handedness::right;
}

std::uint8_t flags_of(const CellFacts& f, Handedness handedness) {
    auto bit = [](CellFlag flag) { return static_cast<std::uint8_t>(flag); };
    std::uint8_t flags = f.touches_invalid || f.non_finite ? bit(CellFlag::touches_invalid) : 0;
    if (f.non_finite) return flags;
    const std::uint8_t wrong = handedness == Handedness::right ? f.negative_corners : f.positive_corners;
    const bool inverted = wrong > 0 || (!f.degenerate && f.zero_corners > 0);
    if (f.degenerate) flags |= bit(CellFlag::degenerate);
    if (inverted) flags |= bit(CellFlag::inverted);
    if (f.nonplanar_face) flags |= bit(CellFlag::nonplanar_face);
    if (f.nonconvex) flags |= bit(CellFlag::nonconvex);
    return flags;
}

void count_flags(CellClassification& out) {
    for (std::size_t cell = 0; cell < out.flags.size(); ++cell) {
        out.degenerate += out.has(cell, CellFlag::degenerate);
        out.inverted += out.has(cell, CellFlag::inverted);
        out.nonplanar_faces += out.has(cell, CellFlag::nonplanar_face);
        out.nonconvex += out.has(cell, CellFlag::nonconvex);
        out.touches_invalid += out.has(cell, CellFlag::touches_invalid);
    }
}

}  // namespace

std::size_t cell_linear_index(const CurvilinearGrid& grid, const CellIndex& cell) {
    const GridDims d = grid.dims();
    return cell.i + (d.nx - 1) * (cell.j + (d.ny - 1) * cell.k);
}

CellClassification classify_cells(const CurvilinearGrid& grid, Handedness handedness) {
    const GridDims d = grid.dims();
    std::vector<CellFacts> facts;
    facts.reserve(grid.cell_count());
    if (grid.cell_count() > 0)
        for (std::size_t k = 0; k + 1 < d.nz; ++k)
            for (std::size_t j = 0; j + 1 < d.ny; ++j)
                for (std::size_t i = 0; i + 1 < d.nx; ++i) facts.push_back(judge_cell(grid, {i, j, k}));

    CellClassification out;
    out.handedness = handedness == Handedness::detect ? detect_handedness(facts) : handedness;
    out.total = facts.size();
    out.flags.reserve(facts.size());
    for (const CellFacts& f : facts) out.flags.push_back(flags_of(f, out.handedness));
    count_flags(out);
    return out;
}

}  // namespace hexray
