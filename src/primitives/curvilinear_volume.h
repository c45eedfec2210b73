#pragma once
// A curvilinear volume (R §3.3): every hexahedral cell is bounded by 12
// triangles (grid/hex_cell.h), so rays enter and leave cells through the same
// watertight triangle tests meshes use. Two strategies fill the intersection
// list with the same entry/exit pairs, one per cell a ray crosses:
//
//  - scanline: R's — every cell is an element with its own screen
//    footprint; the frame's scanline and active lists hand a ray the cells
//    whose footprint covers its pixel, and each is intersected;
//  - walk: the grid's boundary faces are the elements; from each boundary
//    face a ray enters through, it walks from cell to cell through the shared
//    faces (Garrity 1990) until it leaves the grid, then takes the next
//    boundary entry, so rays that leave and re-enter a non-convex grid are
//    followed. A ray that starts inside the grid (a camera inside it) starts
//    in the cell holding its origin: the cells across the eye plane (for a
//    perspective camera, around the eye) are elements too, found once a
//    frame in prepare, and a ray starts in the one it crosses an odd number
//    of times — the scanline strategy's rule, so both find the same spans.
//
// Cells touching an invalid node (iblank 0, non-finite coordinates) or a
// NaN or infinite value of the field or colour field are holes: never
// rendered, never sampled. Values and gradients come from the grid's
// sampler (grid/curvilinear_sampler.h), in the cell the ray is in.

#include <memory>

#include "grid/curvilinear_grid.h"
#include "grid/curvilinear_sampler.h"
#include "grid/interpolation.h"
#include "primitives/ray_triangle.h"
#include "primitives/volume_primitive.h"

namespace hexray {

enum class CellStrategy { scanline, walk };

struct CurvilinearVolumeSettings {
    std::string field;
    std::string color_field;  // empty: colour from `field`
    Interpolation interpolation = Interpolation::isoparametric;
    CellStrategy strategy = CellStrategy::walk;
    double step = 0.0;        // world units, shared by the whole ray; 0: each cell's own (cell_step)
};

class CurvilinearVolume final : public BatchedVolume<CurvilinearVolume> {
public:
    CurvilinearVolume(std::shared_ptr<const CurvilinearGrid> grid, const CurvilinearVolumeSettings& settings,
                      VolumeStyle style);

    std::string_view kind() const override { return "curvilinear_volume"; }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override;
    void intersect(const Ray& ray, std::span<const ElementId> candidates, std::uint32_t self,
                   IntersectionList& list) const override;
    /// The object's `step` when one was given; else 0: each cell is sampled
    /// at its own step instead (cell_step), since no single world step
    /// serves a grid whose edges run from 0.0007 to 3.3 (the blunt fin's).
    double preferred_step() const override { return step_; }
    /// The valid nodes' box (blanked and non-finite nodes left out).
    Bounds world_bounds() const override;
    /// A cell's own sample step: half the mean length of its 12 edges.
    double cell_step(std::uint32_t cell) const { return cell_step_[cell]; }

    const CurvilinearGrid& grid() const { return *grid_; }
    const InterpolationCounters& counters() const { return sampler_.interpolation_counters(); }
    /// Cells with 8 valid corners (not blanked, finite coordinates) whose
    /// field and colour field values are finite: the cells that are drawn.
    std::size_t usable_cell_count() const;
    /// The bytes of per-cell tables a volume holds (validity, open faces,
    /// zero-area triangles, cell steps and first nodes, two boundary faces a
    /// cell, more than any grid without many holes has, and the sampler's,
    /// both lazy trilinear fits included), for estimating memory before a
    /// grid is loaded.
    static std::size_t table_bytes_per_cell();

    std::optional<double> value_at(const glm::dvec3& world, std::uint32_t element, FieldRole role,
                                   VolumeRayState* state) const override;
    /// The interpolant's own gradient (isoparametric, physical trilinear);
    /// central differences for nearest and inverse distance.
    glm::dvec3 gradient_at(const glm::dvec3& world, std::uint32_t element) const override;
    bool spans_are_cells() const override { return true; }
    /// Physical trilinear: the fit along the ray, exact. Isoparametric: the
    /// local coordinates at the stretch's ends (Newton, from the ray's hint),
    /// the interpolant along the chord between them — exact where the cell
    /// is affine along the stretch — accepted where one Newton step at the
    /// chord's middle would move the value by at most `tolerance`.
    bool cubics_along(const Ray& ray, std::uint32_t element, double ta, double tb, double tolerance,
                      VolumeRayState& state, SegmentCubic& opacity, SegmentCubic& color) const override;

private:
    struct CellHit {
        double t;
        int triangle;  // 0..11 in the cell, two per face
        int sign;      // the perturbed edge functions' common sign: the side the ray crosses from
    };
    struct BoundaryFace {
        std::uint32_t cell;
        std::uint8_t face;     // 0..5, kHexFaceCorners order
        std::uint8_t outward;  // bit h: triangle 2·face + h, corners ascending, winds out of the grid
    };
    /// The cell a walking ray is in: its first node and its corners moved
    /// into the ray's frame (4 of them carried over from the previous cell).
    struct WalkedCell {
        std::uint32_t id;
        std::size_t first_node;  // corner 0's node; corner c's is first_node + cells().corner_offset(c)
        std::array<ProjectedVertex, 8> corners;
    };
    struct ExitHit {
        double t;
        int triangle;
    };

