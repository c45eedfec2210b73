#include <gtest/gtest.h>

#include <vector>

#include "core/camera.h"
#include "primitives/triangle_mesh.h"

namespace hexray {
namespace {

Ray down_the_z_axis(double x, double y) {
    Ray r;
    r.origin = {x, y, 5.0};
    r.direction = {0, 0, -1};
    return r;
}

std::vector<ElementId> all_elements(const TriangleMesh& mesh) {
    std::vector<ElementId> ids(mesh.triangle_count());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<ElementId>(i);
    return ids;
}

MeshData unit_square() {
    MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TEST(TriangleMesh, AppliesItsPlacement) {
    const TriangleMesh mesh(unit_square(), Transform::translate({2, 0, 0}), glm::dvec3(1.0));
    EXPECT_EQ(mesh.positions()[1], glm::dvec3(3, 0, 0));
}

TEST(TriangleMesh, AreaWeightedNormalsWhenTheFileHasNone) {
    // Two faces of a roof meeting at the ridge: a large one facing +z and a
    // small one facing +x. The ridge vertices' normals lean towards the large face.
    MeshData m;
    m.positions = {{0, 0, 0}, {0, 1, 0}, {-3, 0, 0}, {-3, 1, 0}, {0, 0, -1}, {0, 1, -1}};
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}};
    const TriangleMesh mesh(m, Transform(), glm::dvec3(1.0));
    // Ridge vertex 0 touches face +z with area 1.5 (one triangle) and face +x with area 0.5.
    const glm::dvec3 n0 = mesh.normals()[0];
    EXPECT_NEAR(glm::length(n0), 1.0, 1e-12);
    EXPECT_NEAR(n0.z / n0.x, 3.0, 1e-12);
}

TEST(TriangleMesh, FileNormalsAreTransformedAndNormalised) {
    MeshData m = unit_square();
    m.normals = {{0, 0, 2}, {0, 0, 2}, {0, 0, 2}, {0, 0, 2}};
    const TriangleMesh mesh(m, Transform::rotate({1, 0, 0}, 90.0), glm::dvec3(1.0));
    EXPECT_NEAR(mesh.normals()[0].y, -1.0, 1e-12);
    EXPECT_NEAR(glm::length(mesh.normals()[0]), 1.0, 1e-12);
}

TEST(TriangleMesh, IntersectAppendsSurfaceHitsNamingOwnerAndElement) {
    const TriangleMesh mesh(unit_square(), Transform(), glm::dvec3(1.0));
    IntersectionList list;
    const auto ids = all_elements(mesh);
    mesh.intersect(down_the_z_axis(0.8, 0.2), ids, 7, list);
    ASSERT_EQ(list.size(), 1u);
    const Intersection& hit = list.entries()[0];
    EXPECT_EQ(hit.object, 7u);
    EXPECT_EQ(hit.element, 0u);
    EXPECT_EQ(hit.kind, IntersectionKind::surface);
    EXPECT_DOUBLE_EQ(hit.t, 5.0);
}

TEST(TriangleMesh, TestsOnlyTheCandidates) {
    const TriangleMesh mesh(unit_square(), Transform(), glm::dvec3(1.0));
    IntersectionList list;
    const std::vector<ElementId> only_second{1};
    mesh.intersect(down_the_z_axis(0.8, 0.2), only_second, 0, list);  // inside triangle 0
    EXPECT_EQ(list.size(), 0u);
}

TEST(TriangleMesh, ZeroAreaTrianglesAreFoundExactlyAndNeverHit) {
    MeshData m;
    // Exactly collinear corners (representable multiples of one direction),
    // a repeated corner, and one proper triangle.
    m.positions = {{0, 0, 0}, {0.5, 0.25, 0.125}, {1.0, 0.5, 0.25}, {0, 0, 0}, {2, 2, 0}};
    m.triangles = {{0, 1, 2}, {0, 3, 4}, {0, 4, 1}};
    const TriangleMesh mesh(m, Transform(), glm::dvec3(1.0));
    EXPECT_EQ(mesh.zero_area_count(), 2u);
    IntersectionList list;
    const auto ids = all_elements(mesh);
    Ray r;
    r.origin = {0.5, 0.25, 5.0};  // straight at the collinear triangle's middle vertex
    r.direction = {0, 0, -1};
    mesh.intersect(r, ids, 0, list);
    for (const Intersection& hit : list.entries()) EXPECT_EQ(hit.element, 2u);
}

TEST(TriangleMesh, PrepareGivesEveryTriangleItsScreenFootprint) {
    CameraSettings s;
    s.projection = Projection::orthographic;
    s.eye = {0.5, 0.5, 5};
    s.look_at = {0.5, 0.5, 0};
    s.view_height = 2.0;  // the image spans [-0.5, 1.5]²
    const Camera cam(s, 20, 20);
    TriangleMesh mesh(unit_square(), Transform(), glm::dvec3(1.0));
    const auto footprints = mesh.prepare(cam);
    ASSERT_EQ(footprints.size(), 2u);
    for (const auto& f : footprints) {
        EXPECT_EQ(f.column_min, 4);  // x = 0 lands on column boundary 5: the margin keeps 4
        EXPECT_EQ(f.column_max, 15);
        EXPECT_EQ(f.row_min, 4);
        EXPECT_EQ(f.row_max, 15);
    }
}

TEST(TriangleMesh, ShadesWithLambertFromTheInterpolatedNormal) {
    MeshData m = unit_square();
    const TriangleMesh mesh(m, Transform(), glm::dvec3(0.5, 0.25, 1.0));
    Light light;
    light.type = Light::Type::directional;
    light.direction = {0, -0.6, -0.8};
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 0.1;
    const std::vector<Light> lights{light, ambient};
    IntersectionList list;
    const auto ids = all_elements(mesh);
    const Ray ray = down_the_z_axis(0.3, 0.6);
    mesh.intersect(ray, ids, 0, list);
    ASSERT_EQ(list.size(), 1u);
    Pixel pixel;
    mesh.shade(ray, list.entries()[0], {5.0, 5.0}, ShadeContext{lights, {}}, pixel);
    const double lambert = 0.8 + 0.1;  // n = +z, l = (0, 0.6, 0.8)
    EXPECT_NEAR(pixel.color().x, 0.5 * lambert, 1e-12);
    EXPECT_NEAR(pixel.color().y, 0.25 * lambert, 1e-12);
    EXPECT_NEAR(pixel.color().z, 1.0 * lambert, 1e-12);
    EXPECT_EQ(pixel.alpha(), 1.0);
}

TEST(TriangleMesh, BackFacesAreLitAsSeenFromTheViewer) {
    // The same square seen from below with the light below: two-sided lighting.
    const TriangleMesh mesh(unit_square(), Transform(), glm::dvec3(1.0));
    Light light;
    light.direction = {0, 0, 1};
    const std::vector<Light> lights{light};
    Ray ray;
    ray.origin = {0.3, 0.3, -5};
    ray.direction = {0, 0, 1};
    IntersectionList list;
    const auto ids = all_elements(mesh);
    mesh.intersect(ray, ids, 0, list);
    ASSERT_EQ(list.size(), 1u);
    Pixel pixel;
    mesh.shade(ray, list.entries()[0], {5.0, 5.0}, ShadeContext{lights, {}}, pixel);
    EXPECT_NEAR(pixel.color().x, 1.0, 1e-12);
}

TEST(TriangleMesh, RejectsIndicesPastTheVertices) {
    MeshData m = unit_square();
    m.triangles.push_back({0, 1, 4});
    EXPECT_THROW(TriangleMesh(m, Transform(), glm::dvec3(1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace hexray
