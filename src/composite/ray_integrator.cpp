#include "composite/ray_integrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "composite/isosurface.h"
#include "composite/shading.h"

namespace hexray {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool level_between(const VolumeStyle& style, double lo, double hi) {
    for (const Isosurface& iso : style.isosurfaces)
        if (iso.value >= lo && iso.value <= hi) return true;
    return false;
}

// Whether a stretch whose values lie in [lo, hi] can show anything:
// max_opacity(lo, hi) > 0 or a level inside. The table at the ends is one of
// the values max_opacity takes its largest of, and positive for nearly every
// cell a visible ray crosses, so it is asked first: the same answer, without
// max_opacity's searches where it is positive.
bool can_show(const VolumeStyle& style, double lo, double hi) {
    const TransferFunction& transfer = style.transfer;
    return transfer.opacity(lo) > 0.0 || transfer.opacity(hi) > 0.0 || transfer.max_opacity(lo, hi) > 0.0 ||
           level_between(style, lo, hi);
}

}  // namespace

IntegratorSetup::IntegratorSetup(std::vector<const VolumeSource*> sources, Integration scene_default,
                                 std::span<const Light> lights, SamplePositions samples)
    : sources_(std::move(sources)), lights_(lights), samples_(samples) {
    std::vector<std::uint64_t> keys;
    group_.assign(sources_.size(), 0);
    integration_.assign(sources_.size(), scene_default);
    unlit_cells_.assign(sources_.size(), 0);
    for (std::size_t o = 0; o < sources_.size(); ++o) {
        if (!sources_[o]) continue;
        const std::uint64_t key = sources_[o]->volume_group();
        const auto it = std::find(keys.begin(), keys.end(), key);
        group_[o] = static_cast<std::uint32_t>(it - keys.begin());
        if (it == keys.end()) keys.push_back(key);
        integration_[o] = sources_[o]->style().integration.value_or(scene_default);
        unlit_cells_[o] = integration_[o] == Integration::preintegrated && sources_[o]->spans_are_cells() &&
                          !sources_[o]->style().shading;
    }
    group_count_ = std::max<std::size_t>(keys.size(), 1);
}

RayIntegrator::RayIntegrator(const IntegratorSetup& setup)
    : setup_(&setup), states_(setup.object_count()), tracks_(setup.group_count()) {}

void RayIntegrator::begin_ray(const Ray& ray) {
    ray_ = ray;
    open_.clear();
    kept_crossings_.clear();
    std::fill(states_.begin(), states_.end(), VolumeRayState{});
    std::fill(tracks_.begin(), tracks_.end(), Track{});
}

void RayIntegrator::enter(const VolumeSpan& span) {
    if (!setup_->source(span.object)) return;  // not a volume
    open_.push_back(span);
    Track& track = tracks_[setup_->group(span.object)];
    // A gap in the group along the ray: no isosurface crossing spans it. An
    // exit and the next cell's (or block's) entry at one depth is none.
    if (track.open == 0 && track.ever_closed && span.t > track.closed_at) track.has_previous = false;
    ++track.open;
}

void RayIntegrator::leave(double t, std::uint32_t object, std::uint32_t element) {
    const auto it = std::find_if(open_.begin(), open_.end(), [&](const VolumeSpan& s) {
        return s.object == object && s.element == element;
    });
    if (it == open_.end()) return;
    open_.erase(it);  // keeps the order of the others, so mixing is the same for every ray
    Track& track = tracks_[setup_->group(object)];
    if (--track.open == 0) {
        track.closed_at = t;
        track.ever_closed = true;
    }
}

double RayIntegrator::stretch_step() const {
    double dt = setup_->samples().dt;
    const double scale = setup_->samples().span_scale;
    for (const VolumeSpan& span : open_)
        if (span.step > 0.0 && (dt == 0.0 || span.step * scale < dt)) dt = span.step * scale;
    return dt;
}

