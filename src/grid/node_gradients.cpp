#include "grid/node_gradients.h"

namespace hexray {
namespace {

// d/di of `values` at index i of a line of n nodes `stride` apart.
float difference(const float* values, std::size_t i, std::size_t n, std::size_t stride) {
    if (n < 2) return 0.0f;
    if (i == 0) return values[stride] - values[0];
    if (i == n - 1) return values[0] - values[-static_cast<std::ptrdiff_t>(stride)];
    return 0.5f * (values[stride] - values[-static_cast<std::ptrdiff_t>(stride)]);
}

}  // namespace

std::vector<float> node_gradients(const RectilinearGrid& grid, const NamedField& field) {
    const GridDims d = grid.dims();
    std::vector<float> out(3 * grid.node_count());
    const std::size_t sy = d.nx, sz = d.nx * d.ny;
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i) {
                const std::size_t node = grid.node_index(i, j, k);
                const float* v = &field.values[node];
                out[3 * node] = difference(v, i, d.nx, 1);
                out[3 * node + 1] = difference(v, j, d.ny, sy);
                out[3 * node + 2] = difference(v, k, d.nz, sz);
            }
    return out;
}

}  // namespace hexray
