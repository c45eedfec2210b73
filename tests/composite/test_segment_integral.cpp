// Pre-integrated segments against closed forms and against a fine numerical
// integration of the emission–absorption integral.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "composite/segment_integral.h"

namespace hexray {
namespace {

// The integral done slab by slab: n slabs, each with the map's colour and
// opacity at its middle value (the map itself, not its table), each of
// opacity 1 − (1 − α)^(ds / unit). Converges as 1/n² where the map is smooth
// along the segment, as 1/n across a step.
SegmentColor numerical(const TransferFunction& tf, double v0, double v1, double length, int n,
                       const AffineLight& light = {}) {
    SegmentColor sum;
    const double ds = length / n;
    for (int i = 0; i < n; ++i) {
        const double v = v0 + (v1 - v0) * (i + 0.5) / n;
        const double a = tf.opacity_on_piece(v, v);
        const double alpha = a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, ds / tf.opacity_unit());
        sum.add_behind({light(tf.color_on_piece(v, v)) * alpha, alpha});
    }
    return sum;
}

void expect_near(const SegmentColor& got, const SegmentColor& want, double tolerance, const char* what) {
    EXPECT_NEAR(got.alpha, want.alpha, tolerance) << what;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got.premultiplied[c], want.premultiplied[c], tolerance) << what << " " << c;
}

TEST(SegmentIntegral, AConstantFieldIsTheSlabFormula) {
    const glm::dvec3 color{0.2, 0.5, 0.9};
    const TransferFunction tf({{0.0, color}, {1.0, color}}, {{0.0, 0.3}, {1.0, 0.3}}, 0.5);
    for (double length : {0.01, 0.5, 3.0}) {
        const SegmentColor s = integrate_segment(tf, 0.4, 0.4, length);
        const double alpha = 1.0 - std::pow(0.7, length / 0.5);
        EXPECT_NEAR(s.alpha, alpha, 1e-15);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.premultiplied[c], color[c] * alpha, 1e-15);
    }
}

TEST(SegmentIntegral, ALinearFieldThroughALinearOpacityIsTheClosedForm) {
    // α(v) = v, v from 0.2 to 0.8 over length 2, unit 1: 1 − α(s) = 0.8 − 0.3 s,
    // T = exp(∫₀² ln(0.8 − 0.3 s) ds) = exp((G(0.2) − G(0.8)) / −0.3), G(u) = u ln u − u.
    const glm::dvec3 color{1.0, 0.5, 0.25};
    const TransferFunction tf({{0.0, color}, {1.0, color}}, {{0.0, 0.0}, {1.0, 1.0}}, 1.0);
    const auto g = [](double u) { return u * std::log(u) - u; };
    const double transmitted = std::exp((g(0.2) - g(0.8)) / -0.3);
    const SegmentColor s = integrate_segment(tf, 0.2, 0.8, 2.0);
    EXPECT_NEAR(s.alpha, 1.0 - transmitted, 1e-13);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.premultiplied[c], color[c] * (1.0 - transmitted), 1e-13);
    // Backwards through the same values: the same opacity.
    EXPECT_NEAR(integrate_segment(tf, 0.8, 0.2, 2.0).alpha, 1.0 - transmitted, 1e-13);
}

TEST(SegmentIntegral, MatchesAFineNumericalIntegration) {
    const TransferFunction paper = TransferFunction::paper(0.0, 1.0, 0.7);
    const TransferFunction points({{0.0, {1, 0, 0}}, {0.3, {0, 1, 0}}, {0.45, {0, 0, 1}}, {1.0, {1, 1, 1}}},
                                  {{0.0, 0.05}, {0.2, 0.8}, {0.5, 0.1}, {0.9, 0.95}}, 0.25);
    const struct {
        const TransferFunction* tf;
        double v0, v1, length;
    } cases[] = {{&paper, 0.1, 0.9, 1.3}, {&paper, 0.95, 0.05, 0.4}, {&points, 0.0, 1.0, 0.8},
                 {&points, 0.6, 0.15, 0.3}, {&points, 0.25, 0.26, 2.0}};
    for (const auto& c : cases) {
        const SegmentColor exact = integrate_segment(*c.tf, c.v0, c.v1, c.length);
        expect_near(exact, numerical(*c.tf, c.v0, c.v1, c.length, 200000), 1e-6, "case");
    }
}