bool RayIntegrator::integrate(double a, double b, Pixel& pixel) {
    const double dt = stretch_step();
    if (!(dt > 0.0) || open_.empty()) return false;
    tolerance_t_ = 1e-6 * dt;
    if (one_cell_path_ && open_.size() == 1 && setup_->unlit_cells(open_.front().object))
        return integrate_one_cell(a, b, pixel);
    if (const auto opaque = composite_alone(a, b, dt, pixel)) return *opaque;
    if (media_.size() < open_.size() * kBatch) media_.resize(open_.size() * kBatch);
    const bool any_preintegrated = std::any_of(open_.begin(), open_.end(), [&](const VolumeSpan& s) {
        return setup_->integration(s.object) == Integration::preintegrated;
    });
    return any_preintegrated ? integrate_preintegrated(a, b, dt, pixel) : integrate_sampled(a, b, dt, pixel);
}

// One span alone on the ray: its volume may composite the stretch itself
// (VolumeSource::composite_sampled or composite_preintegrated), carrying the
// group's last sample.
std::optional<bool> RayIntegrator::composite_alone(double a, double b, double dt, Pixel& pixel) {
    if (open_.size() != 1) return std::nullopt;
    const VolumeSpan& span = open_.front();
    const VolumeSource& source = *setup_->source(span.object);
    const bool sampled = setup_->integration(span.object) == Integration::sampled;
    if (!sampled && source.spans_are_cells()) return std::nullopt;  // breakpoints at faces, not positions
    Track& track = tracks_[setup_->group(span.object)];
    PreviousSample previous{track.has_previous, track.t, track.value};
    const SampledStretch stretch{a, b, setup_->samples().t0, dt, tolerance_t_};
    std::vector<double>* crossings = keep_crossings_ ? &kept_crossings_ : nullptr;
    const auto opaque =
        sampled ? source.composite_sampled(ray_, span.element, stretch, setup_->lights(), previous, pixel, crossings)
                : source.composite_preintegrated(ray_, span.element, stretch, setup_->lights(), previous, pixel,
                                                 crossings);
    if (opaque) {
        track.has_previous = previous.valid;
        track.t = previous.t;
        track.value = previous.value;
    }
    return opaque;
}

bool RayIntegrator::composite_batch(std::size_t n, Pixel& pixel) {
    for (std::size_t i = 0; i < n; ++i) {
        mix_.clear();
        for (std::size_t slot = 0; slot < open_.size(); ++slot) {
            const SegmentColor& m = media_[slot * kBatch + i];
            if (m.alpha > 0.0) mix_.add_medium(m.premultiplied, m.alpha);
        }
        for (const Surface& s : surfaces_)
            if (s.index == i) mix_.add_surface(s.t, s.color, s.alpha);
        mix_.composite_into(pixel);
        if (pixel.is_opaque()) return true;
    }
    return false;
}

// Positions t0 + k·dt in [a, b), each standing for the ray nearer to it than
// to its neighbours, cut at a and b; none inside: one sample at the middle.
bool RayIntegrator::integrate_sampled(double a, double b, double dt, Pixel& pixel) {
    const double t0 = setup_->samples().t0;
    const double first = std::ceil((a - t0) / dt);
    const double last = std::ceil((b - t0) / dt) - 1.0;
    sample_t_.resize(kBatch);
    sample_length_.resize(kBatch);
    const auto run = [&](std::size_t n) {
        surfaces_.clear();
        for (std::size_t slot = 0; slot < open_.size(); ++slot) sample_span(open_[slot], slot, n);
        return composite_batch(n, pixel);
    };
    if (last < first) {
        sample_t_[0] = 0.5 * (a + b);
        sample_length_[0] = b - a;
        return run(1);
    }
    for (double k = first; k <= last;) {
        std::size_t n = 0;
        for (; n < kBatch && k <= last; ++n, k += 1.0) {
            const double t = t0 + k * dt;
            const double from = k == first ? a : t - 0.5 * dt;
            const double to = k == last ? b : t + 0.5 * dt;
            sample_t_[n] = t;
            sample_length_[n] = to - from;
        }
        if (run(n)) return true;
    }
    return false;
}

