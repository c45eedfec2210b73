#include "primitives/triangle_mesh.h"

#include <algorithm>
#include <stdexcept>

#include "composite/shading.h"
#include "core/exact_predicates.h"
#include "primitives/ray_triangle.h"

namespace hexray {
namespace {

glm::dvec3 normalized_or_zero(const glm::dvec3& v) {
    const double len = glm::length(v);
    return len > 0.0 ? v / len : glm::dvec3(0.0);
}

std::vector<glm::dvec3> area_weighted_normals(const std::vector<glm::dvec3>& positions,
                                              const std::vector<std::array<std::uint32_t, 3>>& triangles) {
    std::vector<glm::dvec3> normals(positions.size(), glm::dvec3(0.0));
    for (const auto& t : triangles) {
        // The cross product's length is twice the area: the weights come free.
        const glm::dvec3 n = glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
        for (std::uint32_t v : t) normals[v] += n;
    }
    for (auto& n : normals) n = normalized_or_zero(n);
    return normals;
}

}  // namespace

TriangleMesh::TriangleMesh(const MeshData& mesh, const Transform& placement, const glm::dvec3& color,
                           std::vector<glm::dvec3> vertex_colors)
    : triangles_(mesh.triangles), color_(color), vertex_colors_(std::move(vertex_colors)) {
    if (!vertex_colors_.empty() && vertex_colors_.size() != mesh.positions.size())
        throw std::invalid_argument("a mesh's vertex colours are one per vertex");
    positions_.reserve(mesh.positions.size());
    for (const auto& p : mesh.positions) positions_.push_back(placement.point(p));
    for (const auto& t : triangles_)
        for (std::uint32_t v : t)
            if (v >= positions_.size()) throw std::invalid_argument("triangle names a vertex that does not exist");
    if (mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty()) {
        normals_.reserve(mesh.normals.size());
        for (const auto& n : mesh.normals) normals_.push_back(normalized_or_zero(placement.normal(n)));
    } else {
        normals_ = area_weighted_normals(positions_, triangles_);
    }
    zero_area_.reserve(triangles_.size());
    for (const auto& t : triangles_)
        zero_area_.push_back(is_zero_area_triangle(positions_[t[0]], positions_[t[1]], positions_[t[2]]));
}

std::size_t TriangleMesh::zero_area_count() const {
    return static_cast<std::size_t>(std::count(zero_area_.begin(), zero_area_.end(), true));
}

Bounds TriangleMesh::world_bounds() const {
    Bounds b;
    for (const auto& p : positions_) b.add(p);
    return b;
}

std::vector<ScreenFootprint> TriangleMesh::prepare(const Camera& camera) {
    std::vector<FootprintPoint> projected;
    projected.reserve(positions_.size());
    for (const auto& p : positions_) projected.push_back(footprint_point(camera, p));
    std::vector<ScreenFootprint> footprints(triangles_.size());
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
        if (zero_area_[i]) continue;  // an empty footprint: never a candidate
        FootprintBuilder builder(camera);  // clipped at the eye plane: behind the eye, none
        for (std::uint32_t v : triangles_[i]) builder.add(projected[v]);
        footprints[i] = builder.finish();
    }
    return footprints;
}

void TriangleMesh::intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                             IntersectionList& list) const {
    const RayTriangleFrame frame(ray);
    for (ElementId e : candidates) {
        if (zero_area_[e]) continue;
        const auto& t = triangles_[e];
        const auto hit = intersect_triangle(frame, positions_[t[0]], positions_[t[1]], positions_[t[2]]);
        if (hit) list.add(Intersection{hit->t, self, e, IntersectionKind::surface, hit->b1, hit->b2});
    }
}

void TriangleMesh::shade(const Ray& ray, const Intersection& hit, const DepthInterval&,
                         const ShadeContext& context, Pixel& pixel) const {
    const auto& t = triangles_[hit.element];
    const glm::dvec3 &a = positions_[t[0]], &b = positions_[t[1]], &c = positions_[t[2]];
    glm::dvec3 geometric = normalized_or_zero(glm::cross(b - a, c - a));
    if (glm::dot(geometric, ray.direction) > 0.0) geometric = -geometric;  // two-sided: face the viewer
    const double b0 = 1.0 - hit.u - hit.v;
    glm::dvec3 normal = normalized_or_zero(b0 * normals_[t[0]] + hit.u * normals_[t[1]] + hit.v * normals_[t[2]]);
    if (normal == glm::dvec3(0.0)) normal = geometric;
    if (glm::dot(normal, geometric) < 0.0) normal = -normal;
    const glm::dvec3 color = vertex_colors_.empty() ? color_
                                                    : b0 * vertex_colors_[t[0]] + hit.u * vertex_colors_[t[1]] +
                                                          hit.v * vertex_colors_[t[2]];
    pixel.composite(shade_lambert(color, ray.at(hit.t), normal, context.lights), 1.0);
}

}  // namespace hexray
