#include "grid/empty_block_radii.h"

#include <algorithm>

namespace hexray {

std::vector<std::uint8_t> empty_block_radii(const std::vector<std::uint8_t>& hidden,
                                            const std::array<std::size_t, 3>& along) {
    constexpr int kFar = 255;
    const auto nx = static_cast<long>(along[0]), ny = static_cast<long>(along[1]), nz = static_cast<long>(along[2]);
    std::vector<std::uint8_t> d(hidden.size());
    for (std::size_t b = 0; b < hidden.size(); ++b) d[b] = hidden[b] ? kFar : 0;
    // Forward (sign 1): the neighbours met before a block in raster order;
    // backward (sign -1): those met after it.
    const auto relax = [&](long x, long y, long z, int sign) {
        const long b = x + nx * (y + ny * z);
        if (d[static_cast<std::size_t>(b)] == 0) return;
        int best = d[static_cast<std::size_t>(b)];
        for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx) {
                    const long order = dx + 3 * (dy + 3 * dz);  // < 0: before in raster order
                    if (order == 0 || (order < 0) != (sign > 0)) continue;
                    const long X = x + dx, Y = y + dy, Z = z + dz;
                    if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
                    best = std::min(best, d[static_cast<std::size_t>(X + nx * (Y + ny * Z))] + 1);
                }
        d[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(std::min(best, kFar));
    };
    for (long z = 0; z < nz; ++z)
        for (long y = 0; y < ny; ++y)
            for (long x = 0; x < nx; ++x) relax(x, y, z, 1);
    for (long z = nz - 1; z >= 0; --z)
        for (long y = ny - 1; y >= 0; --y)
            for (long x = nx - 1; x >= 0; --x) relax(x, y, z, -1);
    return d;
}

}  // namespace hexray