// Breakpoints: a, the positions strictly inside (a, b), b.
bool RayIntegrator::integrate_preintegrated(double a, double b, double dt, Pixel& pixel) {
    const double t0 = setup_->samples().t0;
    // Only cells open (a curvilinear grid's): their faces are the breakpoints.
    const bool faces_only = std::all_of(open_.begin(), open_.end(), [&](const VolumeSpan& s) {
        return setup_->integration(s.object) == Integration::preintegrated && setup_->source(s.object)->spans_are_cells();
    });
    if (faces_only) dt = std::numeric_limits<double>::infinity();
    double k = std::floor((a - t0) / dt) + 1.0;
    double from = a;
    sample_t_.resize(kBatch);
    sample_length_.resize(kBatch);
    while (from < b) {
        points_.clear();
        points_.push_back(from);
        while (points_.size() <= kBatch && from < b) {
            const double position = t0 + k * dt;
            from = position < b ? position : b;
            if (position < b) k += 1.0;
            points_.push_back(from);
        }
        const std::size_t n = points_.size() - 1;
        surfaces_.clear();
        for (std::size_t slot = 0; slot < open_.size(); ++slot) {
            const VolumeSpan& span = open_[slot];
            if (setup_->integration(span.object) == Integration::preintegrated) {
                preintegrate_span(span, slot, n);
                continue;
            }
            // A sampled volume overlapping a pre-integrated one: one sample
            // at each stretch's middle.
            for (std::size_t i = 0; i < n; ++i) {
                sample_t_[i] = 0.5 * (points_[i] + points_[i + 1]);
                sample_length_[i] = points_[i + 1] - points_[i];
            }
            sample_span(span, slot, n);
        }
        if (composite_batch(n, pixel)) return true;
    }
    return false;
}

double RayIntegrator::value_at(const VolumeSpan& span, double t) {
    const std::array<double, 1> at{t};
    std::array<double, 1> value{};
    setup_->source(span.object)->values_along(ray_, span.element, at, FieldRole::opacity, states_[span.object], value, {});
    return value[0];
}

glm::dvec3 RayIntegrator::gradient_at(const VolumeSpan& span, double t) {
    const std::array<double, 1> at{t};
    std::array<glm::dvec3, 1> g{};
    setup_->source(span.object)->gradients_along(ray_, span.element, at, g);
    return g[0];
}

double RayIntegrator::refine(const VolumeSpan& span, double ta, double va, double tb, double vb, double level) {
    const auto along_ray = [&](double s) {
        const double v = value_at(span, s);
        return std::isnan(v) ? vb : v;  // an empty cell inside the bracket: keep the bracket's end
    };
    return refine_crossing(along_ray, ta, va, tb, vb, level, tolerance_t_);
}

glm::dvec3 RayIntegrator::surface_color(const VolumeSpan& span, const Isosurface& iso, double t) {
    const glm::dvec3 g = gradient_at(span, t);
    const double magnitude = glm::length(g);
    if (!(magnitude > 0.0)) return iso.color;
    const VolumeStyle& style = setup_->source(span.object)->style();
    return shade_phong(iso.color, ray_.at(t), g / magnitude, -glm::normalize(ray_.direction), setup_->lights(),
                       style.material);
}

AffineLight RayIntegrator::light_at(const VolumeSpan& span, const glm::dvec3& gradient, double t) const {
    const VolumeStyle& style = setup_->source(span.object)->style();
    const double magnitude = glm::length(gradient);
    if (!style.shading || !(magnitude > style.gradient_threshold) || magnitude == 0.0) return {};
    const glm::dvec3 world = ray_.at(t), normal = gradient / magnitude, to_viewer = -glm::normalize(ray_.direction);
    const glm::dvec3 dark = shade_phong(glm::dvec3(0.0), world, normal, to_viewer, setup_->lights(), style.material);
    const glm::dvec3 white = shade_phong(glm::dvec3(1.0), world, normal, to_viewer, setup_->lights(), style.material);
    return {white - dark, dark};
}

