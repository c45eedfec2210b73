#include <gtest/gtest.h>

#include <vector>

#include "composite/pixel.h"
#include "composite/sample_mix.h"

namespace hexray {
namespace {

// A few roundings in sums and products of values of order 1.
constexpr double kRounding = 1e-15;

void expect_same_pixel(const Pixel& a, const Pixel& b, double tolerance) {
    EXPECT_NEAR(a.alpha(), b.alpha(), tolerance);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.color()[c], b.color()[c], tolerance) << c;
}

// A pixel that already holds something, so "behind what the pixel holds" is tested too.
Pixel half_full() {
    Pixel p;
    p.composite({0.2, 0.4, 0.6}, 0.3);
    return p;
}

TEST(SampleMix, EmptyMixLeavesThePixelAlone) {
    SampleMix mix;
    Pixel p = half_full();
    mix.composite_into(p);
    expect_same_pixel(p, half_full(), 0.0);
}

TEST(SampleMix, OneMediumPassesThroughExactly) {
    const glm::dvec3 premultiplied(0.1, 0.25, 0.05);
    const double alpha = 0.37;
    SampleMix mix;
    mix.add_medium(premultiplied, alpha);
    Pixel mixed = half_full();
    mix.composite_into(mixed);
    Pixel direct = half_full();
    direct.composite_premultiplied(premultiplied, alpha);
    // Bit for bit: no 1 − (1 − α) round trip, no rescaling.
    EXPECT_EQ(mixed.alpha(), direct.alpha());
    EXPECT_EQ(mixed.color(), direct.color());

    Pixel fresh;
    mix.composite_into(fresh);
    EXPECT_EQ(fresh.alpha(), alpha);
    EXPECT_EQ(fresh.color(), premultiplied);

    // Opacities for which 1 − (1 − α) is not α in floating point (0.1 gives
    // 0.09999999999999998; 1e-20 gives 0): still exactly as given.
    for (double a : {0.1, 0.7, 1e-3, 1e-20}) {
        SampleMix one;
        one.add_medium(glm::dvec3(0.5 * a), a);
        Pixel q;
        one.composite_into(q);
        EXPECT_EQ(q.alpha(), a) << a;
        EXPECT_EQ(q.color(), glm::dvec3(0.5 * a)) << a;
    }
}

TEST(SampleMix, TwoMediaMixOrderIndependently) {
    const glm::dvec3 c1(0.3, 0.0, 0.1), c2(0.0, 0.2, 0.4);  // premultiplied
    const double a1 = 0.4, a2 = 0.6;
    SampleMix forward, backward;
    forward.add_medium(c1, a1);
    forward.add_medium(c2, a2);
    backward.add_medium(c2, a2);
    backward.add_medium(c1, a1);
    Pixel pf, pb;
    forward.composite_into(pf);
    backward.composite_into(pb);
    // Two terms: sums and products commute exactly.
    EXPECT_EQ(pf.alpha(), pb.alpha());
    EXPECT_EQ(pf.color(), pb.color());

    // α = 1 − (1 − α₁)(1 − α₂); colours weighted by opacity, scaled to that α.
    const double alpha = 1.0 - (1.0 - a1) * (1.0 - a2);
    EXPECT_NEAR(pf.alpha(), alpha, kRounding);
    EXPECT_NEAR(pf.alpha(), 0.76, kRounding);
    const glm::dvec3 expected = (c1 + c2) * (alpha / (a1 + a2));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pf.color()[c], expected[c], kRounding) << c;
}

TEST(SampleMix, MediaOfOneColourMixToThatColour) {
    const glm::dvec3 colour(0.9, 0.5, 0.1);
    SampleMix mix;
    for (double a : {0.2, 0.5, 0.1}) mix.add_medium(colour * a, a);
    Pixel p;
    mix.composite_into(p);
    const double alpha = 1.0 - 0.8 * 0.5 * 0.9;
    EXPECT_NEAR(p.alpha(), alpha, kRounding);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.color()[c] / p.alpha(), colour[c], kRounding) << c;
}

