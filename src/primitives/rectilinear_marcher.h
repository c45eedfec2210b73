#pragma once
// The sampled integration (composite/ray_integrator.h) of a uniform
// rectilinear volume alone on a ray, in few instructions a sample — the
// rectilinear fast path of issue 13, after VTK's fixed-point ray caster:
//  - the ray is stepped in the grid's index space, in float (IndexRay);
//  - the step-corrected opacity and the colour are one table lookup
//    (composite/step_transfer_table.h), tabulated once per step length;
//  - gradients are interpolated from per-node central differences
//    (grid/node_gradients.h), not six extra interpolations per sample; a lit
//    sample's value and gradient come from one four-wide interpolation of
//    nodes that hold both (value, world gradient), 16 bytes a node;
//  - blocks of cells whose value range maps to zero tabulated opacity and
//    holds no isosurface level (grid/value_range_blocks.h, classified once
//    per step length against the table) are jumped over, together with
//    every hidden block around them (grid/empty_block_radii.h).
// The rule is the integrator's: the same positions and cut lengths, lighting
// (Phong, directional and ambient lights), isosurface crossings between
// consecutive samples refined on the field, surfaces in front of the sample's
// medium. Nothing here allocates per ray.
//
// It pre-integrates too (composite_preintegrated): the generic
// pre-integration's breakpoints (the stretch's ends and the positions
// inside it), each step between two positions taken as linear between the
// values at its ends and looked up in a pre-integration table over (front,
// back) value (composite/preintegration_table.h), lit by the mean of the two
// ends' node gradients; the two steps cut short at the stretch's ends take
// the table's step between their values with the opacity corrected for their
// length, and a step an isosurface cuts is integrated exactly
// (composite/segment_integral.h).
// Unlike the generic path it does not subdivide a step where the field is
// not linear along it (a trilinear field is cubic along a ray): at half a
// cell a step the two differ by the field's curvature over the step.

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <tbb/collaborative_call_once.h>

#include "composite/preintegration_table.h"
#include "composite/shading_ray.h"
#include "composite/step_transfer_table.h"
#include "composite/volume_source.h"
#include "core/transform.h"
#include "grid/value_range_blocks.h"

namespace hexray {

/// A ray in a uniform grid's index space (node (i, j, k) at (i, j, k)):
/// sample j of a stretch at u0 + j·du, a product rather than a running sum,
/// so the position's error stays at float rounding however many steps.
struct IndexRay {
    glm::vec3 u0{0.0f}, du{0.0f};
    glm::vec3 at(int j) const { return u0 + static_cast<float>(j) * du; }
};

/// For tests and diagnostics: samples interpolated and samples jumped over.
struct MarchCounts {
    std::atomic<std::uint64_t> interpolated{0}, skipped{0};
};

class RectilinearMarcher {
public:
    /// True when the marcher can stand in for the general sampler: a uniform
    /// grid of at least two planes per axis, every node valid.
    static bool supports(const RectilinearGrid& grid);

    /// Blocks of this many cells a side are skipped whole: finer than the
    /// general sampler's, since a jump costs little more than a few samples
    /// here. Not finer: a jump's position depends on the one before (a chain
    /// of latencies the processor cannot overlap), so at 2 cells a side the
    /// extra jumps cost more time than the samples they save (ironProt's
    /// frame about 25% slower, though it ran 8% fewer instructions).
    static constexpr std::size_t kCellsPerBlock = 4;

    /// The grid, field and style must outlive the marcher. Builds the node
    /// gradients where `style` lights samples or draws isosurfaces, and the
    /// blocks' value ranges where `skip_empty_space`.
    RectilinearMarcher(const RectilinearGrid& grid, const NamedField& field, const Transform& placement,
                       const VolumeStyle& style, bool skip_empty_space);

    /// VolumeSource::composite_sampled's contract; nullopt for a point light.
    std::optional<bool> composite(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                                  PreviousSample& previous, Pixel& pixel, std::vector<double>* crossings) const;

    /// VolumeSource::composite_preintegrated's contract; nullopt for a point light.
    std::optional<bool> composite_preintegrated(const Ray& ray, const SampledStretch& stretch,
                                                std::span<const Light> lights, PreviousSample& previous, Pixel& pixel,
                                                std::vector<double>* crossings) const;

    /// The ray's sample positions t_first + j·dt in index space.
    IndexRay index_ray(const Ray& ray, double t_first, double dt) const;
    /// The exact trilinear value at index-space point u (clamped onto the grid).
    double value(const glm::dvec3& u) const;
    /// The interpolated node gradient at index-space point u, in world units.
    glm::dvec3 world_gradient(const glm::dvec3& u) const;