void RayIntegrator::add_sampled_crossings(const VolumeSpan& span, double ta, double va, double tb, double vb,
                                          std::size_t index) {
    for (const Isosurface& iso : setup_->source(span.object)->style().isosurfaces) {
        if (!crosses_level(va, vb, iso.value)) continue;
        const double t = refine(span, ta, va, tb, vb, iso.value);
        surfaces_.push_back({index, t, surface_color(span, iso, t), iso.opacity});
        if (keep_crossings_) kept_crossings_.push_back(t);
    }
}

// The sampled integration of one span at sample_t_[0, n): fills the span's
// media and the isosurface crossings since its previous sample.
void RayIntegrator::sample_span(const VolumeSpan& span, std::size_t slot, std::size_t n) {
    const VolumeSource& source = *setup_->source(span.object);
    const VolumeStyle& style = source.style();
    Track& track = tracks_[setup_->group(span.object)];
    values_.resize(n);
    skipped_.assign(n, 0);
    const std::span<const double> at(sample_t_.data(), n);
    source.values_along(ray_, span.element, at, FieldRole::opacity, states_[span.object], values_, skipped_);
    SegmentColor* media = &media_[slot * kBatch];
    gradient_t_.clear();
    gradient_index_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        media[i] = {};
        const double v = values_[i], t = sample_t_[i];
        if (std::isnan(v)) {  // an empty cell: transparent, and no crossing spans it
            track.has_previous = false;
            continue;
        }
        if (track.has_previous && !style.isosurfaces.empty()) add_sampled_crossings(span, track.t, track.value, t, v, i);
        track = {true, t, v, track.open, track.closed_at, track.ever_closed};
        if (skipped_[i]) continue;
        media[i].alpha = style.transfer.opacity_for_length(v, sample_length_[i]);
        if (media[i].alpha > 0.0 && style.shading) {
            gradient_t_.push_back(t);
            gradient_index_.push_back(i);
        }
    }
    if (source.has_color_field()) {
        colors_.resize(n);
        source.values_along(ray_, span.element, at, FieldRole::color, states_[span.object], colors_, {});
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!(media[i].alpha > 0.0)) continue;
        const double c = source.has_color_field() ? colors_[i] : values_[i];
        if (std::isnan(c)) media[i].alpha = 0.0;
        else media[i].premultiplied = style.transfer.color(c);
    }
    if (!gradient_t_.empty()) {
        gradients_.resize(gradient_t_.size());
        source.gradients_along(ray_, span.element, gradient_t_, gradients_);
        for (std::size_t g = 0; g < gradient_t_.size(); ++g) {
            SegmentColor& m = media[gradient_index_[g]];
            m.premultiplied = light_at(span, gradients_[g], gradient_t_[g])(m.premultiplied);
        }
    }
    for (std::size_t i = 0; i < n; ++i) media[i].premultiplied *= media[i].alpha;
}