TEST(SegmentIntegral, LightingIsAppliedToTheColourAlongTheSegment) {
    const TransferFunction tf({{0.0, {1, 0, 0}}, {1.0, {0, 0, 1}}}, {{0.0, 0.1}, {1.0, 0.6}}, 1.0);
    const AffineLight light{{0.5, 0.7, 0.9}, {0.1, 0.0, 0.2}};
    expect_near(integrate_segment(tf, 0.0, 1.0, 1.5, light), numerical(tf, 0.0, 1.0, 1.5, 200000, light), 1e-6,
                "lit");
}

TEST(SegmentIntegral, SplitsWhereTheValuePassesAControlPoint) {
    // M's shell: opacity 0.6 for values within 0.15 of 2, steps at 1.85 and
    // 2.15. From 1.8 to 2.2 over 0.4 the value is inside the shell over 0.3.
    const glm::dvec3 color{0.2, 0.5, 1.0};
    const TransferFunction tf = make_shell_transfer({Shell{2.0, 0.15, color, 0.6}}, 0.5);
    const SegmentColor s = integrate_segment(tf, 1.8, 2.2, 0.4);
    const double alpha = 1.0 - std::pow(0.4, 0.3 / 0.5);
    EXPECT_NEAR(s.alpha, alpha, 1e-14);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.premultiplied[c], color[c] * alpha, 1e-14);
    // Entirely between two control points outside the shell: nothing.
    EXPECT_EQ(integrate_segment(tf, 1.0, 1.8, 5.0).alpha, 0.0);
    // Against the slab-by-slab sum, which converges as 1/n across the steps.
    expect_near(s, numerical(tf, 1.8, 2.2, 0.4, 2000000), 1e-6, "shell");
}

TEST(SegmentIntegral, AUniformSlabIsTheSameCutIntoAnyPieces) {
    const TransferFunction tf({{0.0, {0.3, 0.6, 0.9}}, {1.0, {0.3, 0.6, 0.9}}}, {{0.0, 0.45}, {1.0, 0.45}}, 0.8);
    const SegmentColor whole = integrate_segment(tf, 0.5, 0.5, 2.2);
    for (int pieces : {2, 3, 7, 100}) {
        SegmentColor sum;
        for (int i = 0; i < pieces; ++i) sum.add_behind(integrate_segment(tf, 0.5, 0.5, 2.2 / pieces));
        expect_near(sum, whole, 1e-14, "pieces");
    }
}

TEST(SegmentIntegral, AnOpaquePieceHasTheLargestExtinction) {
    // Opacity 1 is extinction −ln(kMinUnitTransmittance) per unit, not an
    // infinite one: a piece one unit thick passes exactly that fraction, and
    // its colour is the average over its front 1/τ, from the closed form
    // C = c0 − c1·T + (c1 − c0)(1 − T)/(τL).
    const double tau = -std::log(kMinUnitTransmittance);
    const SegmentColor s = integrate_piece({1.0, 1.0, 1.0, {0.1, 0.2, 0.3}, {0.9, 0.9, 0.9}}, 1.0);
    EXPECT_NEAR(s.alpha, 1.0 - kMinUnitTransmittance, 1e-15);
    for (int c = 0; c < 3; ++c) {
        const double c0 = 0.1 * (c + 1), c1 = 0.9;
        EXPECT_NEAR(s.premultiplied[c], c0 - c1 * kMinUnitTransmittance + (c1 - c0) * (1.0 - kMinUnitTransmittance) / tau,
                    1e-12);
    }
    EXPECT_EQ(integrate_piece({0.0, 0.5, 0.5, glm::dvec3(1.0), glm::dvec3(1.0)}, 1.0).alpha, 0.0);
}

