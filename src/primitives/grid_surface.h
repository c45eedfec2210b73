#pragma once
// Faces of a structured grid as a surface (`type = "grid_surface"`): the
// walls CFD users draw — a fin, a post, a cylinder — picked by index (the
// nodes of one i, j or k plane, within node ranges on the other two axes).
// Each quad is split along the diagonal through its smallest node index, the
// rule the curvilinear volume's cells use (grid/hex_cell.h: split_quad), so
// the surface lies exactly on the volume's cell faces. A quad with a blanked
// or invalid corner (or a non-finite colour value there) is left out, as the
// volume leaves out the cells touching it. Shading is the mesh's (R §3.2):
// one colour per node (from a field through a transfer function, or flat)
// interpolated across each triangle as Gouraud does, normals interpolated
// from the area-weighted node normals.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "composite/transfer_function.h"
#include "core/transform.h"
#include "grid/curvilinear_grid.h"
#include "primitives/renderable.h"
#include "primitives/triangle_mesh.h"

namespace hexray {

/// The nodes lo ≤ (i, j, k) ≤ hi (inclusive) with lo[axis] == hi[axis]: one
/// plane of nodes on `axis` (0 i, 1 j, 2 k), a rectangle of quads in it.
struct GridFaceRange {
    int axis = 2;
    std::array<std::size_t, 3> lo{}, hi{};
};

/// The triangles of the picked faces, in grid coordinates; vertex v is grid
/// node `nodes[v]`. `field` (when given, one value a node) must be finite at
/// a quad's corners for the quad to be kept.
struct GridSurfaceGeometry {
    MeshData mesh;
    std::vector<std::size_t> nodes;
    std::size_t quads = 0;          // picked
    std::size_t omitted_quads = 0;  // left out: a blanked, invalid or non-finite corner
};

/// Throws std::invalid_argument when a range is not inside the grid or not
/// one plane.
GridSurfaceGeometry grid_surface_geometry(const CurvilinearGrid& grid, std::span<const GridFaceRange> faces,
                                          const std::vector<float>* field = nullptr);

/// What a field-coloured surface's colours mean, for its legend: the colour
/// map over the field's range on the surface.
struct SurfaceColours {
    TransferFunction transfer;
    std::string field;
};

class GridSurface final : public Renderable {
public:
    /// `node_colors`: one per vertex of `geometry` (its `nodes`), placed by
    /// `placement`; `colours`: what they mean, where a field gave them.
    GridSurface(const GridSurfaceGeometry& geometry, const Transform& placement, std::vector<glm::dvec3> node_colors,
                std::optional<SurfaceColours> colours = std::nullopt);

    std::string_view kind() const override { return "grid_surface"; }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override { return mesh_.prepare(camera); }
    void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                   IntersectionList& list) const override {
        mesh_.intersect(ray, candidates, self, list);
    }
    void shade(const Ray& ray, const Intersection& hit, const DepthInterval& interval, const ShadeContext& context,
               Pixel& pixel) const override {
        mesh_.shade(ray, hit, interval, context, pixel);
    }

    Bounds world_bounds() const override { return mesh_.world_bounds(); }
    std::size_t triangle_count() const { return mesh_.triangle_count(); }
    const TriangleMesh& mesh() const { return mesh_; }
    /// Null for a surface of one flat colour.
    const SurfaceColours* colours() const { return colours_ ? &*colours_ : nullptr; }

private:
    TriangleMesh mesh_;
    std::optional<SurfaceColours> colours_;
};

}  // namespace hexray