// The pre-integrated integration of one span over the stretches between
// points_[0, n]: each is evaluated at its ends and thirds in one batch, then
// subdivided where it is not linear enough.
void RayIntegrator::preintegrate_span(const VolumeSpan& span, std::size_t slot, std::size_t n) {
    const VolumeSource& source = *setup_->source(span.object);
    const VolumeStyle& style = source.style();
    const TransferFunction& transfer = style.transfer;
    Track& track = tracks_[setup_->group(span.object)];
    t_.resize(3 * n + 1);
    for (std::size_t i = 0; i < n; ++i) {
        const double h = points_[i + 1] - points_[i];
        t_[3 * i] = points_[i];
        t_[3 * i + 1] = points_[i] + h / 3.0;
        t_[3 * i + 2] = points_[i] + 2.0 * h / 3.0;
    }
    t_[3 * n] = points_[n];
    values_.resize(t_.size());
    skipped_.assign(t_.size(), 0);
    if (source.has_color_field()) colors_.resize(t_.size());
    const double tolerance = kLinearityFraction * transfer.value_resolution();
    // One cell: the field along it as a cubic where the volume has one, so
    // values cost a few multiply-adds, not an interpolation each.
    cubic_ = n == 1 && source.spans_are_cells() &&
             source.cubics_along(ray_, span.element, points_[0], points_[1], kCubicFraction * transfer.value_resolution(),
                                 states_[span.object], opacity_cubic_, color_cubic_);
    if (cubic_) {
        cubic_ta_ = points_[0];
        cubic_length_ = points_[1] - points_[0];
        for (std::size_t j = 0; j < 4; ++j) {
            const double x = j == 3 ? 1.0 : static_cast<double>(j) / 3.0;
            values_[j] = opacity_cubic_(x);
            if (source.has_color_field()) colors_[j] = color_cubic_(x);
        }
    } else {
        source.values_along(ray_, span.element, t_, FieldRole::opacity, states_[span.object], values_, skipped_);
        if (source.has_color_field())
            source.values_along(ray_, span.element, t_, FieldRole::color, states_[span.object], colors_, {});
    }
    // Which stretches can show anything, and their middles' gradients.
    visible_.assign(n, 0);
    gradient_t_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const double* v = &values_[3 * i];
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
        if (skipped_[3 * i] && skipped_[3 * i + 1] && skipped_[3 * i + 2] && skipped_[3 * i + 3]) continue;
        double lo = std::min({v[0], v[1], v[2], v[3]}) - tolerance, hi = std::max({v[0], v[1], v[2], v[3]}) + tolerance;
        if (track.has_previous && i == 0) lo = std::min(lo, track.value), hi = std::max(hi, track.value);
        visible_[i] = can_show(style, lo, hi);
        if (visible_[i] && style.shading) gradient_t_.push_back(0.5 * (points_[i] + points_[i + 1]));
    }
    gradients_.resize(gradient_t_.size());
    if (!gradient_t_.empty()) source.gradients_along(ray_, span.element, gradient_t_, gradients_);
    std::size_t next_gradient = 0;
    SegmentColor* media = &media_[slot * kBatch];
    for (std::size_t i = 0; i < n; ++i) {
        media[i] = {};
        const double* v = &values_[3 * i];
        if (!visible_[i]) {
            if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) track.has_previous = false;
            else track = {true, t_[3 * i + 3], v[3], track.open, track.closed_at, track.ever_closed};
            continue;
        }
        const AffineLight light =
            style.shading ? light_at(span, gradients_[next_gradient], gradient_t_[next_gradient]) : AffineLight{};
        if (style.shading) ++next_gradient;
        Piece piece;
        for (int j = 0; j < 4; ++j) {
            piece.t[j] = t_[3 * i + static_cast<std::size_t>(j)];
            piece.v[j] = v[j];
        }
        // Partly in skipped space: the representatives are no values to
        // integrate between, so the stretch is evaluated again in full.
        if (skipped_[3 * i] || skipped_[3 * i + 1] || skipped_[3 * i + 2] || skipped_[3 * i + 3])
            source.values_along(ray_, span.element, piece.t, FieldRole::opacity, states_[span.object], piece.v, {});
        for (int j = 0; j < 4; ++j)
            piece.c[j] = source.has_color_field() ? colors_[3 * i + static_cast<std::size_t>(j)] : piece.v[j];
        subdivide(span, piece, 0, tolerance, light, media[i]);
    }
}