TEST(SegmentIntegral, OpacityOneIsContinuousInTheValue) {
    // Where the field's largest value carries opacity 1 (α from 0 at lo to 1
    // at hi, as the default transfer function does), a ray entering a cell
    // at hi rounded up by one ulp or down by one ulp composites the same.
    // It did not: a piece wholly above hi, however short, was opaque, one
    // just below it let light through, and the boundary's rounding speckled
    // the image (M's spherical shells, whose outer shell is at hi).
    const TransferFunction tf({{0.0, {0.0, 1.0, 0.0}}, {1.0, {1.0, 0.0, 0.0}}}, {{0.0, 0.0}, {1.0, 1.0}}, 1.0);
    const SegmentColor above = integrate_segment(tf, std::nextafter(1.0, 2.0), 0.5, 0.05);
    const SegmentColor below = integrate_segment(tf, std::nextafter(1.0, 0.0), 0.5, 0.05);
    expect_near(above, below, 1e-9, "one ulp either side of the top control point");
    EXPECT_LT(above.alpha, 0.9) << "a twentieth of a unit from opacity 1 down is not opaque";
}

// integrate_piece's formula C = c0 − c1·T(L) + (c1 − c0)·∫T/L with ∫T by
// Simpson's rule over 20000 parts (error ~1e-17) and the depth summed
// part by part in long double, each part's ∫ −ln u by the 3-point
// Gauss–Legendre rule (−ln u is smooth where u > 0: error far below 1e-18
// of the depth), so no difference of nearly equal values loses digits
// however little u moves.
SegmentColor piece_reference(const LinearPiece& p, double unit) {
    const long double u0 = 1.0L - p.alpha0, du = (static_cast<long double>(p.alpha0) - p.alpha1) / p.length;
    const int n = 20000;
    const long double h = static_cast<long double>(p.length) / n;
    const long double node = std::sqrt(0.6L), w_end = 5.0L / 9.0L, w_mid = 8.0L / 9.0L;
    const auto extinction = [&](long double s) { return -std::log(u0 + du * s) / unit; };
    long double depth = 0.0L, sum = 0.0L;
    for (int i = 0; i <= n; ++i) {
        const long double w = i == 0 || i == n ? 1.0L : (i % 2 ? 4.0L : 2.0L);
        sum += w * std::exp(-depth);
        if (i == n) break;
        const long double mid = (i + 0.5L) * h;
        depth += 0.5L * h *
                 (w_end * extinction(mid - 0.5L * h * node) + w_mid * extinction(mid) +
                  w_end * extinction(mid + 0.5L * h * node));
    }
    const double integral = static_cast<double>(sum * h / 3.0L), t_end = static_cast<double>(std::exp(-depth));
    return {p.color0 - p.color1 * t_end + (p.color1 - p.color0) * (integral / p.length), 1.0 - t_end};
}

TEST(SegmentIntegral, ThinAndThickPiecesMatchTheirQuadratureFreeReference) {
    // Optical depths from 1e-4 through 0.2 (the 4-point rule) to 3 (8-point,
    // in parts), opacity from 0.3 to 0.7 across the piece: within 1e-6 of the
    // colour (the rules' error follows the extinction's shape, not the
    // depth: about 3e-7 here however thin the piece).
    const glm::dvec3 c0{0.9, 0.1, 0.4}, c1{0.1, 0.8, 0.6};
    for (const double length : {1e-4, 0.01, 0.05, 0.2, 1.0, 3.0}) {
        const LinearPiece piece{length, 0.3, 0.7, c0, c1};
        const SegmentColor got = integrate_piece(piece, 1.0), want = piece_reference(piece, 1.0);
        EXPECT_NEAR(got.alpha, want.alpha, 1e-13) << length;
        const double allowed = 1e-6 * std::max({want.premultiplied.x, want.premultiplied.y, want.premultiplied.z});
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got.premultiplied[c], want.premultiplied[c], allowed) << length << " " << c;
    }
}

