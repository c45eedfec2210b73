#include "resample/carving.h"

#include <string>

#include "core/error.h"

namespace hexray {

CellRange carve_cells(const NodeRanges& ranges, GridDims dims) {
    const std::array<std::size_t, 3> nodes{dims.nx, dims.ny, dims.nz};
    std::array<std::size_t, 6> cells{};
    for (int a = 0; a < 3; ++a) {
        const auto range = ranges.axes[a].value_or(std::array<std::size_t, 2>{0, nodes[a] - 1});
        const std::string axis(1, "ijk"[a]);
        const std::string text = std::to_string(range[0]) + ":" + std::to_string(range[1]);
        if (range[1] >= nodes[a])
            throw InputError("--carve: " + axis + " range " + text + " runs past the grid's last node " +
                             std::to_string(nodes[a] - 1) + " (expected node indices 0 to " +
                             std::to_string(nodes[a] - 1) + ")");
        if (range[0] >= range[1])
            throw InputError("--carve: " + axis + " range " + text +
                             " holds no cell (expected i0 < i1: inclusive node indices, at least 2 nodes)");
        cells[2 * a] = range[0];
        cells[2 * a + 1] = range[1];
    }
    return CellRange{cells[0], cells[1], cells[2], cells[3], cells[4], cells[5]};
}

GridDims carved_dims(const CellRange& c) { return {c.i1 - c.i0 + 1, c.j1 - c.j0 + 1, c.k1 - c.k0 + 1}; }

CellRange all_cells(GridDims d) {
    // A grid one node thick along an axis has no cell; its range stays empty.
    auto last = [](std::size_t n) { return n > 0 ? n - 1 : 0; };
    return CellRange{0, last(d.nx), 0, last(d.ny), 0, last(d.nz)};
}

}  // namespace hexray
