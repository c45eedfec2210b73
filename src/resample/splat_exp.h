#pragma once
// e^x for x ≤ 0: the Gaussian A-buffer's weight exp(−d²/2σ²) (M's eqs. 3–4),
// inline. The splat takes it once per node a point reaches (a 1M-point
// cloud at 80×64×64: 3.8 M times), and glibc's exp — a call, its errno
// wrapper, an ifunc — was a fifth of the splat's instructions.
//
// The method is glibc's own (and ARM's optimized-routines'): x = k·ln2/128 +
// r with |r| ≤ ln2/256, so e^x = 2^⌊k/128⌋ · 2^((k mod 128)/128) · e^r, the
// middle factor from a table of the 128 powers (correctly rounded), e^r
// from its Taylor polynomial of degree 5 (the next term is below 2^−60 of
// the result). Without glibc's extra-precise table its error is below 1.5
// ulp, where glibc's is 0.51 (tests/resample/test_splat_exp.cpp measures
// both): a weight may differ from std::exp's in its last bit or two. x at
// or below −708 (a weight under 2^−1021: a --sigmas of 37 or more), ±0,
// NaN and x > 0 go to std::exp.

#include <bit>
#include <cmath>
#include <cstdint>

namespace hexray {

namespace splat_exp_detail {
inline constexpr int kTableBits = 7;
/// 2^(j/128) for j in [0, 128), as the bits of the nearest doubles.
extern const std::uint64_t kPowersOfTwo[1 << kTableBits];
}  // namespace splat_exp_detail

/// e^x within 1.5 ulp for x in (−708, 0); std::exp(x) elsewhere.
inline double splat_exp(double x) {
    using namespace splat_exp_detail;
    if (!(x < 0.0 && x > -708.0)) return std::exp(x);
    constexpr double kInvLn2N = 0x1.71547652b82fep0 * (1 << kTableBits);  // 128/ln2
    // ln2/128 in two parts (glibc's): the first ends in 20 zero bits, so
    // k times it is exact for every k here (|k| < 2^17).
    constexpr double kLn2NHi = 0x1.62e42fefa0000p-8;
    constexpr double kLn2NLo = 0x1.cf79abc9e3b3ap-47;
    constexpr double kShift = 0x1.8p52;  // adding it rounds to a whole number, k, in the low bits
    const double k_shifted = x * kInvLn2N + kShift;
    const auto k_bits = std::bit_cast<std::uint64_t>(k_shifted);
    const double k = k_shifted - kShift;
    const double r = (x - k * kLn2NHi) - k * kLn2NLo;
    // The table's entry for k mod 128 with ⌊k/128⌋ added to its exponent
    // (in unsigned arithmetic, which wraps as a negative ⌊k/128⌋ must).
    const std::uint64_t index = k_bits & ((1U << kTableBits) - 1);
    const std::uint64_t exponent = (k_bits >> kTableBits) << 52;
    const double scale = std::bit_cast<double>(kPowersOfTwo[index] + exponent);
    // e^r − 1 = r + r²/2 + r³/6 + r⁴/24 + r⁵/120, in Estrin's order.
    const double r2 = r * r;
    const double tail = r + r2 * ((0.5 + r * (1.0 / 6.0)) + r2 * ((1.0 / 24.0) + r * (1.0 / 120.0)));
    return scale + scale * tail;
}

}  // namespace hexray