// One unlit cell alone on the ray, [a, b] between its faces: the common
// curvilinear case, and what integrate_preintegrated, preintegrate_span and
// composite_batch do for it (the same evaluations in the same order, the
// same pieces, the result bit for bit) without their batches, scratch
// vectors and sample mix, which cost as much as the cell's integral.
bool RayIntegrator::integrate_one_cell(double a, double b, Pixel& pixel) {
    const VolumeSpan& span = open_.front();
    const VolumeSource& source = *setup_->source(span.object);
    const VolumeStyle& style = source.style();
    const TransferFunction& transfer = style.transfer;
    const bool two_fields = source.has_color_field();
    VolumeRayState& state = states_[span.object];
    const double h = b - a;
    Piece piece{{a, a + h / 3.0, a + 2.0 * h / 3.0, b}, {}, {}};
    std::array<std::uint8_t, 4> skipped{};
    cubic_ = source.cubics_along(ray_, span.element, a, b, kCubicFraction * transfer.value_resolution(), state,
                                 opacity_cubic_, color_cubic_);
    if (cubic_) {
        cubic_ta_ = a;
        cubic_length_ = h;
        for (std::size_t j = 0; j < 4; ++j) {
            const double x = j == 3 ? 1.0 : static_cast<double>(j) / 3.0;
            piece.v[j] = opacity_cubic_(x);
            if (two_fields) piece.c[j] = color_cubic_(x);
        }
    } else {
        source.values_along(ray_, span.element, piece.t, FieldRole::opacity, state, piece.v, skipped);
        if (two_fields) source.values_along(ray_, span.element, piece.t, FieldRole::color, state, piece.c, {});
    }
    Track& track = tracks_[setup_->group(span.object)];
    const double* v = piece.v;
    const bool empty = std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3]);
    const double tolerance = kLinearityFraction * transfer.value_resolution();
    bool visible = false;
    if (!empty && !(skipped[0] && skipped[1] && skipped[2] && skipped[3])) {
        double lo = std::min({v[0], v[1], v[2], v[3]}) - tolerance, hi = std::max({v[0], v[1], v[2], v[3]}) + tolerance;
        if (track.has_previous) lo = std::min(lo, track.value), hi = std::max(hi, track.value);
        visible = can_show(style, lo, hi);
    }
    if (!visible) {
        if (empty) track.has_previous = false;
        else track = {true, b, v[3], track.open, track.closed_at, track.ever_closed};
        return pixel.is_opaque();
    }
    // Partly in skipped space: evaluated again in full (preintegrate_span).
    if (skipped[0] || skipped[1] || skipped[2] || skipped[3])
        source.values_along(ray_, span.element, piece.t, FieldRole::opacity, state, piece.v, {});
    if (!two_fields) std::copy(piece.v, piece.v + 4, piece.c);
    SegmentColor out;
    subdivide(span, piece, 0, tolerance, AffineLight{}, out);
    // The sample mix of one medium composites it exactly as given.
    if (out.alpha > 0.0) pixel.composite_premultiplied(out.premultiplied, out.alpha);
    return pixel.is_opaque();
}

// A piece whose values at its thirds lie within `tolerance` of the chord is
// linear enough: it is integrated as the three linear stretches through its
// four values (as accurate as three times the evaluations would be along
// chords, for the price of the integrals), or as one where they lie within
// kOneStretchFraction of the transfer function's resolution of it (most
// cells of a smooth field: a third of the integrals). Otherwise each third
// is evaluated at its own thirds, in one batch, and taken in turn, front to
// back.
void RayIntegrator::subdivide(const VolumeSpan& span, const Piece& piece, int depth, double tolerance,
                              const AffineLight& light, SegmentColor& out) {
    const double* v = piece.v;
    const double deviation =
        std::max(std::abs(v[1] - (2.0 * v[0] + v[3]) / 3.0), std::abs(v[2] - (v[0] + 2.0 * v[3]) / 3.0));
    const VolumeSource& source = *setup_->source(span.object);
    if (deviation <= kOneStretchFraction * source.style().transfer.value_resolution()) {
        integrate_linear(span, piece.t[0], v[0], piece.c[0], piece.t[3], v[3], piece.c[3], light, out);
        return;
    }
    if (deviation <= tolerance || depth >= kMaxSubdivision) {
        for (int j = 0; j < 3; ++j)
            integrate_linear(span, piece.t[j], v[j], piece.c[j], piece.t[j + 1], v[j + 1], piece.c[j + 1], light, out);
        return;
    }
    std::array<double, 6> at{}, values{}, colors{};
    std::array<std::uint8_t, 6> skipped{};
    for (int j = 0; j < 3; ++j) {
        const double h = piece.t[j + 1] - piece.t[j];
        at[static_cast<std::size_t>(2 * j)] = piece.t[j] + h / 3.0;
        at[static_cast<std::size_t>(2 * j + 1)] = piece.t[j] + 2.0 * h / 3.0;
    }
    if (cubic_) {
        for (std::size_t j = 0; j < at.size(); ++j) {
            const double x = (at[j] - cubic_ta_) / cubic_length_;
            values[j] = opacity_cubic_(x);
            colors[j] = source.has_color_field() ? color_cubic_(x) : values[j];
        }
    } else {
        source.values_along(ray_, span.element, at, FieldRole::opacity, states_[span.object], values, skipped);
        if (source.has_color_field())
            source.values_along(ray_, span.element, at, FieldRole::color, states_[span.object], colors, {});
        else colors = values;
    }
    for (int j = 0; j < 3; ++j) {
        const auto a = static_cast<std::size_t>(2 * j);
        const Piece third{{piece.t[j], at[a], at[a + 1], piece.t[j + 1]},
                          {v[j], values[a], values[a + 1], v[j + 1]},
                          {piece.c[j], colors[a], colors[a + 1], piece.c[j + 1]}};
        if (std::isnan(values[a]) || std::isnan(values[a + 1])) {
            tracks_[setup_->group(span.object)].has_previous = false;
            continue;
        }
        subdivide(span, third, depth + 1, tolerance, light, out);
    }
}

