#pragma once
// The rectilinear grid a curvilinear one is resampled onto: a box and a node
// count per axis, planes at constant spacing (M §4.4's "constant plane
// spacing"): the first plane on the box's lower face, plane n at
// min + n·(max − min)/(N − 1), so the last lies on the upper face up to one
// rounding. This is exactly vtkResampleToImage's origin and spacing, so the
// two can be compared node by node; so is the default box, the grid's
// bounds nudged inwards as VTK 9 nudges them (sampled_bounds_box).

#include <vector>

#include <glm/glm.hpp>

#include "grid/rectilinear_grid.h"

namespace hexray {

struct OutputBox {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    GridDims dims;

    /// (max − min)/(N − 1) per axis; 0 for an axis of one plane (VTK's choice).
    glm::dvec3 spacing() const;
    /// The plane positions along `axis` (0 = x, 1 = y, 2 = z).
    std::vector<double> planes(int axis) const;
    /// Node (i, j, k)'s position: min + (i, j, k)·spacing, as the planes.
    glm::dvec3 node(std::size_t i, std::size_t j, std::size_t k) const;
    std::size_t node_count() const { return dims.nx * dims.ny * dims.nz; }
};

/// The box, checked: every axis with more than one plane must have
/// min < max, all finite; throws InputError naming `what` (the option or
/// the grid the box came from) otherwise.
OutputBox make_output_box(const glm::dvec3& min, const glm::dvec3& max, GridDims dims, const std::string& what);

/// The default box over bounds [min, max]: scaled about its centre by
/// 1 − 10⁻⁶, so each face moves in by 5·10⁻⁷ of the extent — what
/// vtkResampleToImage (VTK 9) does with UseInputBounds "to avoid
/// accidentally sampling outside the dataset due to floating point
/// roundoff": nodes meant for a face of the grid land inside it, not a
/// rounding outside. Checked as make_output_box.
OutputBox sampled_bounds_box(const glm::dvec3& min, const glm::dvec3& max, GridDims dims, const std::string& what);

/// R's Interpolate-1 and -2: the grid's own node counts times `scale`,
/// rounded to the nearest integer (at least 1): 40×32×32 at scale 1, 80×64×64
/// at scale 2 for the blunt fin. Throws InputError for scale ≤ 0 or a count
/// above 2³¹.
GridDims scaled_dims(GridDims grid_dims, double scale);

}  // namespace hexray
