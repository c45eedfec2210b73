#include "core/pixel_sampler.h"

#include <cmath>
#include <stdexcept>

namespace hexray {
namespace {

// Kensler's hash-based permutation of [0, l) and hash to [0, 1).
std::uint32_t permute(std::uint32_t i, std::uint32_t l, std::uint32_t p) {
    std::uint32_t w = l - 1;
    w |= w >> 1; w |= w >> 2; w |= w >> 4; w |= w >> 8; w |= w >> 16;
    do {
        i ^= p; i *= 0xe170893d; i ^= p >> 16; i ^= (i & w) >> 4;
        i ^= p >> 8; i *= 0x0929eb3f; i ^= p >> 23; i ^= (i & w) >> 1;
        i *= 1 | p >> 27; i *= 0x6935fa69; i ^= (i & w) >> 11;
        i *= 0x74dcb303; i ^= (i & w) >> 2; i *= 0x9e501cc3;
        i ^= (i & w) >> 2; i *= 0xc860a3df; i &= w; i ^= i >> 5;
    } while (i >= l);
    return (i + p) % l;
}

double randfloat(std::uint32_t i, std::uint32_t p) {
    i ^= p; i ^= i >> 17; i ^= i >> 10; i *= 0xb36534e5;
    i ^= i >> 12; i ^= i >> 21; i *= 0x93fc4795;
    i ^= 0xdf6e307f; i ^= i >> 17; i *= 1 | p >> 18;
    return i * (1.0 / 4294967808.0);
}

}  // namespace

PixelSampler::PixelSampler(int samples_per_pixel) : count_(samples_per_pixel) {
    if (samples_per_pixel < 1) throw std::invalid_argument("samples_per_pixel must be at least 1");
    columns_ = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count_))));
    if (columns_ < 1) columns_ = 1;
    rows_ = (count_ + columns_ - 1) / columns_;
}

glm::dvec2 PixelSampler::offset(int s, int x, int y) const {
    if (count_ == 1) return {0.5, 0.5};
    const std::uint32_t p = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u;
    const auto m = static_cast<std::uint32_t>(columns_), n = static_cast<std::uint32_t>(rows_);
    const auto N = static_cast<std::uint32_t>(count_);
    const std::uint32_t sp = permute(static_cast<std::uint32_t>(s), N, p * 0x51633e2d);
    const std::uint32_t sx = permute(sp % m, m, p * 0x68bc21eb);
    const std::uint32_t sy = permute(sp / m, n, p * 0x02e5be93);
    const double jx = randfloat(sp, p * 0x967a889b);
    const double jy = randfloat(sp, p * 0x368cc8b7);
    const double ox = (sx + (sy + jx) / n) / m;
    const double oy = (sp / m + (sx + jy) / m) / n;
    return {ox < 1.0 ? ox : std::nextafter(1.0, 0.0), oy < 1.0 ? oy : std::nextafter(1.0, 0.0)};
}

}  // namespace hexray
