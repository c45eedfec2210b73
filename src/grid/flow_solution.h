#pragma once
// A PLOT3D Q solution for one block: the free-stream conditions of its header
// and the five conserved variables per node (ρ, ρu, ρv, ρw, e), i fastest —
// "Q" in NASA's PLOT3D manual, non-dimensional as the solver wrote them.

#include <vector>

#include "grid/rectilinear_grid.h"  // GridDims

namespace hexray {

struct FlowConditions {
    double mach = 0.0;      // free-stream Mach number
    double alpha = 0.0;     // angle of attack, degrees
    double reynolds = 0.0;  // Reynolds number
    double time = 0.0;
};

struct FlowSolution {
    GridDims dims;
    FlowConditions conditions;
    std::vector<float> density;     // ρ
    std::vector<float> momentum_x;  // ρu
    std::vector<float> momentum_y;  // ρv
    std::vector<float> momentum_z;  // ρw
    std::vector<float> energy;      // e, total energy per unit volume
};

}  // namespace hexray
