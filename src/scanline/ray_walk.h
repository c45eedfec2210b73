#pragma once
#include <span>

#include "primitives/renderable.h"

namespace hexray {

/// Walks a sorted intersection list front to back, keeping the set of open
/// volume spans: between two consecutive intersections every open volume
/// shades that stretch; a surface shades its hit. Stops as soon as the pixel
/// is opaque — an opaque surface ends everything behind it.
void walk_intersections(const Ray& ray, const IntersectionList& list,
                        std::span<const Renderable* const> objects, const ShadeContext& context,
                        Pixel& pixel);

}  // namespace hexray