    /// The grid's cells as the sampler keeps them: usable cells (8 valid
    /// corners, finite values), ids, strides and first nodes, one table for
    /// traversal and sampling alike.
    const BlockCells& cells() const { return *cells_; }
    CellIndex cell_index(std::uint32_t cell) const { return cells().cell_index(cell); }
    /// Corner 0's node; corner c's is that plus cells().corner_offset(c).
    std::size_t first_node(std::uint32_t cell) const { return cells().first_node(cell); }
    std::array<std::size_t, 8> corner_nodes(std::uint32_t cell) const;
    std::uint32_t cell_id(const CellIndex& c) const { return cells().cell_id(c); }
    std::optional<std::uint32_t> neighbour(std::uint32_t cell, int face) const;
    bool cell_usable(std::uint32_t cell) const { return cells().usable(cell); }
    /// The ray's hits with the cell's non-degenerate triangles, by depth;
    /// only face `only_face`'s when it is 0..5.
    void hit_cell(const RayTriangleFrame& frame, std::uint32_t cell, std::vector<CellHit>& hits,
                  int only_face = -1) const;
    void add_span(double t_entry, double t_exit, std::uint32_t self, std::uint32_t cell, IntersectionList& list) const;
    void intersect_cells(const Ray& ray, std::span<const ElementId> cells, std::uint32_t self,
                         IntersectionList& list) const;
    /// Whether `hit` on boundary face `face` takes the ray into the grid.
    static bool enters(const BoundaryFace& face, const CellHit& hit);
    void walk_from_boundary(const Ray& ray, std::span<const ElementId> faces, std::uint32_t self,
                            IntersectionList& list) const;
    WalkedCell walked_cell(const RayTriangleFrame& frame, std::uint32_t cell) const;
    /// The first hit at or past `t_entry` other than the entry triangle.
    std::optional<ExitHit> find_exit(const RayTriangleFrame& frame, const WalkedCell& cell, int entry_triangle,
                                     double t_entry) const;
    /// Whether the ray crosses `a` before `b` (find_exit); triangle −1 is the ray's start.
    static bool crossed_before(const WalkedCell& cell, const ExitHit& a, const ExitHit& b);
    void step_across(const RayTriangleFrame& frame, int face, WalkedCell& cell) const;
    double walk_cells(const RayTriangleFrame& frame, WalkedCell cell, int entry_triangle, double t_entry,
                      std::uint32_t self, IntersectionList& list) const;
    void find_boundary_faces();
    void find_start_cells(const Camera& camera, const std::vector<FootprintPoint>& points);
    /// The cell of `starts` that holds the ray's origin, if any.
    std::optional<std::uint32_t> start_cell(const RayTriangleFrame& frame, std::span<const ElementId> starts) const;

    /// What isoparametric cubics need of a cell: its map and both fields'
    /// monomials, kept per thread for the last cell asked about.
    struct ChordCell {
        std::uint64_t volume = 0;  // serial_; 0: none yet
        std::uint32_t cell = 0;
        TrilinearMap map;
        std::array<TrilinearMonomials, 2> fields;
    };
    const ChordCell& chord_cell(std::uint32_t cell) const;
    bool isoparametric_cubics(const Ray& ray, std::uint32_t element, double ta, double tb, double tolerance,
                              VolumeRayState& state, SegmentCubic& opacity, SegmentCubic& color) const;

    std::shared_ptr<const CurvilinearGrid> grid_;
    std::uint64_t serial_;                      // this volume among all made, for the per-thread ChordCell
    CurvilinearSampler sampler_;                // the grid's one block: usable cells, values, gradients
    const BlockCells* cells_;                   // sampler_'s one block (stable: the sampler holds it by pointer)
    std::array<const NamedField*, 2> fields_;   // the opacity field and the colour field (the same where none)
    CellStrategy strategy_;
    double step_;
    std::vector<std::uint8_t> open_faces_;      // per cell: bit f set where the neighbour across face f is usable
    std::vector<std::uint16_t> zero_area_;      // per cell: bit per triangle of exactly zero area
    std::vector<float> cell_step_;              // per cell; empty when `step` was given
    std::vector<BoundaryFace> boundary_faces_;  // walk: the elements
    std::vector<std::uint32_t> start_cells_;    // walk: elements after the faces, this frame's (prepare)
};

}  // namespace hexray
