#include "io/plot3d/block_assembly.h"

namespace hexray::plot3d {

CurvilinearGrid read_grid_block(ValueReader& in, const BlockHeader& block, bool iblank) {
    const auto records = block_records(FileKind::Grid, block, iblank);
    in.open_record(records[0]);
    const std::uint64_t n = block.nodes;
    // One coordinate at a time, each freed before the next is read, so the
    // next reuses its memory: fresh pages cost more than the decoding.
    std::vector<glm::dvec3> points;
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double> c = in.read_reals(n);
        if (axis == 0) points.resize(c.size());
        for (std::size_t i = 0; i < points.size(); ++i) points[i][axis] = c[i];
    }
    CurvilinearGrid grid(block.dims, std::move(points));
    // In the same record as the coordinates, as PLOT3D writes it.
    if (iblank) grid.set_iblank(in.read_ints(n));
    in.close_record();
    return grid;
}

FlowSolution read_solution_block(ValueReader& in, const BlockHeader& block) {
    const auto records = block_records(FileKind::Solution, block, false);
    FlowSolution solution;
    solution.dims = block.dims;
    in.open_record(records[0]);
    const std::vector<double> header = in.read_reals(4);
    in.close_record();
    solution.conditions = {header[0], header[1], header[2], header[3]};
    in.open_record(records[1]);
    solution.density = in.read_floats(block.nodes);
    solution.momentum_x = in.read_floats(block.nodes);
    solution.momentum_y = in.read_floats(block.nodes);
    solution.momentum_z = in.read_floats(block.nodes);
    solution.energy = in.read_floats(block.nodes);
    in.close_record();
    return solution;
}

std::vector<std::vector<float>> read_function_block(ValueReader& in, const BlockHeader& block) {
    const auto records = block_records(FileKind::Function, block, false);
    in.open_record(records[0]);
    std::vector<std::vector<float>> variables;
    variables.reserve(std::size_t(block.variables));
    for (std::uint64_t v = 0; v < block.variables; ++v) variables.push_back(in.read_floats(block.nodes));
    in.close_record();
    return variables;
}

}  // namespace hexray::plot3d
