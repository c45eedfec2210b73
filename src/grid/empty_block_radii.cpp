#include "grid/empty_block_radii.h"

#include <algorithm>
#include <cstddef>

namespace hexray {
namespace {

constexpr std::uint8_t kFar = 255;

// d + 1, staying at kFar (a neighbour that is far keeps its block far).
inline std::uint8_t one_further(std::uint8_t d) { return d == kFar ? kFar : static_cast<std::uint8_t>(d + 1); }

}  // namespace

// The classic two-pass chamfer transform with the 26-neighbourhood (exact
// for L∞): forward, each block takes the least of its 13 neighbours met
// before it in raster order, plus one; backward, of the 13 met after it. The
// grid is padded by one far block on every side, so no neighbour needs a
// bounds test (one outside counts as none: far plus one never wins), and per
// row the 12 neighbours in rows already done are taken first, a loop over x
// without a dependence the compiler can vectorise; only the neighbour along
// x itself is a running minimum. A transform of a million blocks costs a few
// milliseconds, so a volume's blocks can be classified per step length.
std::vector<std::uint8_t> empty_block_radii(const std::vector<std::uint8_t>& hidden,
                                            const std::array<std::size_t, 3>& along) {
    const std::size_t nx = along[0], ny = along[1], nz = along[2];
    const std::size_t px = nx + 2, py = ny + 2;
    const auto sy = static_cast<std::ptrdiff_t>(px), sz = static_cast<std::ptrdiff_t>(px * py);
    std::vector<std::uint8_t> d(px * py * (nz + 2), kFar);
    const auto padded = [&](std::size_t y, std::size_t z) { return d.data() + (y + 1) * px + (z + 1) * px * py + 1; };
    for (std::size_t z = 0; z < nz; ++z)
        for (std::size_t y = 0; y < ny; ++y) {
            const std::uint8_t* in = hidden.data() + nx * (y + ny * z);
            std::uint8_t* row = padded(y, z);
            for (std::size_t x = 0; x < nx; ++x) row[x] = in[x] ? kFar : 0;
        }
    // The 12 neighbours met before a block in raster order outside its own
    // row: the 9 of the plane before, the 3 of the row before.
    std::ptrdiff_t earlier[12];
    int count = 0;
    for (std::ptrdiff_t dz = -1; dz <= 0; ++dz)
        for (std::ptrdiff_t dy = -1; dy <= (dz < 0 ? 1 : -1); ++dy)
            for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) earlier[count++] = dx + sy * dy + sz * dz;
    std::vector<std::uint8_t> nearest(nx);
    const auto relax_row = [&](std::uint8_t* row, std::ptrdiff_t sign) {
        std::fill(nearest.begin(), nearest.end(), kFar);
        for (const std::ptrdiff_t o : earlier) {
            const std::uint8_t* from = row + sign * o;
            for (std::size_t x = 0; x < nx; ++x) nearest[x] = std::min(nearest[x], from[x]);
        }
        if (sign > 0) {
            for (std::size_t x = 0; x < nx; ++x)
                row[x] = std::min(row[x], one_further(std::min(nearest[x], row[static_cast<std::ptrdiff_t>(x) - 1])));
        } else {
            for (std::size_t x = nx; x-- > 0;) row[x] = std::min(row[x], one_further(std::min(nearest[x], row[x + 1])));
        }
    };
    for (std::size_t z = 0; z < nz; ++z)
        for (std::size_t y = 0; y < ny; ++y) relax_row(padded(y, z), 1);
    for (std::size_t z = nz; z-- > 0;)
        for (std::size_t y = ny; y-- > 0;) relax_row(padded(y, z), -1);
    std::vector<std::uint8_t> radii(hidden.size());
    for (std::size_t z = 0; z < nz; ++z)
        for (std::size_t y = 0; y < ny; ++y) std::copy_n(padded(y, z), nx, radii.data() + nx * (y + ny * z));
    return radii;
}

}  // namespace hexray
