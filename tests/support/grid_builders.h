#pragma once
// Curvilinear grids built node by node from a position function, and warped
// single cells, for the grid-layer tests (no renderer needed).

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "grid/curvilinear_grid.h"
#include "grid/hex_interpolation.h"

namespace hexray::test {

/// A unit cube's corners (corner = di + 2·dj + 4·dk), each moved by up to
/// `amount` in every coordinate: warped, non-planar faces, still valid.
inline CellCorners warped_cube(std::uint32_t seed, double amount) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-amount, amount);
    CellCorners c;
    for (int corner = 0; corner < 8; ++corner)
        c[corner] = glm::dvec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1) +
                    glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
    return c;
}

/// A grid of dims nodes, node (i, j, k) at position(i, j, k), carrying the
/// float field "value" = field(position).
template <class Position, class Field>
std::shared_ptr<CurvilinearGrid> grid_from(GridDims dims, Position&& position, Field&& field) {
    std::vector<glm::dvec3> points;
    for (std::size_t k = 0; k < dims.nz; ++k)
        for (std::size_t j = 0; j < dims.ny; ++j)
            for (std::size_t i = 0; i < dims.nx; ++i) points.push_back(position(i, j, k));
    auto grid = std::make_shared<CurvilinearGrid>(dims, std::move(points));
    std::vector<float> values;
    for (const auto& p : grid->points()) values.push_back(static_cast<float>(field(p)));
    grid->add_field("value", std::move(values));
    return grid;
}

/// Two unit cells stacked along k, the lower one pressed flat (its k = 1
/// nodes on its k = 0 ones, so its Jacobian vanishes everywhere), carrying
/// "value" = x + z: a cell only the exact containment test can place.
inline std::shared_ptr<CurvilinearGrid> flattened_cell_under_a_unit_cell() {
    return grid_from(
        GridDims{2, 2, 3},
        [](std::size_t i, std::size_t j, std::size_t k) {
            return glm::dvec3(static_cast<double>(i), static_cast<double>(j), k == 2 ? 1.0 : 0.0);
        },
        [](const glm::dvec3& p) { return p.x + p.z; });
}

/// The trilinear map of cell (i, j, k) at local l, from the grid's nodes: a
/// point that cell holds at exactly known local coordinates.
inline glm::dvec3 point_in_cell(const CurvilinearGrid& g, std::size_t i, std::size_t j, std::size_t k,
                                const glm::dvec3& l) {
    glm::dvec3 p(0.0);
    for (std::size_t c = 0; c < 8; ++c) {
        const double w = ((c & 1) ? l.x : 1.0 - l.x) * ((c & 2) ? l.y : 1.0 - l.y) * ((c & 4) ? l.z : 1.0 - l.z);
        p += w * g.point(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
    }
    return p;
}

}  // namespace hexray::test
