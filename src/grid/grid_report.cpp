#include "grid/grid_report.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace hexray {
namespace {

bool is_finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void add_edge(EdgeLengthStats& s, const glm::dvec3& a, const glm::dvec3& b) {
    // Coincident nodes are compared exactly: a collapsed edge is one whose
    // nodes are the same point, not one that is merely short.
    const double length = a == b ? 0.0 : glm::length(b - a);
    s.min = s.count == 0 ? length : std::min(s.min, length);
    s.max = s.count == 0 ? length : std::max(s.max, length);
    if (length == 0.0)
        ++s.zero_count;
    else
        s.min_nonzero = s.min_nonzero == 0.0 ? length : std::min(s.min_nonzero, length);
    ++s.count;
}

EdgeLengthStats merge(const std::array<EdgeLengthStats, 3>& parts) {
    EdgeLengthStats all;
    for (const EdgeLengthStats& s : parts) {
        if (s.count == 0) continue;
        all.min = all.count == 0 ? s.min : std::min(all.min, s.min);
        all.max = all.count == 0 ? s.max : std::max(all.max, s.max);
        if (s.min_nonzero > 0.0)
            all.min_nonzero =
                all.min_nonzero == 0.0 ? s.min_nonzero : std::min(all.min_nonzero, s.min_nonzero);
        all.zero_count += s.zero_count;
        all.count += s.count;
    }
    return all;
}

std::string available_fields(const CurvilinearGrid& grid, bool has_solution) {
    std::string list;
    for (const NamedField& f : grid.fields()) list += (list.empty() ? "" : ", ") + f.name;
    if (has_solution)
        for (const std::string& name : derived_field_names()) list += (list.empty() ? "" : ", ") + name;
    return list.empty() ? "none: give a solution file to derive fields from" : list;
}

std::vector<float> field_values(const std::string& name, const CurvilinearGrid& grid,
                                const FlowSolution* solution, const GasConstants& gas) {
    if (grid.has_field(name)) return grid.field(name).values;
    if (solution && is_derived_field(name)) return derive_field(name, grid, *solution, gas);
    if (!solution && is_derived_field(name))
        throw InputError("field '" + name + "' is derived from a solution, and no solution file was given");
    throw InputError("unknown field '" + name + "' (expected one of: " + available_fields(grid, solution) +
                     ")");
}

}  // namespace

EdgeLengthStats edge_lengths_along(const CurvilinearGrid& grid, int axis) {
    const GridDims d = grid.dims();
    const std::size_t di = axis == 0, dj = axis == 1, dk = axis == 2;
    EdgeLengthStats s;
    for (std::size_t k = 0; k + dk < d.nz; ++k)
        for (std::size_t j = 0; j + dj < d.ny; ++j)
            for (std::size_t i = 0; i + di < d.nx; ++i) {
                const glm::dvec3& a = grid.point(i, j, k);
                const glm::dvec3& b = grid.point(i + di, j + dj, k + dk);
                if (is_finite(a) && is_finite(b)) add_edge(s, a, b);
            }
    return s;
}

FieldRange field_range(std::string name, const CurvilinearGrid& grid, const std::vector<float>& values) {
    FieldRange r{std::move(name), 0.0, 0.0, 0};
    for (std::size_t n = 0; n < values.size() && n < grid.node_count(); ++n) {
        const double v = values[n];
        if (!grid.is_valid(n) || !std::isfinite(v)) continue;
        r.min = r.count == 0 ? v : std::min(r.min, v);
        r.max = r.count == 0 ? v : std::max(r.max, v);
        ++r.count;
    }
    return r;
}

BlockReport make_block_report(const CurvilinearGrid& grid, const FlowSolution* solution,
                              std::span<const std::string> fields, const GasConstants& gas) {
    BlockReport report;
    report.dims = grid.dims();
    report.bounds_min = grid.bounds_min();
    report.bounds_max = grid.bounds_max();
    for (int axis = 0; axis < 3; ++axis)
        report.edges_by_axis[static_cast<std::size_t>(axis)] = edge_lengths_along(grid, axis);
    report.edges = merge(report.edges_by_axis);
    report.blanked_nodes = grid.blanked_node_count();
    report.fringe_nodes = static_cast<std::size_t>(
        std::count_if(grid.iblank().begin(), grid.iblank().end(), [](std::int32_t b) { return b < 0; }));
    if (solution) report.conditions = solution->conditions;
    report.non_finite_nodes = grid.non_finite_node_count();
    // Fields first: a misspelt name fails before the cells are classified.
    for (const std::string& name : fields)
        report.fields.push_back(field_range(name, grid, field_values(name, grid, solution, gas)));
    report.cells = classify_cells(grid);
    return report;
}

EdgeLengthStats edge_lengths_along(const RectilinearGrid& grid, int axis) {
    const GridDims d = grid.dims();
    const std::vector<double>& planes = grid.planes(axis);
    const std::size_t per_gap = d.nx * d.ny * d.nz / planes.size();  // edges between two neighbouring planes
    EdgeLengthStats s;
    for (std::size_t n = 0; n + 1 < planes.size(); ++n) {
        const double gap = planes[n + 1] - planes[n];  // > 0: planes strictly increase
        s.min = s.count == 0 ? gap : std::min(s.min, gap);
        s.max = s.count == 0 ? gap : std::max(s.max, gap);
        s.min_nonzero = s.min;
        s.count += per_gap;
    }
    return s;
}

FieldRange field_range(const RectilinearGrid& grid, const NamedField& field) {
    FieldRange r{field.name, 0.0, 0.0, 0};
    for (std::size_t n = 0; n < field.values.size(); ++n) {
        const double v = field.values[n];
        if (!grid.is_valid(n) || !std::isfinite(v)) continue;
        r.min = r.count == 0 ? v : std::min(r.min, v);
        r.max = r.count == 0 ? v : std::max(r.max, v);
        ++r.count;
    }
    return r;
}

RectilinearReport make_rectilinear_report(const RectilinearGrid& grid, std::span<const std::string> fields) {
    RectilinearReport report;
    report.dims = grid.dims();
    report.samples = grid.node_count();
    for (std::uint8_t v : grid.validity()) report.empty_nodes += v == 0;
    report.bounds_min = grid.bounds_min();
    report.bounds_max = grid.bounds_max();
    for (int axis = 0; axis < 3; ++axis)
        report.edges_by_axis[static_cast<std::size_t>(axis)] = edge_lengths_along(grid, axis);
    report.edges = merge(report.edges_by_axis);
    if (fields.empty())
        for (const NamedField& f : grid.fields()) report.fields.push_back(field_range(grid, f));
    for (const std::string& name : fields) report.fields.push_back(field_range(grid, grid.field(name)));
    return report;
}

}  // namespace hexray
