#pragma once
// Every renderable implements R §3's three tasks:
//  1. active list — `prepare` projects the object once per frame and returns
//     one screen footprint per element; the frame files them into the
//     scanline list and keeps the active list as the scanlines advance;
//  2. intersection list — `intersect` tests the candidate elements whose
//     footprint covers the ray's pixel and appends its hits (surfaces) or
//     entry/exit pairs (volumes) to the list;
//  3. shade — a surface hit composites itself into the pixel (`shade`); a
//     volume hands the ray integrator (composite/ray_integrator.h) the
//     field's values at points of its elements (`volume_source`), and the
//     integrator composites its spans.
// `prepare` runs alone; `intersect` and `shade` run on many threads at once
// and must not change the object.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "composite/pixel.h"
#include "composite/ray_integrator.h"
#include "core/bounds.h"
#include "core/camera.h"
#include "core/light.h"
#include "core/ray.h"
#include "primitives/intersection_list.h"
#include "primitives/screen_footprint.h"

namespace hexray {

struct ShadeContext {
    std::span<const Light> lights;
    SamplePositions samples;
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

    /// Task 3 for surfaces: composites the surface hit into `pixel`.
    /// `interval` is [hit.t, hit.t].
    virtual void shade(const Ray& ray, const Intersection& hit, const DepthInterval& interval,
                       const ShadeContext& context, Pixel& pixel) const = 0;

    /// Task 3 for volumes: what the ray integrator asks of the object's
    /// elements; nullptr for surfaces.
    virtual const VolumeSource* volume_source() const { return nullptr; }

    /// The largest sample spacing (world units) this object wants; the frame
    /// samples every volume at the smallest request. Surfaces want none (0).
    virtual double preferred_step() const { return 0.0; }
    /// The box the object occupies in the world, for framing a camera on the
    /// scene (core/camera_framing.h); empty for an object with no extent.
    virtual Bounds world_bounds() const { return {}; }
    /// True where the object's image may hold features thinner than the
    /// pixels adaptive refinement traces (scanline/adaptive_refinement.h):
    /// a surface's edges, an isosurface's silhouette. Wherever such an
    /// object's footprint reaches, every pixel is traced.
    virtual bool has_sharp_features() const { return true; }
};

}  // namespace hexray
