#pragma once
// R's Table 1 for one block of a curvilinear grid: its size, its extent, the
// spacing of its nodes, the health of its cells, and the range of each field
// asked for; and the same for a rectilinear grid (R's Interpolate-1 and -2
// columns), whose cells need no health check.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/cell_checks.h"
#include "grid/curvilinear_grid.h"
#include "grid/derived_fields.h"
#include "grid/flow_solution.h"

namespace hexray {

/// Lengths of the edges between adjacent nodes (along i, j or k) whose two
/// nodes are finite. With no such edge every length is 0.
struct EdgeLengthStats {
    double min = 0.0;
    double min_nonzero = 0.0;  // 0 when every edge has zero length
    double max = 0.0;
    std::size_t zero_count = 0;
    std::size_t count = 0;
};

/// A field's range over the valid nodes (not blanked, finite coordinates)
/// whose value is finite; `count` says how many there were.
struct FieldRange {
    std::string name;
    double min = 0.0, max = 0.0;
    std::size_t count = 0;
};

struct BlockReport {
    GridDims dims;
    glm::dvec3 bounds_min{0.0}, bounds_max{0.0};   // of the finite nodes
    EdgeLengthStats edges;                         // all three directions together
    std::array<EdgeLengthStats, 3> edges_by_axis;  // along i, j, k
    CellClassification cells;
    std::size_t blanked_nodes = 0;     // iblank 0
    std::size_t fringe_nodes = 0;      // iblank < 0: overset fringe (interpolated from another block), drawn
    std::optional<FlowConditions> conditions;  // the Q file's header, when a solution is given
    std::size_t non_finite_nodes = 0;  // NaN or infinite coordinates
    std::vector<FieldRange> fields;    // in the order asked
};

/// Edge-length statistics along one index direction (0 = i, 1 = j, 2 = k).
EdgeLengthStats edge_lengths_along(const CurvilinearGrid& grid, int axis);

/// Min and max of `values` over the grid's valid nodes.
FieldRange field_range(std::string name, const CurvilinearGrid& grid, const std::vector<float>& values);

/// The report for one block. Each name in `fields` is a field the grid holds
/// or, given a solution, one of derived_field_names(); anything else is an
/// InputError naming what there is.
BlockReport make_block_report(const CurvilinearGrid& grid, const FlowSolution* solution,
                              std::span<const std::string> fields, const GasConstants& gas = {});

/// A rectilinear grid's Table 1: resolution, number of samples, smallest and
/// greatest node distance (per axis and together), field ranges over the
/// valid nodes.
struct RectilinearReport {
    GridDims dims;
    std::size_t samples = 0;      // nx·ny·nz, R's "Number Samples"
    std::size_t empty_nodes = 0;  // validity 0 (M §4.6)
    glm::dvec3 bounds_min{0.0}, bounds_max{0.0};
    EdgeLengthStats edges;                         // all three axes together
    std::array<EdgeLengthStats, 3> edges_by_axis;  // along x, y, z
    std::vector<FieldRange> fields;                // in the order asked
};

/// Edge lengths along `axis` of a rectilinear grid: its plane gaps, each
/// counted once per edge.
EdgeLengthStats edge_lengths_along(const RectilinearGrid& grid, int axis);

/// Min and max of a field over the grid's valid nodes.
FieldRange field_range(const RectilinearGrid& grid, const NamedField& field);

/// The report, with the ranges of `fields` (every field when empty). An
/// unknown name is an InputError naming the fields there are.
RectilinearReport make_rectilinear_report(const RectilinearGrid& grid, std::span<const std::string> fields);

}  // namespace hexray
