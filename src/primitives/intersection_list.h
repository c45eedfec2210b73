#pragma once
// R §3's ordered list of ray–object intersections. Renderables append in any
// order; `sort` orders by depth, with ties broken by kind (a volume exit, then
// a surface, then a volume entry), owner and element, so the walk is the same
// whatever order the renderables were asked in.

#include <cstdint>
#include <vector>

namespace hexray {

/// An element (triangle, cell, boundary face, ...) within its renderable.
using ElementId = std::uint32_t;

enum class IntersectionKind : std::uint8_t { volume_exit = 0, surface = 1, volume_entry = 2 };

struct Intersection {
    double t = 0.0;
    std::uint32_t object = 0;   // index of the owning renderable in the scene
    std::uint32_t element = 0;  // triangle, cell, ... within the owner
    IntersectionKind kind = IntersectionKind::surface;
    double u = 0.0, v = 0.0;    // surfaces: owner-defined, e.g. barycentrics; volume entries: u is the
                                // span's own sample step (0: the ray's shared positions)
};

/// A stretch of ray depth [t_begin, t_end]; a surface hit has t_begin == t_end.
struct DepthInterval {
    double t_begin = 0.0;
    double t_end = 0.0;
};

class IntersectionList {
public:
    void clear() { entries_.clear(); }
    void add(const Intersection& i) { entries_.push_back(i); }
    void sort();

    const std::vector<Intersection>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }

private:
    std::vector<Intersection> entries_;
};

}  // namespace hexray
