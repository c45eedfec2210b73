#pragma once
#include <span>

#include "composite/ray_integrator.h"
#include "primitives/renderable.h"

namespace hexray {

/// Walks a sorted intersection list front to back. A volume entry opens a
/// span in the ray integrator and its exit closes it; between two consecutive
/// intersections the integrator composites every open span (sample by
/// sample, or pre-integrated: composite/ray_integrator.h); a surface
/// composites its hit. Stops as soon as the pixel is opaque — an opaque
/// surface ends everything behind it.
void walk_intersections(const Ray& ray, const IntersectionList& list, std::span<const Renderable* const> objects,
                        const ShadeContext& context, RayIntegrator& integrator, Pixel& pixel);

}  // namespace hexray