    /// Whether block b is jumped over for samples `step` apart.
    bool block_skipped(std::size_t b, double step) const { return tables_for(step).invisible[b] != 0; }
    /// Null without skipping.
    const ValueRangeBlocks* blocks() const { return blocks_ ? &*blocks_ : nullptr; }
    const StepTransferTable& table(double step) const { return tables_for(step).table; }
    /// Built on first use: only pre-integrated rays need it.
    const PreintegrationTable& preintegration_table(double step) const;
    void count_into(MarchCounts* counts) { counts_ = counts; }

private:
    struct StepTables {
        explicit StepTables(StepTransferTable t) : table(std::move(t)) {}
        StepTransferTable table;
        // Per block of `blocks_`: 0 where it shows, else its empty_block_radii
        // radius (grid/empty_block_radii.h): how far a ray may jump from it.
        std::vector<std::uint8_t> invisible;
        // Collaborative: rays waiting for the table help build it.
        mutable tbb::collaborative_once_flag preintegration_once;
        mutable std::unique_ptr<const PreintegrationTable> preintegration;
    };
    struct Accumulator;
    struct Cell;
    struct SampledRay;
    struct ShadeQueue;

    const StepTables& tables_for(double step) const;
    std::unique_ptr<const StepTables> build_tables(double step) const;
    using Lanes = float __attribute__((vector_size(16)));   // (x, y, z, 0) in one SIMD register
    using IntLanes = int __attribute__((vector_size(16)));  // the same, whole numbers
    [[gnu::always_inline]] inline Cell locate(const glm::vec3& u) const;
    [[gnu::always_inline]] inline Cell locate(const Lanes& u) const;
    [[gnu::always_inline]] inline std::size_t node_of(const Cell& c) const;
    [[gnu::always_inline]] inline glm::vec3 cell_gradient(const Cell& c) const;
    template <bool Lit, bool Surfaces>
    bool march_sampled(SampledRay& r, PreviousSample& mine, Accumulator& acc) const;
    glm::dvec3 index_at(const Ray& ray, double t) const;
    void index_blocks(const ValueRangeBlocks& blocks);
    void build_lit_nodes(const NamedField& field);
    bool near_level(double v) const;
    bool crosses_any(double a, double b) const;
    [[gnu::always_inline]] inline int block_exit(const Lanes& u, const Lanes& du, const Lanes& inverse_du,
                                                 const IntLanes& cell, int j, int radius) const;
    /// The ray's Phong where the volume is lit (nullopt where a light is
    /// neither ambient nor directional), else nullopt at no cost.
    std::optional<RayPhong> lit_phong(const Ray& ray, std::span<const Light> lights) const;
    /// The RayPhong a ray marches with, given its lit_phong: null where the
    /// lights are not supported.
    const RayPhong* lighting(const std::optional<RayPhong>& lit) const;
    void add_crossings(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                       const PreviousSample& previous, double t, double v, Accumulator& acc,
                       std::vector<double>* crossings) const;
    void add_surface(const Ray& ray, std::span<const Light> lights, double t, const Isosurface& iso, Accumulator& acc,
                     std::vector<double>* crossings) const;
    double joined_front_value(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                              const PreviousSample& previous, Accumulator& acc, std::vector<double>* crossings) const;
    void add_cut_step_of(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                         const RayPhong& light, const PreintegrationTable& table, double ta, double v0, double tb,
                         double v1, Accumulator& acc, std::vector<double>* crossings) const;
    void add_exact(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                   const RayPhong& light, double ta, double va, double tb, double vb, Accumulator& acc,
                   std::vector<double>* crossings) const;

    const RectilinearGrid* grid_;
    const float* values_;
    const VolumeStyle* style_;
    std::optional<ValueRangeBlocks> blocks_;
    int n_[3];
    // n − 1 (the last node's index) and n − 1.5 per axis, four lanes (the
    // last 0) as the marcher's SIMD registers take them.
    float top4_ __attribute__((vector_size(16))) = {0.0f, 0.0f, 0.0f, 0.0f};
    float cap4_ __attribute__((vector_size(16))) = {0.0f, 0.0f, 0.0f, 0.0f};
    double level_tolerance_ = 0.0;  // float values this near a level are taken again in double
    PreintegrationTable::Range value_range_{std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity()};  // the field's
    std::vector<std::uint32_t> block_part_[3];    // per cell: its block's index, this axis's part
    std::size_t stride_y_, stride_z_;
    // Per node (value, world gradient), when lighting or isosurfaces need
    // gradients: a lit sample's eight corners are eight 16-byte loads.
    std::vector<float> lit_nodes_;
    glm::dvec3 origin_, inverse_spacing_;
    Transform placement_;
    RayPhong unlit_;  // every unlit ray's
    MarchCounts* counts_ = nullptr;

    mutable std::mutex tables_mutex_;
    mutable std::vector<std::unique_ptr<const StepTables>> tables_;  // every step asked for
    mutable std::atomic<const StepTables*> latest_{nullptr};
};

}  // namespace hexray
