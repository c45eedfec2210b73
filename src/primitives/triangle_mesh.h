#pragma once
// A triangle mesh (R §3.2): a surface hit shades with Lambertian ambient +
// diffuse light from the barycentric interpolation of the vertex normals and
// composites with full opacity.

#include <vector>

#include "core/mesh_data.h"
#include "core/transform.h"
#include "primitives/renderable.h"

namespace hexray {

class TriangleMesh final : public Renderable {
public:
    /// `mesh` in object space, placed in the world by `placement`. Without
    /// normals (or with the wrong number of them) the vertex normals are the
    /// area-weighted sums of the adjacent triangles' normals.
    /// `vertex_colors` (one per position, or empty for `color` everywhere)
    /// are interpolated across each triangle with the hit's barycentrics.
    TriangleMesh(const MeshData& mesh, const Transform& placement, const glm::dvec3& color,
                 std::vector<glm::dvec3> vertex_colors = {});

    std::string_view kind() const override { return "mesh"; }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override;
    void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                   IntersectionList& list) const override;
    void shade(const Ray& ray, const Intersection& hit, const DepthInterval& interval,
               const ShadeContext& context, Pixel& pixel) const override;

    Bounds world_bounds() const override;

    std::size_t triangle_count() const { return triangles_.size(); }
    /// Triangles with exactly zero area (collinear corners): never hit.
    std::size_t zero_area_count() const;
    const std::vector<glm::dvec3>& positions() const { return positions_; }
    const std::vector<glm::dvec3>& normals() const { return normals_; }

private:
    std::vector<glm::dvec3> positions_;  // world space
    std::vector<glm::dvec3> normals_;    // world space, unit length (or zero)
    std::vector<std::array<std::uint32_t, 3>> triangles_;
    std::vector<bool> zero_area_;
    glm::dvec3 color_;
    std::vector<glm::dvec3> vertex_colors_;
};

}  // namespace hexray
