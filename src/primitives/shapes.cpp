#include "primitives/shapes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexray {
namespace {

std::uint32_t add_vertex(MeshData& m, const glm::dvec3& p, const glm::dvec3& n) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    return static_cast<std::uint32_t>(m.positions.size() - 1);
}

// A quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
void add_quad(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
}

void require(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
}

}  // namespace

MeshData make_box(const glm::dvec3& size) {
    require(size.x > 0 && size.y > 0 && size.z > 0, "box size must be positive");
    MeshData m;
    const glm::dvec3 h = 0.5 * size;
    for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
            glm::dvec3 n(0.0);
            n[axis] = side;
            // Two axes spanning the face, ordered so (u × v) points along n.
            glm::dvec3 u(0.0), v(0.0);
            u[(axis + 1) % 3] = 1.0;
            v[(axis + 2) % 3] = 1.0;
            if (side < 0) std::swap(u, v);
            const glm::dvec3 centre = n * h;
            const glm::dvec3 du = u * h, dv = v * h;
            const auto a = add_vertex(m, centre - du - dv, n);
            const auto b = add_vertex(m, centre + du - dv, n);
            const auto c = add_vertex(m, centre + du + dv, n);
            const auto d = add_vertex(m, centre - du + dv, n);
            add_quad(m, a, b, c, d);
        }
    }
    return m;
}

MeshData make_sphere(double radius, int segments) {
    require(radius > 0, "sphere radius must be positive");
    require(segments >= 3, "sphere needs at least 3 segments");
    MeshData m;
    const int rings = std::max(2, segments / 2);
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / rings;  // from +y
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * std::numbers::pi * s / segments;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            add_vertex(m, radius * n, n);
        }
    }
    const auto index = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // Skip the zero-area halves of the quads that touch a pole.
            if (r > 0) m.triangles.push_back({index(r, s), index(r + 1, s), index(r, s + 1)});
            if (r < rings - 1) m.triangles.push_back({index(r, s + 1), index(r + 1, s), index(r + 1, s + 1)});
        }
    return m;
}

MeshData make_plane(const glm::dvec2& size) {
    require(size.x > 0 && size.y > 0, "plane size must be positive");
    MeshData m;
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const double hx = 0.5 * size.x, hz = 0.5 * size.y;
    const auto a = add_vertex(m, {-hx, 0.0, hz}, n);
    const auto b = add_vertex(m, {hx, 0.0, hz}, n);
    const auto c = add_vertex(m, {hx, 0.0, -hz}, n);
    const auto d = add_vertex(m, {-hx, 0.0, -hz}, n);
    add_quad(m, a, b, c, d);
    return m;
}

MeshData make_cylinder(double radius, double height, int segments) {
    require(radius > 0 && height > 0, "cylinder radius and height must be positive");
    require(segments >= 3, "cylinder needs at least 3 segments");
    MeshData m;
    const double h = 0.5 * height;
    for (int s = 0; s <= segments; ++s) {
        const double phi = 2.0 * std::numbers::pi * s / segments;
        const glm::dvec3 n(std::cos(phi), 0.0, -std::sin(phi));
        add_vertex(m, radius * n + glm::dvec3(0, -h, 0), n);
        add_vertex(m, radius * n + glm::dvec3(0, h, 0), n);
    }
    for (int s = 0; s < segments; ++s) {
        const auto i = static_cast<std::uint32_t>(2 * s);
        add_quad(m, i, i + 2, i + 3, i + 1);
    }
    for (double side : {-1.0, 1.0}) {
        const glm::dvec3 n(0.0, side, 0.0);
        const auto centre = add_vertex(m, n * h, n);
        const auto first = static_cast<std::uint32_t>(m.positions.size());
        for (int s = 0; s < segments; ++s) {
            const double phi = 2.0 * std::numbers::pi * s / segments;
            add_vertex(m, glm::dvec3(radius * std::cos(phi), side * h, -radius * std::sin(phi)), n);
        }
        for (int s = 0; s < segments; ++s) {
            const auto a = first + static_cast<std::uint32_t>(s);
            const auto b = first + static_cast<std::uint32_t>((s + 1) % segments);
            if (side > 0) m.triangles.push_back({centre, a, b});
            else m.triangles.push_back({centre, b, a});
        }
    }
    return m;
}

}  // namespace hexray
