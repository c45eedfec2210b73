// resample/splat_exp: e^x for x ≤ 0 within 1.5 ulp, std::exp's value
// outside (−708, 0).

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "resample/splat_exp.h"

namespace hexray {
namespace {

// |got − e^x| in ulps of the double nearest e^x (long double's expl as the
// truth: 64 bits, 11 more than a double's).
double error_in_ulps(double got, double x) {
    const long double truth = std::exp(static_cast<long double>(x));
    const double nearest = static_cast<double>(truth);
    const double ulp = std::nextafter(nearest, std::numeric_limits<double>::infinity()) - nearest;
    return static_cast<double>(std::fabs(static_cast<long double>(got) - truth) / ulp);
}

TEST(SplatExp, WithinOneAndAHalfUlpWhereGlibcIsWithinHalfAUlp) {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> weights(-2.0, 0.0), wide(-708.0, 0.0);
    double worst = 0.0, worst_glibc = 0.0;
    for (int n = 0; n < 400000; ++n) {
        const double x = n % 2 == 0 ? weights(rng) : wide(rng);  // --sigmas 2's range, then all of it
        worst = std::max(worst, error_in_ulps(splat_exp(x), x));
        worst_glibc = std::max(worst_glibc, error_in_ulps(std::exp(x), x));
    }
    EXPECT_LT(worst, 1.5);
    EXPECT_GT(worst, 0.5);  // not glibc's exp under another name: the table lacks its extra bits
    EXPECT_LT(worst_glibc, 0.52);
}

TEST(SplatExp, WholeOctavesArePowersOfTwo) {
    // x = −j·ln2 (j whole): k = 128·j, the table's entry 1, and r only x's
    // own rounding, so e^x = 2^−j to that rounding (< 1e−13 relative here).
    for (int j = 1; j < 1000; ++j) {
        const double x = -j * std::log(2.0);
        if (x <= -708.0) break;
        EXPECT_NEAR(splat_exp(x) / std::exp2(-j), 1.0, 1e-13) << j;
    }
    EXPECT_EQ(splat_exp(-0.0), 1.0);
}

TEST(SplatExp, TableHoldsTheNearestPowersOfTwo) {
    for (int j = 0; j < (1 << splat_exp_detail::kTableBits); ++j)
        EXPECT_EQ(std::bit_cast<double>(splat_exp_detail::kPowersOfTwo[j]), std::exp2(j / 128.0)) << j;
}

TEST(SplatExp, OutsideItsRangeItIsStdExp) {
    for (double x : {0.0, 1e-300, 0.5, 3.0, -708.0, -708.5, -745.0, -800.0,
                     -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()})
        EXPECT_EQ(splat_exp(x), std::exp(x)) << x;
    EXPECT_TRUE(std::isnan(splat_exp(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_GT(splat_exp(-707.9), 0.0);  // the smallest it computes itself is a normal double
    EXPECT_TRUE(std::isnormal(splat_exp(-707.99)));
}

}  // namespace
}  // namespace hexray
