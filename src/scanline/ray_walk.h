#pragma once
#include <span>

#include "primitives/renderable.h"

namespace hexray {

/// Walks a sorted intersection list front to back, keeping the set of open
/// volume spans. Between two consecutive intersections the open volumes are
/// sampled at the ray's shared sample positions, all volumes at one position
/// mixed into one sample; a surface composites its hit. Stops as soon as the
/// pixel is opaque — an opaque surface ends everything behind it.
///
/// Each sample stands for the stretch of ray closer to it than to its
/// neighbours, cut where a span begins or ends, so the lengths of a span's
/// samples add up to the span's length exactly; a span too short to hold a
/// sample position is sampled once at its middle.
void walk_intersections(const Ray& ray, const IntersectionList& list,
                        std::span<const Renderable* const> objects, const ShadeContext& context,
                        Pixel& pixel);

}  // namespace hexray
