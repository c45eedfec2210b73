#pragma once
// `hexray bench`'s row matrix: which representation of a curvilinear volume
// is rendered with which interpolation, integration and refinement. Not the
// full cross product: each representation with the methods that mean
// something for it (R §5 rendered each resampled volume with the method it
// was resampled by), and integration and adaptive refinement varied on one
// representative row of the direct and of the resampled kind rather than on
// every row.

#include <string>
#include <vector>

#include "composite/integration.h"
#include "grid/interpolation.h"
#include "primitives/curvilinear_volume.h"  // CellStrategy

namespace hexray {

enum class BenchRepresentation {
    direct,        // the curvilinear grid ray-cast cell by cell (R §3.2)
    interpolate1,  // resampled to R's Interpolate-1 (its own node counts), rendered rectilinear (R §4)
    interpolate2,  // Interpolate-2: twice the node counts a side, 8× the nodes
    splatted,      // M's Gaussian A-buffer onto Interpolate-2's planes, rendered rectilinear
    octree,        // R §6's octree (OctreeVolume): trilinear in its leaves; "isoparametric" is its
                   // sampling = "original" (the tree finds the cell, the grid gives the value)
};

struct BenchRow {
    std::string dataset;
    BenchRepresentation representation = BenchRepresentation::direct;
    CellStrategy strategy = CellStrategy::walk;  // direct only
    Interpolation method = Interpolation::isoparametric;
    Integration integration = kDefaultIntegration;
    bool adaptive = false;  // image-space adaptive refinement at [render]'s default tolerance
    bool adaptive_radius = false;  // splatted only: each point's radius from its own spacing (M §6)
    bool empty_boundary = false;   // octree only: leaves across the boundary left empty (R's as written)

    /// "direct-walk", "interpolate-1", ...
    std::string representation_name() const;
    /// A short unique label within a dataset, e.g. "direct-walk isoparametric pre".
    std::string label() const;
    /// `label` as a file name stem, with the dataset: "o_grid-direct-walk-isoparametric-pre".
    std::string file_stem() const;
};

std::string_view representation_name(BenchRepresentation representation);

/// The rows for one dataset, in report order.
std::vector<BenchRow> bench_rows_for(const std::string& dataset);

}  // namespace hexray
