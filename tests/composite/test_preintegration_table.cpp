// PreintegrationTable: integrate_segment tabulated over (front, back) for one
// segment length — its nodes must be the integral's own values, and between
// them it must stay near the integral.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "composite/preintegration_table.h"
#include "composite/segment_integral.h"

namespace hexray {
namespace {

TransferFunction ramps() {
    return TransferFunction({{0.0, {0.1, 0.2, 0.9}}, {0.5, {1.0, 0.6, 0.1}}, {1.0, {0.3, 1.0, 0.3}}},
                            {{0.2, 0.0}, {0.45, 0.6}, {0.7, 0.9}, {0.9, 0.1}}, 2.0);
}

double worst_difference(const PreintegrationTable::Entry& e, const SegmentColor& s) {
    return std::max({std::abs(e.r - s.premultiplied.x), std::abs(e.g - s.premultiplied.y),
                     std::abs(e.b - s.premultiplied.z), std::abs(e.alpha - s.alpha)});
}

TEST(PreintegrationTable, NodesAreTheSegmentIntegralsOwnValues) {
    const TransferFunction tf = ramps();
    const PreintegrationTable table(tf, 0.4, 11);  // nodes 0.1 apart over [0, 1]
    for (int i = 0; i <= 10; ++i)
        for (int k = 0; k <= 10; ++k) {
            const double front = 0.1 * i, back = 0.1 * k;
            const SegmentColor s = integrate_segment(tf, front, back, 0.4);
            EXPECT_LT(worst_difference(table.at(static_cast<float>(front), static_cast<float>(back)), s), 1e-6)
                << front << " -> " << back;
        }
}

TEST(PreintegrationTable, OrderMattersFrontColourShowsMore) {
    // Opaque enough that the front hides the back: 0.1 -> 0.9 is not 0.9 -> 0.1.
    const TransferFunction tf({{0.0, {1.0, 0.0, 0.0}}, {1.0, {0.0, 0.0, 1.0}}}, {{0.0, 0.9}, {1.0, 0.9}}, 0.1);
    const PreintegrationTable table(tf, 1.0);
    const auto forward = table.at(0.1f, 0.9f), backward = table.at(0.9f, 0.1f);
    EXPECT_GT(forward.r, backward.r + 0.3f);
    EXPECT_GT(backward.b, forward.b + 0.3f);
    EXPECT_NEAR(forward.alpha, backward.alpha, 1e-6);
}

TEST(PreintegrationTable, BetweenNodesWithinAnEightBitLevelOrTwoOfTheIntegral) {
    const TransferFunction tf = ramps();
    for (const double length : {0.01, 0.3, 2.0}) {
        const PreintegrationTable table(tf, length);
        EXPECT_GE(table.entries_per_axis(), PreintegrationTable::kMinEntries);
        double worst = 0.0;
        for (int i = 0; i <= 97; ++i)
            for (int k = 0; k <= 97; ++k) {
                const double front = -0.05 + 1.1 * i / 97.0, back = -0.05 + 1.1 * k / 97.0;
                const SegmentColor s = integrate_segment(tf, std::clamp(front, 0.0, 1.0), std::clamp(back, 0.0, 1.0), length);
                worst = std::max(worst, worst_difference(table.at(static_cast<float>(front), static_cast<float>(back)), s));
            }
        // Bilinear between nodes 1/12 of the map's narrowest piece apart,
        // across the kinks the control points put in the integral: about one
        // 8-bit level for steps up to a few tenths of the opacity unit, two
        // for a step of a whole unit.
        EXPECT_LT(worst, length < 1.0 ? 4e-3 : 8e-3) << "length " << length;
        EXPECT_GT(worst, 0.0);
    }
}

TEST(PreintegrationTable, AUniformSegmentCompositesAsTheStepCorrectedOpacity) {
    const TransferFunction tf = ramps();
    const PreintegrationTable table(tf, 0.7);
    for (const double v : {0.3, 0.45, 0.6, 0.8}) {
        const double expected = 1.0 - std::pow(1.0 - tf.opacity_on_piece(v, v), 0.7 / tf.opacity_unit());
        EXPECT_NEAR(table.at(static_cast<float>(v), static_cast<float>(v)).alpha, expected, 3e-3) << v;
    }
}

TEST(PreintegrationTable, ASegmentLeavingTheDomainKeepsItsShareOfTheConstantBeyond) {
    const TransferFunction tf = ramps();  // domain [0, 1]
    const PreintegrationTable wide(tf, 0.5, PreintegrationTable::Range{-1.0, 2.0});
    const PreintegrationTable narrow(tf, 0.5);
    // Half the segment below the domain, where the opacity is 0.
    const SegmentColor exact = integrate_segment(tf, -0.5, 0.5, 0.5);
    EXPECT_LT(worst_difference(wide.at(-0.5f, 0.5f), exact), 3e-3);
    // Clamped to the domain, the whole segment would rise from 0 to 0.5.
    EXPECT_GT(std::abs(narrow.at(-0.5f, 0.5f).alpha - exact.alpha), 0.02);
}

TEST(PreintegrationTable, RejectsABadLengthOrSize) {
    const TransferFunction tf = ramps();
    EXPECT_THROW(PreintegrationTable(tf, 0.0), std::invalid_argument);
    EXPECT_THROW(PreintegrationTable(tf, std::nan("")), std::invalid_argument);
    EXPECT_THROW(PreintegrationTable(tf, 1.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hexray
