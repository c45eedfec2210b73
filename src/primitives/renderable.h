#pragma once
// Every renderable implements R §3's three tasks:
//  1. active list — `prepare` projects the object once per frame and returns
//     one screen footprint per element; the frame files them into the
//     scanline list and keeps the active list as the scanlines advance;
//  2. intersection list — `intersect` tests the candidate elements whose
//     footprint covers the ray's pixel and appends its hits (surfaces) or
//     entry/exit pairs (volumes) to the list;
//  3. shade — a surface hit composites itself into the pixel (`shade`); a
//     volume span is sampled (`sample`) at the sample positions t0 + k·dt
//     shared by every volume on the ray, so overlapping volumes interleave
//     sample by sample and cell or volume boundaries leave no seams.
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
#include "grid/hex_interpolation.h"
#include "primitives/intersection_list.h"
#include "primitives/screen_footprint.h"

namespace hexray {

/// The ray's sample positions t0 + k·dt, shared by every volume on it.
struct SamplePositions {
    double t0 = 0.0;
    double dt = 0.0;  // 0: the scene has no volume
};

struct ShadeContext {
    std::span<const Light> lights;
    SamplePositions samples;
};

/// What a volume remembers along one ray between its samples: the previous
/// sample, for isosurface crossings. The walk keeps one per object per ray
/// and forgets it where the object's spans stop being contiguous.
struct VolumeRayState {
    bool has_previous = false;
    double previous_t = 0.0;
    double previous_value = 0.0;
    // Where the last sample lay inside its element, for the next one's Newton
    // iteration to start from (a curvilinear cell's); element ~0u: none.
    std::uint32_t hint_element = ~0u;
    InversionHint hint;
};

class SampleMix;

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

    /// Task 3 for volumes: adds to `mix` the sample at depth `t` of the span
    /// that `entry` opened, standing for `length` of ray, and any isosurface
    /// crossed since the previous sample. Surfaces add nothing.
    virtual void sample(const Ray& /*ray*/, const Intersection& /*entry*/, double /*t*/, double /*length*/,
                        const ShadeContext& /*context*/, VolumeRayState& /*state*/, SampleMix& /*mix*/) const {}

    /// The largest sample spacing (world units) this object wants; the frame
    /// samples every volume at the smallest request. Surfaces want none (0).
    virtual double preferred_step() const { return 0.0; }
    /// True where the object's image may hold features thinner than the
    /// pixels adaptive refinement traces (scanline/adaptive_refinement.h):
    /// a surface's edges, an isosurface's silhouette. Wherever such an
    /// object's footprint reaches, every pixel is traced.
    virtual bool has_sharp_features() const { return true; }
};

}  // namespace hexray
