#include "scanline/ray_walk.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "composite/sample_mix.h"

namespace hexray {
namespace {

bool same_span(const Intersection& entry, const Intersection& exit) {
    return entry.object == exit.object && entry.element == exit.element;
}

// The per-ray scratch of one thread: open spans, per-object volume state.
struct WalkState {
    std::vector<Intersection> open;
    std::vector<VolumeRayState> volumes;
    std::vector<int> open_count;
    std::vector<double> closed_at;  // where the object's last span closed; NaN while open or never opened
    SampleMix mix;

    void reset(std::size_t objects) {
        open.clear();
        volumes.assign(objects, VolumeRayState{});
        open_count.assign(objects, 0);
        closed_at.assign(objects, std::numeric_limits<double>::quiet_NaN());
    }
};

// Samples every open span over [a, b]; returns true once the pixel is opaque.
bool sample_stretch(const Ray& ray, double a, double b, std::span<const Renderable* const> objects,
                    const ShadeContext& context, WalkState& state, Pixel& pixel) {
    // A span may ask for its own finer step (a small cell); the stretch is
    // sampled at the finest step any open span asks for.
    SamplePositions s = context.samples;
    for (const Intersection& span : state.open)
        if (span.u > 0.0 && (s.dt == 0.0 || span.u < s.dt)) s.dt = span.u;
    if (!(s.dt > 0.0)) return false;
    auto sample_at = [&](double t, double length) {
        state.mix.clear();
        for (const Intersection& span : state.open)
            objects[span.object]->sample(ray, span, t, length, context, state.volumes[span.object], state.mix);
        state.mix.composite_into(pixel);
        return pixel.is_opaque();
    };
    // Sample positions t0 + k·dt in [a, b).
    const double first = std::ceil((a - s.t0) / s.dt);
    const double last = std::ceil((b - s.t0) / s.dt) - 1.0;
    if (last < first) return sample_at(0.5 * (a + b), b - a);
    for (double k = first; k <= last; k += 1.0) {
        const double t = s.t0 + k * s.dt;
        const double from = k == first ? a : t - 0.5 * s.dt;
        const double to = k == last ? b : t + 0.5 * s.dt;
        if (sample_at(t, to - from)) return true;
    }
    return false;
}

void open_span(const Intersection& entry, WalkState& state) {
    state.open.push_back(entry);
    ++state.open_count[entry.object];
    // A gap in the object along the ray: no isosurface crossing spans it. An
    // exit and the next cell's entry at the same depth (a shared face) is none.
    const double closed = state.closed_at[entry.object];
    if (!std::isnan(closed) && entry.t > closed) state.volumes[entry.object].has_previous = false;
    state.closed_at[entry.object] = std::numeric_limits<double>::quiet_NaN();
}

void close_span(const Intersection& exit, WalkState& state) {
    auto it = std::find_if(state.open.begin(), state.open.end(),
                           [&](const Intersection& e) { return same_span(e, exit); });
    if (it == state.open.end()) return;
    state.open.erase(it);
    if (--state.open_count[exit.object] == 0) state.closed_at[exit.object] = exit.t;
}

}  // namespace

void walk_intersections(const Ray& ray, const IntersectionList& list,
                        std::span<const Renderable* const> objects, const ShadeContext& context,
                        Pixel& pixel) {
    thread_local WalkState state;
    state.reset(objects.size());
    double t_previous = ray.t_min;
    const auto& entries = list.entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Intersection& event = entries[i];
        if (!state.open.empty() && event.t > t_previous &&
            sample_stretch(ray, t_previous, event.t, objects, context, state, pixel))
            return;
        t_previous = std::max(t_previous, event.t);
        switch (event.kind) {
            case IntersectionKind::surface:
                objects[event.object]->shade(ray, event, {event.t, event.t}, context, pixel);
                if (pixel.is_opaque()) return;
                break;
            case IntersectionKind::volume_entry: open_span(event, state); break;
            case IntersectionKind::volume_exit: close_span(event, state); break;
        }
    }
}

}  // namespace hexray
