#include "primitives/rectilinear_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexray {
namespace {

// Ray–box slab test in grid space: the (t_entry, t_exit) where the ray is
// inside [lo, hi], if it meets the box at all.
std::optional<std::pair<double, double>> ray_box(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo,
                                                 const glm::dvec3& hi) {
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
            continue;
        }
        double near = (lo[a] - o[a]) / d[a], far = (hi[a] - o[a]) / d[a];
        if (near > far) std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
    }
    if (!(t0 < t1)) return std::nullopt;  // also a box of zero thickness along the ray
    return std::pair{t0, t1};
}

glm::dvec3 box_corner(const glm::dvec3& lo, const glm::dvec3& hi, int c) {
    return {(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
}

}  // namespace

double default_volume_step(const RectilinearGrid& grid, const Transform& placement) {
    double smallest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const auto& planes = grid.planes(a);
        glm::dvec3 axis(0.0);
        axis[a] = 1.0;
        const double scale = glm::length(placement.vector(axis));
        for (std::size_t i = 1; i < planes.size(); ++i) smallest = std::min(smallest, (planes[i] - planes[i - 1]) * scale);
    }
    return std::isfinite(smallest) ? 0.5 * smallest : 1.0;
}

RectilinearVolume::RectilinearVolume(std::shared_ptr<const RectilinearGrid> grid,
                                     const RectilinearVolumeSettings& settings, const Transform& placement,
                                     VolumeStyle style)
    : BatchedVolume(std::move(style), !settings.color_field.empty(), default_volume_step(*grid, placement)),
      grid_(std::move(grid)),
      sampler_(*grid_),
      field_(&grid_->field(settings.field)),
      color_field_(settings.color_field.empty() ? field_ : &grid_->field(settings.color_field)),
      interpolation_(settings.interpolation),
      placement_(placement),
      step_(settings.step > 0.0 ? settings.step : default_volume_step(*grid_, placement)),
      sharp_features_(settings.sharp_features),
      box_lo_(grid_->bounds_min()),
      box_hi_(grid_->bounds_max()) {
    if (settings.skip_empty_space) {
        blocks_.emplace(*grid_, *field_);
        block_invisible_ = classify_blocks();
    }
    const bool trilinear = interpolation_ == Interpolation::trilinear || interpolation_ == Interpolation::isoparametric;
    if (settings.fast_march && trilinear && !has_color_field() && RectilinearMarcher::supports(*grid_))
        marcher_ = std::make_unique<RectilinearMarcher>(*grid_, *field_, placement_, this->style(),
                                                        settings.skip_empty_space);
}

std::optional<bool> RectilinearVolume::composite_sampled(const Ray& ray, std::uint32_t, const SampledStretch& stretch,
                                                         std::span<const Light> lights, PreviousSample& previous,
                                                         Pixel& pixel, std::vector<double>* crossings) const {
    if (!marcher_) return std::nullopt;
    return marcher_->composite(ray, stretch, lights, previous, pixel, crossings);
}

std::optional<bool> RectilinearVolume::composite_preintegrated(const Ray& ray, std::uint32_t,
                                                               const SampledStretch& stretch,
                                                               std::span<const Light> lights,
                                                               PreviousSample& previous, Pixel& pixel,
                                                               std::vector<double>* crossings) const {
    if (!marcher_) return std::nullopt;
    return marcher_->composite_preintegrated(ray, stretch, lights, previous, pixel, crossings);
}

std::vector<std::uint8_t> RectilinearVolume::classify_blocks() const {
    std::vector<std::uint8_t> invisible(blocks_->block_count(), 0);
    for (std::size_t b = 0; b < invisible.size(); ++b) {
        const ValueRange& r = blocks_->range(b);
        if (r.min > r.max) continue;  // only empty nodes: the sampler already makes it transparent
        bool hidden = style().transfer.max_opacity(r.min, r.max) <= 0.0;
        for (const Isosurface& iso : style().isosurfaces)
            hidden = hidden && (r.max < iso.value || r.min >= iso.value);  // entirely on one side
        invisible[b] = hidden;
    }
    return invisible;
}

std::vector<ScreenFootprint> RectilinearVolume::prepare(const Camera& camera) {
    FootprintBuilder builder(camera);  // clipped at the eye plane: behind the eye or out of view, none
    for (int c = 0; c < 8; ++c)
        builder.add(footprint_point(camera, placement_.point(box_corner(box_lo_, box_hi_, c))));
    return {builder.finish()};
}

Bounds RectilinearVolume::world_bounds() const {
    Bounds b;
    for (int c = 0; c < 8; ++c) b.add(placement_.point(box_corner(box_lo_, box_hi_, c)));
    return b;
}

void RectilinearVolume::intersect(const Ray& ray, std::span<const ElementId>, std::uint32_t self,
                                  IntersectionList& list) const {
    // An affine map keeps the ray parameter: t in grid space is t in the world.
    const auto hit = ray_box(placement_.inverse_point(ray.origin), placement_.inverse_vector(ray.direction), box_lo_,
                             box_hi_);
    if (!hit) return;
    const double t_entry = std::max(hit->first, ray.t_min), t_exit = std::min(hit->second, ray.t_max);
    if (!(t_entry < t_exit)) return;
    list.add(Intersection{t_entry, self, 0, IntersectionKind::volume_entry, 0.0, 0.0});
    list.add(Intersection{t_exit, self, 0, IntersectionKind::volume_exit, 0.0, 0.0});
}

std::optional<double> RectilinearVolume::value_at(const glm::dvec3& world, std::uint32_t, FieldRole role,
                                                  VolumeRayState*) const {
    const NamedField& field = role == FieldRole::color ? *color_field_ : *field_;
    return sampler_.value(field, placement_.inverse_point(world), interpolation_);
}

bool RectilinearVolume::in_box(const glm::dvec3& world) const {
    const glm::dvec3 p = placement_.inverse_point(world), lo = box_lo_, hi = box_hi_;
    for (int a = 0; a < 3; ++a)
        if (lo[a] < hi[a] && !(p[a] >= lo[a] && p[a] <= hi[a])) return false;
    return true;
}

bool RectilinearVolume::is_empty_space(const glm::dvec3& world, std::uint32_t, double& representative) const {
    if (!blocks_) return false;
    const CellLocation c = sampler_.locate(placement_.inverse_point(world));
    const std::size_t b = blocks_->block_of(c.i, c.j, c.k);
    if (!block_invisible_[b] || !sampler_.cell_is_valid(c)) return false;
    representative = blocks_->range(b).min;
    return true;
}

}  // namespace hexray
