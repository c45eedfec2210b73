#pragma once
// Every renderable implements R §3's three tasks:
//  1. active list — `prepare` projects the object once per frame and returns
//     one screen footprint per element; the frame files them into the
//     scanline list and keeps the active list as the scanlines advance;
//  2. intersection list — `intersect` tests the candidate elements whose
//     footprint covers the ray's pixel and appends its hits (surfaces) or
//     entry/exit pairs (volumes) to the list;
//  3. shade — `shade` composites what the object shows between two depths
//     (or at a surface hit) into the pixel.
// `prepare` runs alone; `intersect` and `shade` run on many threads at once
// and must not change the object.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "composite/pixel.h"
#include "core/camera.h"
#include "core/light.h"
#include "core/ray.h"
#include "scanline/intersection_list.h"
#include "scanline/scanline_list.h"

namespace hexray {

struct ShadeContext {
    std::span<const Light> lights;
};

class Renderable {
public:
    virtual ~Renderable() = default;

    /// A short name for messages and statistics ("mesh", ...).
    virtual std::string_view kind() const = 0;

    /// Task 1: a footprint per element for this frame's camera.
    virtual std::vector<ScreenFootprint> prepare(const Camera& camera) = 0;

    /// Task 2: appends the intersections of `ray` with the `candidates`,
    /// each naming `self` as its owner.
    virtual void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                           IntersectionList& list) const = 0;

    /// Task 3: composites `hit` (a surface) or the span from `hit` (a volume
    /// entry) over `interval` into `pixel`.
    virtual void shade(const Ray& ray, const Intersection& hit, const DepthInterval& interval,
                       const ShadeContext& context, Pixel& pixel) const = 0;
};

}  // namespace hexray