// The 2-point rule's domain (optical depth ≤ 1/32, the extinction moving by
// at most 1/16 of itself: |Δα| ≤ min(α) · min(1 − α) / 16) at and inside its
// bounds, nearly transparent to nearly opaque: within the module's 1e-6 of
// the colour (measured: below 3e-7 at the bounds).
TEST(SegmentIntegral, TheThinnestGentlePiecesMatchTheReference) {
    const glm::dvec3 c0{0.9, 0.1, 0.4}, c1{0.1, 0.8, 0.6};
    for (const double alpha0 : {1e-4, 1e-3, 0.3, 0.9})
        for (const double change : {1.0 / 16.0, -1.0 / 16.0, 1e-2})
            for (const double depth : {1e-6, 1e-3, 1.0 / 32.0}) {
                // α1 just inside the bound on its side (a fixed point: the bound holds α1).
                double alpha1 = alpha0;
                for (int i = 0; i < 60; ++i)
                    alpha1 = alpha0 + 0.999 * change * std::min(alpha0, alpha1) * std::min(1.0 - alpha0, 1.0 - alpha1);
                // The length that gives `depth`: the extinction is about −ln of the mean 1 − α.
                const double length = 0.999 * depth / -std::log(1.0 - 0.5 * (alpha0 + alpha1));
                const LinearPiece piece{length, alpha0, alpha1, c0, c1};
                const SegmentColor got = integrate_piece(piece, 1.0), want = piece_reference(piece, 1.0);
                // The opacity is the closed form's, which the rule does not touch: equal
                // to rounding (ASeriesDepthIsTheClosedFormsToRounding), here with that of
                // 1 − α1 in double, which moves the tiny Δu of α0 = 1e-4 by ~1e-9 of itself.
                EXPECT_NEAR(got.alpha, want.alpha, 4e-16 + 1e-12 * want.alpha) << alpha0 << " " << change << " " << depth;
                const double allowed =
                    1e-6 * std::max({want.premultiplied.x, want.premultiplied.y, want.premultiplied.z});
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(got.premultiplied[c], want.premultiplied[c], allowed)
                        << alpha0 << " " << change << " " << depth << " " << c;
            }
}

// Where 1 − α moves by at most 1/16 of its start across the piece the
// depth is a series in the relative change (segment_integral.cpp's
// OpticalDepth), without the difference of u ln u − u that lost up to ~1e-9
// of it at small opacities: the opacity is the long double closed form's to
// its own rounding (1 − e^−d, ~1e-16 absolute), from nearly transparent to
// nearly opaque, at and inside the bound, on either side.
TEST(SegmentIntegral, ASeriesDepthIsTheClosedFormsToRounding) {
    const glm::dvec3 c0{0.9, 0.1, 0.4}, c1{0.1, 0.8, 0.6};
    for (const double alpha0 : {1e-7, 1e-4, 1e-3, 0.3, 0.9, 0.999})
        for (const double change : {1.0 / 16.0, -1.0 / 16.0, 1e-3, -1e-6})
            for (const double length : {1e-5, 0.01, 1.0, 30.0}) {
                const double u1 = (1.0 - alpha0) * (1.0 + 0.999 * change);
                if (u1 > 1.0) continue;
                const LinearPiece piece{length, alpha0, 1.0 - u1, c0, c1};
                const SegmentColor got = integrate_piece(piece, 2.0), want = piece_reference(piece, 2.0);
                EXPECT_NEAR(got.alpha, want.alpha, 4e-16 + 1e-13 * want.alpha) << alpha0 << " " << change << " " << length;
            }
}

}  // namespace
}  // namespace hexray
