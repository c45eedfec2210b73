// Hard cases for the watertight ray-triangle test: rays aimed exactly at the
// shared edges and vertices of fans and strips. Every ray that enters the
// covered region must hit exactly one triangle — never none, never two.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "primitives/ray_triangle.h"

namespace hexray {
namespace {

using Triangle = std::array<glm::dvec3, 3>;

int count_hits(const Ray& ray, const std::vector<Triangle>& triangles) {
    const RayTriangleFrame frame(ray);
    int hits = 0;
    for (const Triangle& t : triangles) hits += intersect_triangle(frame, t[0], t[1], t[2]).has_value();
    return hits;
}

// A height field z = h(x, y) over an n × n grid of unit cells, each cell
// split along a diagonal; `flip` winds every other triangle the other way.
std::vector<Triangle> strip_mesh(int n, bool flip, double (*h)(double, double)) {
    std::vector<Triangle> out;
    auto p = [&](int i, int j) { return glm::dvec3(i, j, h(i, j)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const bool diagonal_up = (i + j) % 2 == 0;  // both diagonals occur
            Triangle a = diagonal_up ? Triangle{p(i, j), p(i + 1, j), p(i + 1, j + 1)}
                                     : Triangle{p(i, j), p(i + 1, j), p(i, j + 1)};
            Triangle b = diagonal_up ? Triangle{p(i, j), p(i + 1, j + 1), p(i, j + 1)}
                                     : Triangle{p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)};
            if (flip) std::swap(b[1], b[2]);
            out.push_back(a);
            out.push_back(b);
        }
    return out;
}

double flat(double, double) { return 0.0; }
double wavy(double x, double y) { return 0.3 * std::sin(0.9 * x) * std::cos(0.7 * y); }

// Targets on the vertices, edges (midpoints, quarter points, diagonals) and
// interiors of the inner cells, all exactly representable.
std::vector<glm::dvec2> strip_targets(int n) {
    std::vector<glm::dvec2> out;
    for (int i = 1; i < n - 1; ++i)
        for (int j = 1; j < n - 1; ++j)
            for (double s : {0.0, 0.25, 0.5, 0.75}) {
                out.push_back({i + s, static_cast<double>(j)});  // along x edges and vertices
                out.push_back({static_cast<double>(i), j + s});  // along y edges
                out.push_back({i + s, j + s});                   // along up-diagonals
                out.push_back({i + s, j + 1 - s});               // along down-diagonals
            }
    return out;
}

std::vector<glm::dvec3> ray_directions() {
    std::vector<glm::dvec3> dirs{{0, 0, -1}, {0, 0, 1}};
    for (int k = 0; k < 22; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / 22.0;
        const double tilt = 0.05 + 0.03 * (k % 5);
        dirs.push_back(glm::normalize(glm::dvec3(tilt * std::cos(phi), tilt * std::sin(phi), k % 2 ? -1.0 : 1.0)));
    }
    return dirs;
}

void expect_every_ray_hits_once(const std::vector<Triangle>& mesh, double (*h)(double, double), int n) {
    int rays = 0, failures = 0;
    for (const glm::dvec2& target : strip_targets(n))
        for (const glm::dvec3& d : ray_directions()) {
            const glm::dvec3 on_surface(target.x, target.y, h(target.x, target.y));
            Ray r;
            r.origin = on_surface - 5.0 * d;
            r.direction = d;
            const int hits = count_hits(r, mesh);
            ++rays;
            if (hits != 1 && ++failures <= 5)
                ADD_FAILURE() << hits << " hits for target (" << target.x << ", " << target.y << ") direction ("
                              << d.x << ", " << d.y << ", " << d.z << ")";
        }
    EXPECT_EQ(failures, 0) << "of " << rays << " rays";
    EXPECT_GT(rays, 10000);
}

TEST(WatertightStrip, FlatStripRaysAtEdgesAndVerticesHitOnce) {
    const int n = 10;
    expect_every_ray_hits_once(strip_mesh(n, false, flat), flat, n);
}

TEST(WatertightStrip, MixedWindingsStillHitOnce) {
    const int n = 10;
    expect_every_ray_hits_once(strip_mesh(n, true, flat), flat, n);
}

TEST(WatertightStrip, CurvedHeightFieldHitsOnce) {
    // The vertices are no longer exactly representable as simple fractions:
    // rounding in the shear decides the near-edge cases, consistently.
    const int n = 10;
    expect_every_ray_hits_once(strip_mesh(n, false, wavy), wavy, n);
}

TEST(WatertightFan, RaysThroughTheCentreVertexHitOnce) {
    // A closed fan of 7 triangles of irregular angles around the origin.
    const double angles[] = {0.0, 0.7, 1.9, 2.4, 3.5, 4.6, 5.5};
    std::vector<Triangle> fan;
    for (int k = 0; k < 7; ++k) {
        const double a0 = angles[k], a1 = angles[(k + 1) % 7];
        fan.push_back({glm::dvec3(0.0), glm::dvec3(std::cos(a0), std::sin(a0), 0.1 * k),
                       glm::dvec3(std::cos(a1), std::sin(a1), 0.1 * ((k + 1) % 7))});
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    int failures = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(u(rng), u(rng), i % 2 ? -1.0 : 1.0));
        Ray r;
        r.origin = -3.0 * d;  // exactly through the shared vertex
        r.direction = d;
        if (count_hits(r, fan) != 1) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

TEST(WatertightFan, RaysThroughTheSpokesHitOnce) {
    const int spokes = 9;
    std::vector<Triangle> fan;
    for (int k = 0; k < spokes; ++k) {
        const double a0 = 2 * std::numbers::pi * k / spokes, a1 = 2 * std::numbers::pi * (k + 1) / spokes;
        fan.push_back({glm::dvec3(0.0), glm::dvec3(std::cos(a0), std::sin(a0), 0), glm::dvec3(std::cos(a1), std::sin(a1), 0)});
    }
    int rays = 0, failures = 0;
    for (int k = 0; k < spokes; ++k) {
        const glm::dvec3 spoke = fan[static_cast<std::size_t>(k)][1];
        for (int s = 1; s < 20; ++s)
            for (const glm::dvec3& d : ray_directions()) {
                Ray r;
                r.origin = (s / 20.0) * spoke - 2.0 * d;  // at (or within rounding of) the spoke
                r.direction = d;
                ++rays;
                if (count_hits(r, fan) != 1) ++failures;
            }
    }
    EXPECT_EQ(failures, 0) << "of " << rays << " rays";
}

TEST(WatertightStrip, RandomRaysOverTheStripHitOnce) {
    const int n = 10;
    const auto mesh = strip_mesh(n, false, wavy);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> pos(1.0, n - 1.0), tilt(-0.2, 0.2);
    int failures = 0;
    for (int i = 0; i < 20000; ++i) {
        const double x = pos(rng), y = pos(rng);
        const glm::dvec3 d = glm::normalize(glm::dvec3(tilt(rng), tilt(rng), -1.0));
        Ray r;
        r.origin = glm::dvec3(x, y, wavy(x, y)) - 4.0 * d;
        r.direction = d;
        if (count_hits(r, mesh) != 1) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace hexray
