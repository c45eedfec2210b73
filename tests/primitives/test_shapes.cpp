#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "primitives/shapes.h"

namespace hexray {
namespace {

// The enclosed volume of a closed triangle mesh (divergence theorem), with
// the triangles wound consistently outwards.
double enclosed_volume(const MeshData& m) {
    double v = 0.0;
    for (const auto& t : m.triangles)
        v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
    return v;
}

void expect_unit_normals(const MeshData& m) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (const auto& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
}

TEST(Shapes, BoxHasTwelveTrianglesAndItsVolume) {
    const MeshData box = make_box({1.0, 2.0, 3.0});
    EXPECT_EQ(box.triangles.size(), 12u);
    EXPECT_EQ(box.positions.size(), 24u);
    EXPECT_NEAR(enclosed_volume(box), 6.0, 1e-12);
    expect_unit_normals(box);
    for (const auto& p : box.positions) {
        EXPECT_NEAR(std::abs(p.x), 0.5, 1e-15);
        EXPECT_NEAR(std::abs(p.y), 1.0, 1e-15);
        EXPECT_NEAR(std::abs(p.z), 1.5, 1e-15);
    }
}

TEST(Shapes, BoxNormalsPointOutOfTheirFaces) {
    const MeshData box = make_box({2.0, 2.0, 2.0});
    for (std::size_t i = 0; i < box.positions.size(); ++i)
        EXPECT_NEAR(glm::dot(box.normals[i], box.positions[i]), 1.0, 1e-12);  // the face's distance
}

TEST(Shapes, SphereVerticesLieOnTheRadiusAndVolumeConverges) {
    const MeshData sphere = make_sphere(2.0, 64);
    for (const auto& p : sphere.positions) EXPECT_NEAR(glm::length(p), 2.0, 1e-12);
    expect_unit_normals(sphere);
    const double exact = 4.0 / 3.0 * std::numbers::pi * 8.0;
    EXPECT_NEAR(std::abs(enclosed_volume(sphere)), exact, 0.01 * exact);
}

TEST(Shapes, PlaneIsTwoTrianglesFacingUp) {
    const MeshData plane = make_plane({4.0, 2.0});
    EXPECT_EQ(plane.triangles.size(), 2u);
    for (const auto& p : plane.positions) {
        EXPECT_EQ(p.y, 0.0);
        EXPECT_EQ(std::abs(p.x), 2.0);
        EXPECT_EQ(std::abs(p.z), 1.0);
    }
    for (const auto& n : plane.normals) EXPECT_EQ(n, glm::dvec3(0, 1, 0));
    for (const auto& t : plane.triangles) {
        const glm::dvec3 n = glm::cross(plane.positions[t[1]] - plane.positions[t[0]], plane.positions[t[2]] - plane.positions[t[0]]);
        EXPECT_GT(n.y, 0.0);  // wound counter-clockwise seen from above
    }
}

TEST(Shapes, CylinderIsClosedWithItsVolume) {
    const MeshData c = make_cylinder(0.5, 2.0, 256);
    EXPECT_EQ(c.triangles.size(), 256u * 4u);
    const double exact = std::numbers::pi * 0.25 * 2.0;
    EXPECT_NEAR(enclosed_volume(c), exact, 1e-3 * exact);
    expect_unit_normals(c);
}

TEST(Shapes, RejectBadSizes) {
    EXPECT_THROW(make_box({1, 0, 1}), std::invalid_argument);
    EXPECT_THROW(make_sphere(-1, 16), std::invalid_argument);
    EXPECT_THROW(make_sphere(1, 2), std::invalid_argument);
    EXPECT_THROW(make_plane({0, 1}), std::invalid_argument);
    EXPECT_THROW(make_cylinder(1, 0, 16), std::invalid_argument);
}

}  // namespace
}  // namespace hexray
