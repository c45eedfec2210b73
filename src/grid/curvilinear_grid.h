#pragma once
// One block of a curvilinear (structured, warped hexahedral) grid, as data:
// node positions in physical space on an i × j × k lattice (i fastest), a
// float per node for each named field, PLOT3D's iblank per node, and a
// validity mask. A node is invalid where iblank is 0 (PLOT3D: blanked;
// negative values mark fringe points, which stay visible, as in VTK) or its
// coordinates are not finite; cells touching an invalid node are neither
// rendered nor sampled.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "grid/rectilinear_grid.h"  // GridDims, NamedField

namespace hexray {

class CurvilinearGrid {
public:
    /// Throws std::invalid_argument when a dimension is 0 or the point count
    /// is not nx·ny·nz.
    CurvilinearGrid(GridDims dims, std::vector<glm::dvec3> points);

    GridDims dims() const { return dims_; }
    std::size_t node_count() const { return points_.size(); }
    std::size_t cell_count() const;
    std::size_t node_index(std::size_t i, std::size_t j, std::size_t k) const {
        return i + dims_.nx * (j + dims_.ny * k);
    }
    const glm::dvec3& point(std::size_t node) const { return points_[node]; }
    const glm::dvec3& point(std::size_t i, std::size_t j, std::size_t k) const { return points_[node_index(i, j, k)]; }
    const std::vector<glm::dvec3>& points() const { return points_; }
    /// Bounds of the finite points.
    glm::dvec3 bounds_min() const { return bounds_min_; }
    glm::dvec3 bounds_max() const { return bounds_max_; }

    /// PLOT3D iblank per node; empty when the file had none (all 1).
    const std::vector<std::int32_t>& iblank() const { return iblank_; }
    /// Sets iblank (size node_count()) and marks iblank == 0 nodes invalid.
    void set_iblank(std::vector<std::int32_t> iblank);
    std::size_t blanked_node_count() const;

    bool is_valid(std::size_t node) const { return valid_[node] != 0; }
    const std::vector<std::uint8_t>& validity() const { return valid_; }
    void set_valid(std::size_t node, bool valid) { valid_[node] = valid ? 1 : 0; }
    /// Nodes whose coordinates are NaN or infinite.
    std::size_t non_finite_node_count() const { return non_finite_; }

    /// Fields, as for RectilinearGrid: one float per node, i fastest.
    NamedField& add_field(std::string name, std::vector<float> values);
    bool has_field(std::string_view name) const;
    /// Throws InputError naming the missing field and the fields there are.
    const NamedField& field(std::string_view name) const;
    const std::vector<NamedField>& fields() const { return fields_; }

private:
    GridDims dims_;
    std::vector<glm::dvec3> points_;
    std::vector<std::int32_t> iblank_;
    std::vector<std::uint8_t> valid_;
    std::vector<NamedField> fields_;
    glm::dvec3 bounds_min_{0.0}, bounds_max_{0.0};
    std::size_t non_finite_ = 0;
};

/// Cell (i, j, k) spans nodes (i..i+1, j..j+1, k..k+1); corner c has offsets
/// (c & 1, c >> 1 & 1, c >> 2 & 1), as in grid/interpolation.h.
struct CellIndex {
    std::size_t i = 0, j = 0, k = 0;
};

}  // namespace hexray
