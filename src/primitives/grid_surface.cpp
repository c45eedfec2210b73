#include "primitives/grid_surface.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "grid/hex_cell.h"

namespace hexray {
namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

void check_range(const CurvilinearGrid& grid, const GridFaceRange& face) {
    const std::size_t n[3] = {grid.dims().nx, grid.dims().ny, grid.dims().nz};
    if (face.axis < 0 || face.axis > 2) throw std::invalid_argument("a grid face's axis is not i, j or k");
    for (int a = 0; a < 3; ++a)
        if (face.lo[a] > face.hi[a] || face.hi[a] >= n[a])
            throw std::invalid_argument("the face's " + std::string(1, "ijk"[a]) + " range " +
                                        std::to_string(face.lo[a]) + ":" + std::to_string(face.hi[a]) +
                                        " is not inside the grid's nodes 0:" + std::to_string(n[a] - 1));
    if (face.lo[face.axis] != face.hi[face.axis]) throw std::invalid_argument("a grid face is one plane of nodes");
}

bool usable_node(const CurvilinearGrid& grid, const std::vector<float>* field, std::size_t node) {
    return grid.is_valid(node) && (!field || std::isfinite((*field)[node]));
}

}  // namespace

GridSurfaceGeometry grid_surface_geometry(const CurvilinearGrid& grid, std::span<const GridFaceRange> faces,
                                          const std::vector<float>* field) {
    GridSurfaceGeometry out;
    std::vector<std::uint32_t> vertex_of(grid.node_count(), kNoVertex);
    const auto vertex = [&](std::size_t node) {
        if (vertex_of[node] == kNoVertex) {
            vertex_of[node] = static_cast<std::uint32_t>(out.nodes.size());
            out.nodes.push_back(node);
            out.mesh.positions.push_back(grid.point(node));
        }
        return vertex_of[node];
    };
    for (const GridFaceRange& face : faces) {
        check_range(grid, face);
        const int u = (face.axis + 1) % 3, v = (face.axis + 2) % 3;  // the plane's own two axes
        for (std::size_t b = face.lo[v]; b < face.hi[v]; ++b)
            for (std::size_t a = face.lo[u]; a < face.hi[u]; ++a) {
                std::array<std::size_t, 4> quad{};
                const std::size_t du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};  // cyclic
                bool usable = true;
                for (int c = 0; c < 4; ++c) {
                    std::array<std::size_t, 3> ijk = face.lo;
                    ijk[u] = a + du[c];
                    ijk[v] = b + dv[c];
                    quad[c] = grid.node_index(ijk[0], ijk[1], ijk[2]);
                    usable = usable && usable_node(grid, field, quad[c]);
                }
                ++out.quads;
                if (!usable) {
                    ++out.omitted_quads;
                    continue;
                }
                for (const NodeTriangle& t : split_quad(quad))
                    out.mesh.triangles.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2])});
            }
    }
    return out;
}

GridSurface::GridSurface(const GridSurfaceGeometry& geometry, const Transform& placement,
                         std::vector<glm::dvec3> node_colors, std::optional<SurfaceColours> colours)
    : mesh_(geometry.mesh, placement, glm::dvec3(0.8), std::move(node_colors)), colours_(std::move(colours)) {}

}  // namespace hexray
