#include "io/curvilinear_input.h"

#include "core/error.h"
#include "io/structured_grid_file.h"

namespace hexray {
namespace {

bool is_vtk_structured(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    return ext == ".vts" || ext == ".vtk";
}

std::string known_fields(const CurvilinearInput& input) {
    std::string list;
    if (!input.blocks.empty())
        for (const NamedField& f : input.blocks.front().fields()) list += (list.empty() ? "" : ", ") + f.name;
    if (!input.solutions.empty())
        for (const std::string& d : derived_field_names()) list += (list.empty() ? "" : ", ") + d;
    return list.empty() ? "none: give a solution file to derive fields from" : list;
}

}  // namespace

CurvilinearInput read_curvilinear_input(const std::filesystem::path& grid,
                                        const std::optional<std::filesystem::path>& solution,
                                        const Plot3dOverrides& overrides) {
    if (is_vtk_structured(grid)) {
        if (solution)
            throw InputError(SourceLocation(*solution), "a VTK structured grid holds its fields itself",
                             "no solution file with a .vts or .vtk grid");
        return {read_structured_grid(grid), {}};
    }
    CurvilinearInput input{read_plot3d_grid(grid, overrides).blocks, {}};
    if (solution) {
        std::vector<GridDims> dims;
        for (const CurvilinearGrid& b : input.blocks) dims.push_back(b.dims());
        input.solutions = read_plot3d_solution(*solution, dims, overrides).blocks;
        if (input.solutions.size() != input.blocks.size())
            throw InputError(SourceLocation(*solution), "has " + std::to_string(input.solutions.size()) +
                                                            " blocks, the grid " +
                                                            std::to_string(input.blocks.size()));
    }
    return input;
}

void provide_field(CurvilinearInput& input, const std::string& name, const GasConstants& gas,
                   const std::filesystem::path& grid_file) {
    for (std::size_t b = 0; b < input.blocks.size(); ++b) {
        CurvilinearGrid& grid = input.blocks[b];
        if (grid.has_field(name)) continue;
        if (!is_derived_field(name))
            throw InputError(SourceLocation(grid_file), "has no field '" + name + "'",
                             "one of: " + known_fields(input));
        if (input.solutions.empty())
            throw InputError(SourceLocation(grid_file), "field '" + name + "' is derived from a flow solution",
                             "a solution (Q) file after the grid");
        grid.add_field(name, derive_field(name, grid, input.solutions[b], gas));
    }
}

}  // namespace hexray
