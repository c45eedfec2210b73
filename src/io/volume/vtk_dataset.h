#pragma once
// A VTK dataset as its reader found it, before it becomes a grid: the
// rectilinear kinds (STRUCTURED_POINTS, RECTILINEAR_GRID, ImageData,
// RectilinearGrid) give plane positions, STRUCTURED_GRID / StructuredGrid
// gives one point per node. The legacy and XML readers fill it, and the
// rectilinear volume and curvilinear grid readers each take their kind.

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "core/error.h"
#include "grid/rectilinear_grid.h"    // GridDims
#include "io/volume/volume_arrays.h"  // VolumeArray

namespace hexray {

struct VtkDataset {
    bool structured_grid = false;
    GridDims dims;
    std::array<std::vector<double>, 3> planes;  // rectilinear kinds
    std::vector<glm::dvec3> points;             // structured grids, i fastest
    std::vector<VolumeArray> arrays;            // point-data scalars, one value per node
    SourceLocation where;                       // for messages about the dataset as a whole
};

}  // namespace hexray