TEST(SampleMix, ThreeMediaInAnyOrderAgreeToRounding) {
    const std::vector<std::pair<glm::dvec3, double>> media = {
        {{0.1, 0.2, 0.0}, 0.3}, {{0.0, 0.05, 0.3}, 0.5}, {{0.45, 0.0, 0.1}, 0.9}};
    const double alpha = 1.0 - 0.7 * 0.5 * 0.1;
    const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    Pixel first;
    for (int o = 0; o < 6; ++o) {
        SampleMix mix;
        for (int i : orders[o])
            mix.add_medium(media[static_cast<std::size_t>(i)].first,
                           media[static_cast<std::size_t>(i)].second);
        Pixel p = half_full();
        mix.composite_into(p);
        Pixel expected = half_full();
        expected.composite_premultiplied(
            (media[0].first + media[1].first + media[2].first) * (alpha / (0.3 + 0.5 + 0.9)), alpha);
        expect_same_pixel(p, expected, kRounding);
    }
}

TEST(SampleMix, SurfacesCompositeNearestFirstInFrontOfTheMedium) {
    const glm::dvec3 red(1.0, 0.0, 0.0), green(0.0, 1.0, 0.0), blue(0.0, 0.0, 1.0);
    const glm::dvec3 medium(0.05, 0.1, 0.15);
    // Added medium first and surfaces far to near: the order added must not matter.
    SampleMix mix;
    mix.add_medium(medium, 0.25);
    mix.add_surface(0.9, blue, 0.5);
    mix.add_surface(0.2, red, 0.4);
    mix.add_surface(0.6, green, 0.3);
    Pixel p = half_full();
    mix.composite_into(p);

    Pixel expected = half_full();
    expected.composite(red, 0.4);
    expected.composite(green, 0.3);
    expected.composite(blue, 0.5);
    expected.composite_premultiplied(medium, 0.25);
    expect_same_pixel(p, expected, 0.0);  // the same operations in the same order

    // By hand from an empty pixel: red 0.4; green 0.6·0.3; blue 0.42·0.5; medium 0.21·...
    SampleMix again;
    again.add_surface(0.6, green, 0.3);
    again.add_medium(medium, 0.25);
    again.add_surface(0.2, red, 0.4);
    Pixel q;
    again.composite_into(q);
    EXPECT_NEAR(q.color().x, 0.4 + 0.42 * 0.05, kRounding);
    EXPECT_NEAR(q.color().y, 0.6 * 0.3 + 0.42 * 0.1, kRounding);
    EXPECT_NEAR(q.color().z, 0.42 * 0.15, kRounding);
    EXPECT_NEAR(q.alpha(), 1.0 - 0.6 * 0.7 * 0.75, kRounding);
}

TEST(SampleMix, OpaqueNearestSurfaceHidesEverythingBehind) {
    SampleMix mix;
    mix.add_surface(2.0, {0.0, 1.0, 0.0}, 1.0);
    mix.add_surface(1.0, {1.0, 0.0, 0.0}, 1.0);
    mix.add_medium({0.5, 0.5, 0.5}, 0.5);
    Pixel p;
    mix.composite_into(p);
    EXPECT_EQ(p.alpha(), 1.0);
    EXPECT_EQ(p.color(), glm::dvec3(1.0, 0.0, 0.0));
}

TEST(SampleMix, ClearForgetsMediaAndSurfaces) {
    SampleMix mix;
    mix.add_medium({0.3, 0.3, 0.3}, 0.5);
    mix.add_surface(1.0, {1.0, 1.0, 1.0}, 0.5);
    mix.clear();
    Pixel p;
    mix.composite_into(p);
    EXPECT_EQ(p.alpha(), 0.0);
    EXPECT_EQ(p.color(), glm::dvec3(0.0));
    // And one medium after a clear passes through exactly again.
    mix.add_medium({0.1, 0.2, 0.3}, 0.6);
    mix.composite_into(p);
    EXPECT_EQ(p.alpha(), 0.6);
    EXPECT_EQ(p.color(), glm::dvec3(0.1, 0.2, 0.3));
}

}  // namespace
}  // namespace hexray
