// M §4.5's filter weights: eq. 2 (density) and eqs. 3–4 (Gaussian).

#include <gtest/gtest.h>

#include <cmath>

#include "resample/splat_filter.h"

namespace hexray {
namespace {

TEST(SplatFilter, NamesRoundTrip) {
    for (SplatFilter f : {SplatFilter::gaussian, SplatFilter::density, SplatFilter::zbuffer})
        EXPECT_EQ(parse_splat_filter(splat_filter_name(f)), f);
    EXPECT_FALSE(parse_splat_filter("Gaussian"));
    EXPECT_FALSE(parse_splat_filter("abuffer"));
}

TEST(SplatFilter, DensityIsOneAtThePointZeroAtTheRadiusParabolicBetween) {
    const FilterShape f{SplatFilter::density, 2.0, 2.0};
    EXPECT_EQ(f.weight(0.0), 1.0);
    EXPECT_EQ(f.weight(4.0), 0.0);     // d = r
    EXPECT_EQ(f.weight(1.0), 0.25);    // d = r/2: ((2 − 1)/2)²
    EXPECT_EQ(f.weight(4.0001), 0.0);  // beyond r
}

TEST(SplatFilter, GaussianSpansSigmasStandardDeviationsInTheRadius) {
    const FilterShape f{SplatFilter::gaussian, 3.0, 3.0};  // σ = 1
    EXPECT_EQ(f.weight(0.0), 1.0);
    EXPECT_DOUBLE_EQ(f.weight(1.0), std::exp(-0.5));  // d = σ
    EXPECT_DOUBLE_EQ(f.weight(9.0), std::exp(-4.5));  // d = r = 3σ: 2σ² = 2(r/n)² (eq. 4)
    EXPECT_EQ(f.weight(9.5), 0.0);
    const FilterShape two{SplatFilter::gaussian, 3.0, 2.0};  // σ = 1.5: wider for fewer sigmas
    EXPECT_GT(two.weight(1.0), f.weight(1.0));
}

}  // namespace
}  // namespace hexray
