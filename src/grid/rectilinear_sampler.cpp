#include "grid/rectilinear_sampler.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

std::size_t cells_along(std::size_t nodes) { return nodes > 1 ? nodes - 1 : 1; }

}  // namespace

RectilinearSampler::RectilinearSampler(const RectilinearGrid& grid) : grid_(&grid) {
    for (int a = 0; a < 3; ++a) {
        const auto& planes = grid.planes(a);
        origin_[a] = planes.front();
        if (planes.size() < 2) {
            uniform_[static_cast<std::size_t>(a)] = true;
            continue;
        }
        const double step = (planes.back() - planes.front()) / static_cast<double>(planes.size() - 1);
        bool even = true;
        for (std::size_t i = 1; i < planes.size() && even; ++i)
            even = std::abs(planes[i] - planes[i - 1] - step) <= 1e-12 * std::abs(step);
        uniform_[static_cast<std::size_t>(a)] = even;
        inverse_spacing_[a] = 1.0 / step;
    }
    if (!grid.all_valid()) {
        const GridDims d = grid.dims();
        const std::size_t cx = cells_along(d.nx), cy = cells_along(d.ny), cz = cells_along(d.nz);
        cell_valid_.assign(cx * cy * cz, 1);
        for (std::size_t k = 0; k < cz; ++k)
            for (std::size_t j = 0; j < cy; ++j)
                for (std::size_t i = 0; i < cx; ++i) {
                    const CellLocation c{i, j, k, {}};
                    bool ok = true;
                    for (int corner = 0; corner < 8 && ok; ++corner) ok = grid.is_valid(corner_node(c, corner));
                    cell_valid_[i + cx * (j + cy * k)] = ok;
                }
    }
}

CellLocation RectilinearSampler::locate(const glm::dvec3& p) const {
    CellLocation c;
    std::size_t* index[3] = {&c.i, &c.j, &c.k};
    for (int a = 0; a < 3; ++a) {
        const auto& planes = grid_->planes(a);
        const std::size_t n = planes.size();
        if (n < 2) continue;
        const double x = std::clamp(p[a], planes.front(), planes.back());
        std::size_t cell;
        if (uniform_[static_cast<std::size_t>(a)]) {
            const double s = (x - origin_[a]) * inverse_spacing_[a];
            cell = std::min(static_cast<std::size_t>(std::max(0.0, s)), n - 2);
        } else {
            cell = static_cast<std::size_t>(std::upper_bound(planes.begin(), planes.end(), x) - planes.begin());
            cell = std::clamp<std::size_t>(cell, 1, n - 1) - 1;
        }
        *index[a] = cell;
        c.local[a] = std::clamp((x - planes[cell]) / (planes[cell + 1] - planes[cell]), 0.0, 1.0);
    }
    return c;
}

std::size_t RectilinearSampler::corner_node(const CellLocation& c, int corner) const {
    const GridDims d = grid_->dims();
    const std::size_t i = std::min(c.i + static_cast<std::size_t>(corner & 1), d.nx - 1);
    const std::size_t j = std::min(c.j + static_cast<std::size_t>((corner >> 1) & 1), d.ny - 1);
    const std::size_t k = std::min(c.k + static_cast<std::size_t>((corner >> 2) & 1), d.nz - 1);
    return grid_->node_index(i, j, k);
}

bool RectilinearSampler::cell_is_valid(const CellLocation& c) const {
    if (cell_valid_.empty()) return true;
    const GridDims d = grid_->dims();
    return cell_valid_[c.i + cells_along(d.nx) * (c.j + cells_along(d.ny) * c.k)] != 0;
}

std::optional<double> RectilinearSampler::value(const NamedField& field, const glm::dvec3& p,
                                                Interpolation method) const {
    const CellLocation c = locate(p);
    if (!cell_is_valid(c)) return std::nullopt;
    std::array<double, 8> v{};
    for (int corner = 0; corner < 8; ++corner) v[static_cast<std::size_t>(corner)] = field.values[corner_node(c, corner)];
    switch (method) {
        case Interpolation::nearest: {
            const int corner = (c.local.x >= 0.5 ? 1 : 0) | (c.local.y >= 0.5 ? 2 : 0) | (c.local.z >= 0.5 ? 4 : 0);
            return v[static_cast<std::size_t>(corner)];
        }
        case Interpolation::inverse_distance: {
            std::array<glm::dvec3, 8> corners{};
            const GridDims d = grid_->dims();
            for (int corner = 0; corner < 8; ++corner)
                corners[static_cast<std::size_t>(corner)] = grid_->node_position(
                    std::min(c.i + (corner & 1), d.nx - 1), std::min(c.j + ((corner >> 1) & 1), d.ny - 1),
                    std::min(c.k + ((corner >> 2) & 1), d.nz - 1));
            const glm::dvec3 q = glm::clamp(p, grid_->bounds_min(), grid_->bounds_max());
            return weighted_sum(inverse_distance_weights(corners, q), v);
        }
        case Interpolation::trilinear:
        case Interpolation::isoparametric:  // on a rectilinear cell the two coincide
            return weighted_sum(trilinear_weights(c.local), v);
    }
    return std::nullopt;
}

}  // namespace hexray
