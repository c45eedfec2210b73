// StepTransferTable: the fixed step's colour and corrected opacity, tabulated
// once, against the transfer function's own per-sample evaluation.

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "composite/step_transfer_table.h"

namespace hexray {
namespace {

TransferFunction ramps() {
    return TransferFunction({{0.0, {0.1, 0.2, 0.9}}, {0.5, {1.0, 0.6, 0.1}}, {1.0, {0.3, 1.0, 0.3}}},
                            {{0.2, 0.0}, {0.45, 0.6}, {0.7, 0.9}, {0.9, 0.1}}, 2.0);
}

TEST(StepTransferTable, OpacityIsOneMinusTransmittanceToThePowerStepOverUnit) {
    const TransferFunction tf = ramps();
    for (const double step : {0.01, 0.3, 2.0, 7.5}) {
        const StepTransferTable table(tf, step);
        double worst = 0.0;
        for (int i = 0; i <= 20000; ++i) {
            const double v = -0.1 + 1.2 * i / 20000.0;  // beyond the domain at both ends too
            const double expected = 1.0 - std::pow(1.0 - tf.opacity(v), step / tf.opacity_unit());
            EXPECT_DOUBLE_EQ(tf.opacity_for_length(v, step), expected) << v;
            worst = std::max(worst, std::abs(table.at(static_cast<float>(v)).alpha - expected));
        }
        // Float entries and interpolating the table: well under one 8-bit level.
        EXPECT_LT(worst, 2e-4) << "step " << step;
    }
}

TEST(StepTransferTable, ColourIsTheTransferFunctionsColour) {
    const TransferFunction tf = ramps();
    const StepTransferTable table(tf, 0.5);
    for (int i = 0; i <= 5000; ++i) {
        const double v = 1.1 * i / 5000.0;
        const glm::dvec3 c = tf.color(v);  // x, y, z: red, green, blue
        const StepTransferTable::Entry e = table.at(static_cast<float>(v));
        EXPECT_NEAR(e.r, c.x, 1e-4) << v;
        EXPECT_NEAR(e.g, c.y, 1e-4) << v;
        EXPECT_NEAR(e.b, c.z, 1e-4) << v;
    }
}

// Beyond the domain the lookup is the end entry's, exactly (the clamp is
// maxss/minss, not a branch); a NaN value reads the first entry, as the
// branches it replaced had it.
TEST(StepTransferTable, BeyondTheDomainIsTheEndEntryAndNaNTheFirst) {
    const StepTransferTable table(ramps(), 0.5);
    const auto same = [](const StepTransferTable::Entry& a, const StepTransferTable::Entry& b) {
        return a.r == b.r && a.g == b.g && a.b == b.b && a.alpha == b.alpha;
    };
    const StepTransferTable::Entry low = table.at(0.0f), high = table.at(1.0f);
    for (const float v : {-1e30f, -3.0f, -1e-6f, -0.0f})
        EXPECT_TRUE(same(table.at(v), low)) << v;
    for (const float v : {1.0f + 1e-6f, 2.0f, 1e30f, std::numeric_limits<float>::infinity()})
        EXPECT_TRUE(same(table.at(v), high)) << v;
    EXPECT_TRUE(same(table.at(std::numeric_limits<float>::quiet_NaN()), low));
    EXPECT_FALSE(same(low, high));
    EXPECT_NEAR(high.r, 0.3, 1e-6);  // the top entry itself, not one short of it
    EXPECT_NEAR(high.g, 1.0, 1e-6);
}

TEST(StepTransferTable, MaxAlphaIsZeroOnlyWhereEveryValueMapsToZero) {
    const StepTransferTable table(ramps(), 0.5);
    EXPECT_EQ(table.max_alpha(-5.0f, 0.19f), 0.0f);
    EXPECT_GT(table.max_alpha(0.1f, 0.25f), 0.0f);
    EXPECT_GT(table.max_alpha(0.5f, 0.5f), 0.0f);
    // Wherever the bound says zero, no value inside gives any opacity.
    int zero_ranges = 0;
    for (int a = 0; a < 120; ++a)
        for (int w = 1; w < 40; w += 3) {
            const float lo = -0.1f + 0.01f * static_cast<float>(a), hi = lo + 0.0037f * static_cast<float>(w);
            EXPECT_EQ(table.transparent(lo, hi), table.max_alpha(lo, hi) <= 0.0f) << lo << " " << hi;
            if (table.max_alpha(lo, hi) > 0.0f) continue;
            ++zero_ranges;
            for (int i = 0; i <= 64; ++i) EXPECT_EQ(table.at(lo + (hi - lo) * static_cast<float>(i) / 64.0f).alpha, 0.0f);
        }
    EXPECT_GT(zero_ranges, 100);
}

// The constant-time test against the scan, where the zero range lies inside
// the domain: ranges inside it, straddling either end, and beyond the domain.
TEST(StepTransferTable, TransparentIsMaxAlphaZeroForAZeroRangeInside) {
    const StepTransferTable table(
        TransferFunction({{0.0, glm::dvec3(1.0)}, {1.0, glm::dvec3(0.5)}}, {{0.0, 0.5}, {0.3, 0.0}, {0.6, 0.0}, {0.9, 0.4}}, 1.0),
        0.5);
    EXPECT_TRUE(table.transparent(0.35f, 0.55f));
    EXPECT_FALSE(table.transparent(0.25f, 0.4f));
    EXPECT_FALSE(table.transparent(0.5f, 0.7f));
    EXPECT_FALSE(table.transparent(-3.0f, -2.0f));  // below the domain: its first entry, opaque
    int transparent = 0;
    for (int a = 0; a < 130; ++a)
        for (int w = 0; w < 40; w += 3) {
            const float lo = -0.1f + 0.01f * static_cast<float>(a), hi = lo + 0.0051f * static_cast<float>(w);
            EXPECT_EQ(table.transparent(lo, hi), table.max_alpha(lo, hi) <= 0.0f) << lo << " " << hi;
            transparent += table.transparent(lo, hi);
        }
    EXPECT_GT(transparent, 100);
}

TEST(StepTransferTable, RefusesAStepThatIsNotPositive) {
    EXPECT_THROW(StepTransferTable(ramps(), 0.0), std::invalid_argument);
    EXPECT_THROW(StepTransferTable(ramps(), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace hexray
