#pragma once
// One block's data, read from a PLOT3D record stream into the grid/ types:
// XYZ (+ iblank) into a CurvilinearGrid, Q into a FlowSolution, a function
// file's arrays as floats. Binary and ASCII files share these.

#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/flow_solution.h"
#include "io/plot3d/plot3d_layout.h"
#include "io/plot3d/value_reader.h"

namespace hexray::plot3d {

CurvilinearGrid read_grid_block(ValueReader& in, const BlockHeader& block, bool iblank);
FlowSolution read_solution_block(ValueReader& in, const BlockHeader& block);
/// [variable][node].
std::vector<std::vector<float>> read_function_block(ValueReader& in, const BlockHeader& block);

}  // namespace hexray::plot3d
