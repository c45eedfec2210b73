#include "core/camera_framing.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexray {
namespace {

struct NamedViewEntry {
    std::string_view name;
    NamedView view;
};

constexpr double kDegree = std::numbers::pi / 180.0;

const std::array<NamedViewEntry, 7>& views() {
    static const std::array<NamedViewEntry, 7> table{{
        {"iso", {{-1.0, -1.0, -1.0}, {0.0, 1.0, 0.0}}},
        {"+x", {{1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}},
        {"-x", {{-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}},
        {"+y", {{0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}},
        {"-y", {{0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}}},
        {"+z", {{0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}}},
        {"-z", {{0.0, 0.0, -1.0}, {0.0, 1.0, 0.0}}},
    }};
    return table;
}

// `v` turned by `angle` radians about the unit axis `axis` (Rodrigues).
glm::dvec3 rotated(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
           axis * glm::dot(axis, v) * (1.0 - std::cos(angle));
}

struct Basis {
    glm::dvec3 forward, up, right;
};

Basis view_basis(const CameraFraming& framing) {
    const auto named = named_view(framing.view);
    if (!named) throw std::invalid_argument("unknown view '" + framing.view + "'");
    Basis b;
    b.forward = glm::normalize(named->direction);
    b.right = glm::normalize(glm::cross(b.forward, named->up));
    b.up = glm::cross(b.right, b.forward);
    // Azimuth: the eye (at −forward from the centre) goes round the up axis.
    b.forward = rotated(b.forward, b.up, framing.azimuth * kDegree);
    b.right = glm::normalize(glm::cross(b.forward, b.up));
    // Elevation: the eye rises towards up; up turns with it, so the view
    // never becomes parallel to it.
    const double e = framing.elevation * kDegree;
    const glm::dvec3 forward = b.forward * std::cos(e) - b.up * std::sin(e);
    b.up = b.up * std::cos(e) + b.forward * std::sin(e);
    b.forward = forward;
    return b;
}

// The sphere's centre in the camera's frame (x right, y up, depth along
// the view), for a perspective camera. Along one screen axis the region
// spans tangents [t0, t1]; the sphere fits between the two planes through
// the eye when its distance to each, (t1·d − c)/√(1+t1²) and
// (c − t0·d)/√(1+t0²), is at least r. The smallest d for which both are
// r is d = r (s0 + s1)/(t1 − t0); at a larger d, c makes the two distances
// equal: c = d (t1 s0 + t0 s1)/(s0 + s1).
struct AxisFit {
    double t0, t1;
    double s0() const { return std::sqrt(1.0 + t0 * t0); }
    double s1() const { return std::sqrt(1.0 + t1 * t1); }
    double distance(double r) const { return r * (s0() + s1()) / (t1 - t0); }
    double offset(double d) const { return d * (t1 * s0() + t0 * s1()) / (s0() + s1()); }
};

}  // namespace

std::optional<NamedView> named_view(std::string_view name) {
    for (const auto& entry : views())
        if (entry.name == name) return entry.view;
    return std::nullopt;
}

std::string named_view_choices() {
    std::string out;
    for (const auto& entry : views()) out += (out.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
    return out;
}

CameraSettings frame_bounds(const Bounds& bounds, const CameraFraming& framing, const CameraSettings& lens,
                            int width, int height, const ScreenRegion& region) {
    if (!(framing.zoom > 0.0 && std::isfinite(framing.zoom))) throw std::invalid_argument("zoom must be positive");
    if (width <= 0 || height <= 0 || !(region.x1 > region.x0 && region.y1 > region.y0))
        throw std::invalid_argument("the region to frame in is empty");
    const Basis basis = view_basis(framing);
    if (bounds.empty()) return lens;
    const glm::dvec3 centre = bounds.center();
    const double r = bounds.radius() > 0.0 ? bounds.radius() : 1.0;
    const double w = width, h = height;
    CameraSettings out = lens;
    out.up = basis.up;
    double cx = 0.0, cy = 0.0, depth = 0.0;
    if (lens.projection == Projection::perspective) {
        const double th = std::tan(0.5 * lens.fov_degrees * kDegree), tw = th * w / h;
        const AxisFit across{(2.0 * region.x0 / w - 1.0) * tw, (2.0 * region.x1 / w - 1.0) * tw};
        const AxisFit upward{(1.0 - 2.0 * region.y1 / h) * th, (1.0 - 2.0 * region.y0 / h) * th};
        depth = std::max(across.distance(r), upward.distance(r)) / framing.zoom;
        cx = across.offset(depth);
        cy = upward.offset(depth);
    } else {
        // Half the view height that fits the sphere's diameter in the
        // region's width and height; the centre at the region's centre.
        const double half = std::max(r * h / (region.x1 - region.x0), r * h / (region.y1 - region.y0)) / framing.zoom;
        out.view_height = 2.0 * half;
        cx = ((region.x0 + region.x1) / w - 1.0) * half * w / h;
        cy = (1.0 - (region.y0 + region.y1) / h) * half;
        depth = 2.0 * r;  // rays start at the eye plane, which must lie outside the sphere
    }
    out.eye = centre - cx * basis.right - cy * basis.up - depth * basis.forward;
    out.look_at = out.eye + depth * basis.forward;
    return out;
}

}  // namespace hexray
