#pragma once
// Every cell of a curvilinear grid classified once, with CGAL's exact
// predicates, so no epsilon decides what is degenerate or inverted. The
// checks judge the 12 triangles of grid/hex_cell.h, the ones the renderer
// intersects.
//
// - degenerate: a zero-length edge, or a zero-area (collinear) triangle among
//   the 12.
// - inverted: a corner tetrahedron of the wrong orientation. The 8 corner
//   tetrahedra are each corner c with its three edge neighbours, taken in the
//   order of their index directions i, j, k (corners c^1, c^2, c^4); its
//   orientation times (−1)^(di+dj+dk) is the sign of the trilinear map's
//   Jacobian at that corner (Verdict's and VTK's hexahedron Jacobian). A cell
//   is inverted where any corner has the sign opposite to the grid's
//   handedness, or — in a cell that is not degenerate — a zero sign (a
//   flattened, tangled corner). A degenerate cell's zero corners come from its
//   collapse, so a wedge or a fully collapsed cell is degenerate, not inverted.
// - nonplanar face: the 4 corners of one of its faces are not coplanar.
// - nonconvex: the plane of one of its non-degenerate triangles has cell
//   corners strictly on both sides.
// - touches_invalid: a corner is blanked (iblank 0) or not finite. Cells with
//   a non-finite corner get only this flag; blanked corners keep their
//   coordinates, so those cells are classified as well.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/curvilinear_grid.h"

namespace hexray {

enum class CellFlag : std::uint8_t {
    degenerate = 1 << 0,
    inverted = 1 << 1,
    nonplanar_face = 1 << 2,
    nonconvex = 1 << 3,
    touches_invalid = 1 << 4,
};

/// Which way round the grid's (i, j, k) directions are in space. PLOT3D grids
/// come both ways, so by default the majority of the non-zero corner
/// orientations decides (a tie means right-handed).
enum class Handedness { detect, right, left };

struct CellClassification {
    /// One byte of CellFlag bits per cell; cell (i, j, k) is i + (nx−1)·(j + (ny−1)·k).
    std::vector<std::uint8_t> flags;
    std::size_t total = 0, degenerate = 0, inverted = 0, nonplanar_faces = 0, nonconvex = 0,
                touches_invalid = 0;
    /// The handedness the inverted test used (right or left, never detect).
    Handedness handedness = Handedness::right;

    bool has(std::size_t cell, CellFlag flag) const {
        return (flags[cell] & static_cast<std::uint8_t>(flag)) != 0;
    }
};

/// `nonplanar_faces` counts cells with at least one non-planar face.
CellClassification classify_cells(const CurvilinearGrid& grid, Handedness handedness = Handedness::detect);

/// The linear cell index of cell (i, j, k).
std::size_t cell_linear_index(const CurvilinearGrid& grid, const CellIndex& cell);

}  // namespace hexray
