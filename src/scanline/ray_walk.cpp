#include "scanline/ray_walk.h"

#include <algorithm>

namespace hexray {

void walk_intersections(const Ray& ray, const IntersectionList& list, std::span<const Renderable* const> objects,
                        const ShadeContext& context, RayIntegrator& integrator, Pixel& pixel) {
    integrator.begin_ray(ray);
    double t_previous = ray.t_min;
    for (const Intersection& event : list.entries()) {
        if (integrator.has_open() && event.t > t_previous && integrator.integrate(t_previous, event.t, pixel)) return;
        t_previous = std::max(t_previous, event.t);
        switch (event.kind) {
            case IntersectionKind::surface:
                objects[event.object]->shade(ray, event, {event.t, event.t}, context, pixel);
                if (pixel.is_opaque()) return;
                break;
            case IntersectionKind::volume_entry:
                integrator.enter({event.t, event.object, event.element, event.u});
                break;
            case IntersectionKind::volume_exit: integrator.leave(event.t, event.object, event.element); break;
        }
    }
}

}  // namespace hexray
