#pragma once
// The ray integrator (after VTK's vtkUnstructuredGridVolumeRayIntegrator and
// Open VKL's interval iterators): the volumes' traversal hands it, front to
// back, the spans a ray spends inside them — depth range, owner, element —
// and it asks each owner for the field's values (and gradients) at points of
// the element, then applies the transfer function, isosurfaces and shading,
// once, for every kind of volume. It owns the per-ray state: each object's
// Newton hint, and each volume group's last value, so an isosurface crossed
// between two blocks of one grid, or between two cells, is found.
//
// Positions t0 + k·dt are shared by every volume on the ray (dt: the scene's
// step, or the finest step an open span asks for), so cell and volume
// boundaries leave no seams; where several volumes are open, what each adds
// over one stretch between positions is mixed as one (SampleMix), so their
// order does not matter. Two integrations (composite/integration.h):
//  - sampled: one sample per position, standing for the ray nearest to it,
//    cut where a span begins or ends (a span holding no position is sampled
//    at its middle); isosurfaces between consecutive samples;
//  - preintegrated: each stretch between consecutive breakpoints (span ends
//    and positions; only the ends — a curvilinear cell's faces — where every
//    open span is a cell, VolumeSource::spans_are_cells) is composited from the
//    values at its ends (composite/segment_integral.h), after subdividing it
//    until the field departs from linear by at most kLinearityFraction of
//    the transfer function's resolution (TransferFunction::value_resolution,
//    its narrowest control-point spacing): a trilinear field is cubic along
//    a ray, and a departure that small moves the value by a small fraction
//    of the narrowest feature the map can show. A stretch whose value range
//    (widened by that tolerance) is invisible and holds no isosurface level
//    is not subdivided. A cell whose volume gives its field along the ray as
//    a cubic (VolumeSource::cubics_along) is evaluated and subdivided on the
//    cubic, with no interpolation per value; a stretch within
//    kOneStretchFraction of linear is one piece. Lit segments use the
//    gradient at the stretch's middle. Isosurfaces are exact crossings
//    inside each linear piece.
//
// No allocation per ray once the scratch has grown, and one virtual call per
// batch of values (up to kBatch positions), none per sample.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "composite/integration.h"
#include "composite/pixel.h"
#include "composite/sample_mix.h"
#include "composite/segment_integral.h"
#include "composite/volume_source.h"
#include "core/light.h"

namespace hexray {

/// The ray's sample positions t0 + k·dt, shared by every volume on it.
struct SamplePositions {
    double t0 = 0.0;
    double dt = 0.0;          // 0: the scene has no volume
    double span_scale = 1.0;  // scales the steps spans ask for ([render] step_scale)
};

/// A span's front: where a volume's element begins along the ray.
struct VolumeSpan {
    double t = 0.0;
    std::uint32_t object = 0;
    std::uint32_t element = 0;
    double step = 0.0;  // the span's own sample step; 0: the shared one
};

/// What stays the same for every ray of a frame: the objects' volumes
/// (nullptr for surfaces), their groups and integrations, the lights.
class IntegratorSetup {
public:
    IntegratorSetup(std::vector<const VolumeSource*> sources, Integration scene_default,
                    std::span<const Light> lights, SamplePositions samples);

    std::size_t object_count() const { return sources_.size(); }
    std::size_t group_count() const { return group_count_; }
    const VolumeSource* source(std::uint32_t object) const { return sources_[object]; }
    std::uint32_t group(std::uint32_t object) const { return group_[object]; }
    Integration integration(std::uint32_t object) const { return integration_[object]; }
    /// Whether the object is a pre-integrated volume of cells (a curvilinear
    /// grid's: VolumeSource::spans_are_cells) whose samples are not lit: a
    /// span of it alone on the ray takes RayIntegrator's one-cell path.
    bool unlit_cells(std::uint32_t object) const { return unlit_cells_[object] != 0; }
    std::span<const Light> lights() const { return lights_; }
    SamplePositions samples() const { return samples_; }

private:
    std::vector<const VolumeSource*> sources_;
    std::vector<std::uint32_t> group_;
    std::vector<Integration> integration_;
    std::vector<std::uint8_t> unlit_cells_;
    std::size_t group_count_ = 0;
    std::span<const Light> lights_;
    SamplePositions samples_;
};

class RayIntegrator {
public:
    static constexpr std::size_t kBatch = 16;
    static constexpr double kLinearityFraction = 1.0 / 32.0;
    static constexpr int kMaxSubdivision = 6;  // 64 pieces per stretch at most
    /// A stretch whose values at its thirds lie this close to its chord (as
    /// a fraction of the transfer function's resolution) is one linear piece.
    static constexpr double kOneStretchFraction = 1.0 / 256.0;
    /// How far (the same fraction) a cell's cubic may be off the interpolant
    /// (VolumeSource::cubics_along) and still stand for it.
    static constexpr double kCubicFraction = 1.0 / 256.0;

