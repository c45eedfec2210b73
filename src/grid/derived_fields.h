#pragma once
// Scalar fields derived from a PLOT3D Q solution (ρ, ρu, ρv, ρw, e), computed
// only when a scene or a command names them. The formulas are those of VTK's
// vtkMultiBlockPLOT3DReader (PLOT3D function numbers 100–212) where the two
// overlap, with its free-stream reference state ρ∞ = 1, c∞ = 1, so
// p∞ = ρ∞c∞²/γ = 1/γ; each formula is written beside its code in the .cpp
// and listed in README.md.

#include <string>
#include <string_view>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/flow_solution.h"

namespace hexray {

/// VTK's defaults: air's ratio of specific heats, and a gas constant of 1 for
/// the non-dimensional state PLOT3D solvers write.
struct GasConstants {
    double gamma = 1.4;
    double gas_constant = 1.0;
};

/// Every name derive_field accepts, in a stable order.
std::vector<std::string> derived_field_names();
bool is_derived_field(std::string_view name);

/// One float per node of `grid`, i fastest. Throws InputError for an unknown
/// name (listing the known ones), a solution whose size differs from the
/// grid's, or gas constants that make the formulas meaningless (γ ≤ 1, R ≤ 0).
std::vector<float> derive_field(std::string_view name, const CurvilinearGrid& grid, const FlowSolution& q,
                                const GasConstants& gas);

/// What a derived field's values say about the solution it came from.
struct DerivedFieldNotes {
    std::size_t valid_nodes = 0;
    std::size_t undefined_nodes = 0;  // valid nodes where the value is NaN or infinite
    std::string why_undefined;        // "the internal energy e/ρ − ½|V|² is ≤ 0 at 12 nodes", or empty
    std::vector<std::string> warnings;  // a constant field, non-physical values ("pressure ≤ 0 at ...")
};

/// Examines `values` = derive_field(name, grid, q, ...) over the grid's valid
/// nodes. A field undefined at every valid node is meaningless (the callers
/// refuse it); one that is constant, or a pressure, density or temperature
/// that is ≤ 0 somewhere, is worth a warning.
DerivedFieldNotes examine_derived_field(std::string_view name, const CurvilinearGrid& grid, const FlowSolution& q,
                                        const std::vector<float>& values);

}  // namespace hexray
