#include "resample/structured_points.h"

#include <algorithm>
#include <cmath>

#include "resample/local_spacing.h"

namespace hexray {

void append_structured_points(const CurvilinearGrid& grid, const std::string& field, const CellRange& cells,
                              SplatPoints& points, std::vector<double>* spacing) {
    const std::vector<float>& values = grid.field(field).values;
    // Room for every node of the range at once: growing a point at a time
    // copies the points into fresh memory again and again (a page fault a
    // 4 KiB page, on the VMs hexray is measured on 20-40 us each). Still
    // at least doubling, so that many blocks do not copy once each.
    const std::size_t nodes = (cells.i1 - cells.i0 + 1) * (cells.j1 - cells.j0 + 1) * (cells.k1 - cells.k0 + 1);
    const auto make_room = [nodes](auto& v) {
        if (v.capacity() < v.size() + nodes) v.reserve(std::max(v.size() + nodes, 2 * v.capacity()));
    };
    make_room(points.positions);
    make_room(points.values);
    if (spacing) make_room(*spacing);
    for (std::size_t k = cells.k0; k <= cells.k1; ++k)
        for (std::size_t j = cells.j0; j <= cells.j1; ++j)
            for (std::size_t i = cells.i0; i <= cells.i1; ++i) {
                const std::size_t node = grid.node_index(i, j, k);
                if (!grid.is_valid(node) || !std::isfinite(values[node])) continue;
                points.positions.push_back(grid.point(node));
                points.values.push_back(values[node]);
                if (spacing) spacing->push_back(structured_node_spacing(grid, cells, i, j, k));
            }
}

CurvilinearGrid rectilinear_as_curvilinear(const RectilinearGrid& grid) {
    const GridDims d = grid.dims();
    std::vector<glm::dvec3> nodes;
    nodes.reserve(grid.node_count());
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) nodes.push_back(grid.node_position(i, j, k));
    CurvilinearGrid out(d, std::move(nodes));
    for (const NamedField& f : grid.fields()) out.add_field(f.name, f.values);
    for (std::size_t n = 0; n < grid.node_count(); ++n)
        if (!grid.is_valid(n)) out.set_valid(n, false);
    return out;
}

}  // namespace hexray