    explicit RayIntegrator(const IntegratorSetup& setup);

    /// Forgets the last ray: no span open, no state kept.
    void begin_ray(const Ray& ray);
    void enter(const VolumeSpan& span);
    /// Closes the open span of `object` and `element`, if any, at depth t.
    void leave(double t, std::uint32_t object, std::uint32_t element);
    bool has_open() const { return !open_.empty(); }
    /// Composites every open span over [a, b] into `pixel`; true once it is opaque.
    bool integrate(double a, double b, Pixel& pixel);

    /// For tests and diagnostics: when on, the depths of the isosurface
    /// crossings composited since begin_ray, in the order found.
    void keep_crossings(bool on) { keep_crossings_ = on; }
    /// For tests: off, a lone unlit cell takes the general path (batches of
    /// stretches, the sample mix) instead of integrate_one_cell; the result
    /// is the same bit for bit.
    void allow_one_cell_path(bool on) { one_cell_path_ = on; }
    const std::vector<double>& crossings() const { return kept_crossings_; }

private:
    struct Track {  // a volume group's last value along the ray
        bool has_previous = false;
        double t = 0.0, value = 0.0;
        int open = 0;
        double closed_at = 0.0;
        bool ever_closed = false;
    };
    struct Surface {  // an isosurface crossing, by sample index
        std::size_t index;
        double t;
        glm::dvec3 color;
        double alpha;
    };
    struct Piece {  // a stretch of a span: its ends and the values at its thirds (opacity v, colour c)
        double t[4];
        double v[4];
        double c[4];
    };

    double stretch_step() const;
    std::optional<bool> composite_alone(double a, double b, double dt, Pixel& pixel);
    bool integrate_sampled(double a, double b, double dt, Pixel& pixel);
    bool integrate_preintegrated(double a, double b, double dt, Pixel& pixel);
    bool integrate_one_cell(double a, double b, Pixel& pixel);
    bool composite_batch(std::size_t n, Pixel& pixel);
    void sample_span(const VolumeSpan& span, std::size_t slot, std::size_t n);
    void preintegrate_span(const VolumeSpan& span, std::size_t slot, std::size_t n);
    void subdivide(const VolumeSpan& span, const Piece& piece, int depth, double tolerance, const AffineLight& light,
                   SegmentColor& out);
    void integrate_linear(const VolumeSpan& span, double ta, double va, double ca, double tb, double vb, double cb,
                          const AffineLight& light, SegmentColor& out);
    void add_sampled_crossings(const VolumeSpan& span, double ta, double va, double tb, double vb, std::size_t index);
    double value_at(const VolumeSpan& span, double t);
    glm::dvec3 gradient_at(const VolumeSpan& span, double t);
    double refine(const VolumeSpan& span, double ta, double va, double tb, double vb, double level);
    glm::dvec3 surface_color(const VolumeSpan& span, const Isosurface& iso, double t);
    AffineLight light_at(const VolumeSpan& span, const glm::dvec3& gradient, double t) const;

    const IntegratorSetup* setup_;
    Ray ray_;
    std::vector<VolumeSpan> open_;
    std::vector<VolumeRayState> states_;  // per object
    std::vector<Track> tracks_;           // per group
    SampleMix mix_;
    // Scratch, reused from ray to ray.
    std::vector<double> sample_t_, sample_length_, points_, t_, values_, colors_;
    std::vector<std::uint8_t> skipped_, visible_;
    std::vector<glm::dvec3> gradients_;
    std::vector<double> gradient_t_;
    std::vector<std::size_t> gradient_index_;
    std::vector<SegmentColor> media_;  // [open span slot][batch index]
    std::vector<Surface> surfaces_;
    std::vector<std::pair<double, const Isosurface*>> crossings_;
    double tolerance_t_ = 0.0;
    // The span being pre-integrated, as cubics over [cubic_ta_, + cubic_length_], where its volume gave them.
    bool cubic_ = false;
    SegmentCubic opacity_cubic_, color_cubic_;
    double cubic_ta_ = 0.0, cubic_length_ = 0.0;
    bool keep_crossings_ = false;
    std::vector<double> kept_crossings_;
    bool one_cell_path_ = true;
};

}  // namespace hexray
