#include "scanline/ray_walk.h"

#include <algorithm>

namespace hexray {
namespace {

bool same_span(const Intersection& entry, const Intersection& exit) {
    return entry.object == exit.object && entry.element == exit.element;
}

}  // namespace

void walk_intersections(const Ray& ray, const IntersectionList& list,
                        std::span<const Renderable* const> objects, const ShadeContext& context,
                        Pixel& pixel) {
    // Few volumes overlap on one ray: a small vector beats any set.
    thread_local std::vector<Intersection> open;
    open.clear();
    double t_previous = ray.t_min;
    for (const Intersection& event : list.entries()) {
        if (!open.empty() && event.t > t_previous) {
            const DepthInterval stretch{t_previous, event.t};
            for (const Intersection& span : open) {
                objects[span.object]->shade(ray, span, stretch, context, pixel);
                if (pixel.is_opaque()) return;
            }
        }
        t_previous = std::max(t_previous, event.t);
        switch (event.kind) {
            case IntersectionKind::surface:
                objects[event.object]->shade(ray, event, {event.t, event.t}, context, pixel);
                if (pixel.is_opaque()) return;
                break;
            case IntersectionKind::volume_entry: open.push_back(event); break;
            case IntersectionKind::volume_exit: {
                auto it = std::find_if(open.begin(), open.end(),
                                       [&](const Intersection& e) { return same_span(e, event); });
                if (it != open.end()) open.erase(it);
                break;
            }
        }
    }
}

}  // namespace hexray
