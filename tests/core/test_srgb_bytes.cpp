// core/srgb_bytes.h: the table's codes are the formula's, bit for bit.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/srgb_bytes.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

TEST(SrgbBytes, EachStepIsWhereTheFormulasCodeChanges) {
    const SrgbBytes& table = SrgbBytes::table();
    for (int code = 1; code <= 255; ++code) {
        const double step = table.step(code);
        const double before = std::nextafter(step, 0.0);
        EXPECT_EQ(srgb_byte_by_formula(step), code) << code;
        EXPECT_EQ(srgb_byte_by_formula(before), code - 1) << code;
        EXPECT_EQ(table.encode(step), code) << code;
        EXPECT_EQ(table.encode(before), code - 1) << code;
    }
}

TEST(SrgbBytes, EveryFloatInAnEvenSweepOfTheUnitIntervalGetsTheFormulasCode) {
    // Every 61st float from 0 to 1 (about 17 million; the frame's colours
    // are floats, divided by alpha in double), and doubles between them.
    const SrgbBytes& table = SrgbBytes::table();
    std::uint32_t one_bits;
    const float one = 1.0f;
    std::memcpy(&one_bits, &one, sizeof one);
    int wrong = 0;
    for (std::uint32_t bits = 0; bits <= one_bits; bits += 61) {
        float f;
        std::memcpy(&f, &bits, sizeof f);
        const double v = f, between = v * (1.0 + 0x1p-30);
        wrong += table.encode(v) != srgb_byte_by_formula(v);
        wrong += table.encode(between) != srgb_byte_by_formula(between);
    }
    EXPECT_EQ(wrong, 0);
}

TEST(SrgbBytes, OutOfRangeAndNonFiniteValues) {
    const SrgbBytes& table = SrgbBytes::table();
    EXPECT_EQ(table.encode(-0.5), 0);
    EXPECT_EQ(table.encode(-0.0), 0);
    EXPECT_EQ(table.encode(0.0), 0);
    EXPECT_EQ(table.encode(1.0), 255);
    EXPECT_EQ(table.encode(7.0), 255);
    EXPECT_EQ(table.encode(std::numeric_limits<double>::infinity()), 255);
    EXPECT_EQ(table.encode(-std::numeric_limits<double>::infinity()), 0);
    EXPECT_EQ(table.encode(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(table.encode(0.5), srgb_byte_by_formula(0.5));
    EXPECT_EQ(table.encode(0.5), 188);  // 1.055 · 0.5^(1/2.4) − 0.055 = 0.7354, · 255 = 187.52
}

}  // namespace
}  // namespace hexray
