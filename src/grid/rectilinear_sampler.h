#pragma once
// Point location and interpolation in a RectilinearGrid, in grid coordinates.
// A point in a cell that touches an empty node has no value: the cell is
// transparent, never blended with a flag value (M §4.6).

#include <optional>
#include <vector>

#include "grid/interpolation.h"
#include "grid/rectilinear_grid.h"

namespace hexray {

struct CellLocation {
    std::size_t i = 0, j = 0, k = 0;  // the cell's lowest node
    glm::dvec3 local{0.0};            // position inside the cell, [0, 1]³
};

class RectilinearSampler {
public:
    /// `grid` must outlive the sampler.
    explicit RectilinearSampler(const RectilinearGrid& grid);

    /// The cell holding p (clamped onto the grid's bounds); for a single-plane
    /// axis the cell has zero extent there and local coordinate 0.
    CellLocation locate(const glm::dvec3& p) const;

    /// True when all 8 corners of the cell are valid nodes.
    bool cell_is_valid(const CellLocation& cell) const;

    /// The field's value at p, or nullopt where the cell touches an empty node.
    std::optional<double> value(const NamedField& field, const glm::dvec3& p, Interpolation method) const;

    const RectilinearGrid& grid() const { return *grid_; }

private:
    std::size_t corner_node(const CellLocation& c, int corner) const;

    const RectilinearGrid* grid_;
    std::array<bool, 3> uniform_{};
    glm::dvec3 origin_{0.0}, inverse_spacing_{0.0};
    std::vector<std::uint8_t> cell_valid_;  // per cell; empty when every node is valid
};

}  // namespace hexray
