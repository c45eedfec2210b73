#pragma once
// A rectilinear grid as data: nodes on the tensor product of three increasing
// lists of plane positions, one float per node for each named field, and a
// validity mask. Empty nodes (M §4.6) are data, not a flag value hidden in a
// field: every cell touching an invalid node is transparent to the renderer.

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexray {

/// Number of nodes along x, y and z; each at least 1.
struct GridDims {
    std::size_t nx = 1;
    std::size_t ny = 1;
    std::size_t nz = 1;

    bool operator==(const GridDims&) const = default;
};

/// One scalar per node, x fastest, then y, then z.
struct NamedField {
    std::string name;
    std::vector<float> values;
};

class RectilinearGrid {
public:
    /// Planes along x, y and z. Throws std::invalid_argument unless every list
    /// is non-empty, finite and strictly increasing, and the node count fits.
    RectilinearGrid(std::vector<double> x_planes, std::vector<double> y_planes, std::vector<double> z_planes);

    /// Evenly spaced planes: node (i,j,k) sits at origin + (i,j,k) * spacing.
    /// Throws std::invalid_argument for a zero dimension or a spacing <= 0.
    static RectilinearGrid uniform(GridDims dims, glm::dvec3 origin, glm::dvec3 spacing);

    /// Why `planes` cannot be one axis of a grid, or nullopt when it can. Readers
    /// call this first so they can report the problem at its place in a file.
    static std::optional<std::string> planes_problem(const std::vector<double>& planes);

    GridDims dims() const { return dims_; }
    std::size_t node_count() const { return dims_.nx * dims_.ny * dims_.nz; }
    /// Linear index of node (i,j,k): x fastest.
    std::size_t node_index(std::size_t i, std::size_t j, std::size_t k) const {
        return i + dims_.nx * (j + dims_.ny * k);
    }

    /// Plane positions along `axis` (0 = x, 1 = y, 2 = z).
    const std::vector<double>& planes(int axis) const;
    glm::dvec3 node_position(std::size_t i, std::size_t j, std::size_t k) const;
    glm::dvec3 bounds_min() const;
    glm::dvec3 bounds_max() const;

    /// True when every axis is evenly spaced to within a relative 1e-9 of its
    /// step (a single-plane axis counts as evenly spaced).
    bool is_uniform() const;
    /// Step between neighbouring planes per axis; 1 for a single-plane axis.
    /// Throws std::logic_error when the grid is not uniform.
    glm::dvec3 uniform_spacing() const;

    /// Adds a field; its values must number node_count(). Throws
    /// std::invalid_argument for a wrong size, an empty or repeated name.
    NamedField& add_field(std::string name, std::vector<float> values);
    /// Adds a field of zeros.
    NamedField& add_field(std::string name);
    bool has_field(std::string_view name) const;
    /// Throws InputError naming the missing field and the fields there are.
    const NamedField& field(std::string_view name) const;
    NamedField& field(std::string_view name);
    const std::vector<NamedField>& fields() const { return fields_; }
    std::vector<std::string> field_names() const;

    /// One byte per node, x fastest: 1 = valid, 0 = empty. All valid at first.
    const std::vector<std::uint8_t>& validity() const { return valid_; }
    bool is_valid(std::size_t node) const { return valid_[node] != 0; }
    void set_valid(std::size_t node, bool valid) { valid_[node] = valid ? 1 : 0; }
    /// Replaces the whole mask; throws std::invalid_argument for a wrong size.
    void set_validity(std::vector<std::uint8_t> mask);
    bool all_valid() const;

private:
    std::array<std::vector<double>, 3> planes_;
    GridDims dims_;
    std::vector<NamedField> fields_;
    std::vector<std::uint8_t> valid_;
};

}  // namespace hexray