// One stretch along which the value goes linearly from va to vb (colour
// field from ca to cb): cut at the isosurface crossings, exact ones refined
// on the field itself, each part pre-integrated and each crossing composited
// in depth order.
void RayIntegrator::integrate_linear(const VolumeSpan& span, double ta, double va, double ca, double tb, double vb,
                                     double cb, const AffineLight& light, SegmentColor& out) {
    const VolumeSource& source = *setup_->source(span.object);
    const VolumeStyle& style = source.style();
    Track& track = tracks_[setup_->group(span.object)];
    // Where two cells or blocks meet, their values at the shared point
    // differ by rounding: snapped together, so a level that lies on the face
    // is not crossed back and forth. A real jump (an interpolant that is not
    // continuous across faces) is larger and counts at the meeting point.
    if (track.has_previous && std::abs(track.t - ta) <= tolerance_t_ &&
        std::abs(va - track.value) <=
            1e-9 * (std::max(std::abs(va), std::abs(track.value)) + style.transfer.value_resolution()))
        va = track.value;
    crossings_.clear();
    for (const Isosurface& iso : style.isosurfaces) {
        if (track.has_previous && crosses_level(track.value, va, iso.value)) crossings_.push_back({ta, &iso});
        if (crosses_level(va, vb, iso.value)) crossings_.push_back({refine(span, ta, va, tb, vb, iso.value), &iso});
    }
    if (crossings_.size() > 1) std::sort(crossings_.begin(), crossings_.end(), [](const auto& x, const auto& y) {
        return x.first < y.first || (x.first == y.first && x.second->value < y.second->value);
    });
    const auto add_part = [&](double v0, double c0, double v1, double c1, double length) {
        if (!(length > 0.0) || out.alpha >= 1.0) return;
        out.add_behind(source.has_color_field()
                           ? integrate_segment(style.transfer, v0, v1, c0, c1, length, light)
                           : integrate_segment(style.transfer, v0, v1, length, light));
    };
    double t = ta, value = va, color = ca;
    for (const auto& [tc, iso] : crossings_) {
        if (tc > t) {
            const double c = tb > ta ? ca + (cb - ca) * (tc - ta) / (tb - ta) : ca;
            add_part(value, color, iso->value, c, tc - t);
            t = tc;
            value = iso->value;
            color = c;
        }
        out.add_behind({surface_color(span, *iso, tc) * iso->opacity, iso->opacity});
        if (keep_crossings_) kept_crossings_.push_back(tc);
    }
    add_part(value, color, vb, cb, tb - t);
    track = {true, tb, vb, track.open, track.closed_at, track.ever_closed};
}

}  // namespace hexray
