#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "composite/pixel.h"
#include "composite/transfer_function.h"

namespace hexray {
namespace {

// The tables hold at least this many entries over [domain_min, domain_max]
// (kMinTableSize in transfer_function.cpp), so neighbouring entries are at
// most h = range / (kMinEntries - 1) apart.
constexpr double kMinEntries = 4096.0;
double max_entry_spacing(const TransferFunction& tf) {
    return (tf.domain_max() - tf.domain_min()) / (kMinEntries - 1.0);
}

// Linear interpolation of table entries reproduces a linear segment exactly;
// what is left is rounding in a handful of operations on values of order 1.
constexpr double kRounding = 1e-12;

// Reference piecewise-linear interpolation, constant beyond the ends.
template <typename Point, typename Get>
double reference(const std::vector<Point>& points, double v, Get get) {
    if (v <= points.front().value) return get(points.front());
    if (v >= points.back().value) return get(points.back());
    for (std::size_t i = 1; i < points.size(); ++i)
        if (v <= points[i].value) {
            const double f = (v - points[i - 1].value) / (points[i].value - points[i - 1].value);
            return get(points[i - 1]) + f * (get(points[i]) - get(points[i - 1]));
        }
    return get(points.back());
}

// A table of spacing h interpolating a function with a kink whose slope
// changes by |Δs| errs by at most |Δs|·h/4 in the cell holding the kink (the
// chord below a "V" of unit width is farthest from it, by Δs·h·f(1−f), at
// f = 1/2), and is exact on every cell that holds no kink.
template <typename Point, typename Get>
double largest_slope_change(const std::vector<Point>& points, Get get) {
    double largest = 0.0;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        const double before = (get(points[i]) - get(points[i - 1])) / (points[i].value - points[i - 1].value);
        const double after = (get(points[i + 1]) - get(points[i])) / (points[i + 1].value - points[i].value);
        largest = std::max(largest, std::abs(after - before));
    }
    return largest;
}

const std::vector<ColorPoint> kColors = {
    {0.0, {0.0, 0.0, 0.0}}, {1.0, {1.0, 0.5, 0.0}}, {3.0, {0.0, 1.0, 1.0}}, {4.0, {0.25, 0.25, 0.75}}};
const std::vector<OpacityPoint> kOpacities = {{0.0, 0.0}, {2.0, 0.8}, {4.0, 0.2}};

TEST(TransferFunction, ColourAndOpacityAtControlPointsWithinTableResolution) {
    const TransferFunction tf(kColors, kOpacities);
    const double h = max_entry_spacing(tf);
    for (int c = 0; c < 3; ++c) {
        auto get = [c](const ColorPoint& p) { return p.color[c]; };
        const double tolerance = largest_slope_change(kColors, get) * h / 4.0 + kRounding;
        for (const ColorPoint& p : kColors)
            EXPECT_NEAR(tf.color(p.value)[c], p.color[c], tolerance) << p.value;
    }
    auto get = [](const OpacityPoint& p) { return p.opacity; };
    const double tolerance = largest_slope_change(kOpacities, get) * h / 4.0 + kRounding;
    for (const OpacityPoint& p : kOpacities)
        EXPECT_NEAR(tf.opacity(p.value), p.opacity, tolerance) << p.value;
    // The ends of the domain are table entries themselves: no kink error there.
    EXPECT_NEAR(tf.opacity(0.0), 0.0, kRounding);
    EXPECT_NEAR(tf.opacity(4.0), 0.2, kRounding);
    EXPECT_NEAR(tf.color(4.0).z, 0.75, kRounding);
}

TEST(TransferFunction, LinearBetweenControlPoints) {
    const TransferFunction tf(kColors, kOpacities);
    const double h = max_entry_spacing(tf);
    int checked = 0;
    for (double v = 0.0; v <= 4.0; v += 0.0137) {
        // More than one table entry from every control point: the table cell
        // holding v holds no kink, so the interpolation is exact but for rounding.
        bool near_kink = false;
        for (double kink : {1.0, 2.0, 3.0}) near_kink = near_kink || std::abs(v - kink) <= 2.0 * h;
        if (near_kink) continue;
        ++checked;
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(tf.color(v)[c],
                        reference(kColors, v, [c](const ColorPoint& p) { return p.color[c]; }), kRounding)
                << v;
        EXPECT_NEAR(tf.opacity(v), reference(kOpacities, v, [](const OpacityPoint& p) { return p.opacity; }),
                    kRounding)
            << v;
    }
    EXPECT_GT(checked, 250);
    // Midway between two points, by hand: opacity 0 → 0.8 over [0, 2].
    EXPECT_NEAR(tf.opacity(0.5), 0.2, kRounding);
    EXPECT_NEAR(tf.opacity(3.5), 0.35, kRounding);
    EXPECT_NEAR(tf.color(2.0).x, 0.5, kRounding);
    EXPECT_NEAR(tf.color(2.0).y, 0.75, kRounding);
    EXPECT_NEAR(tf.color(2.0).z, 0.5, kRounding);
}

TEST(TransferFunction, SteepestChangeIsPerUnitOfTheDomain) {
    // The paper preset sweeps each colour channel fully over half the domain.
    EXPECT_DOUBLE_EQ(TransferFunction::paper(0.0, 10.0).steepest_change(), 2.0);
    EXPECT_DOUBLE_EQ(TransferFunction::paper(-3.0, 500.0).steepest_change(), 2.0) << "independent of units";
    const TransferFunction flat({{0.0, glm::dvec3(0.3)}, {1.0, glm::dvec3(0.3)}}, {{0.0, 0.5}, {1.0, 0.5}});
    EXPECT_EQ(flat.steepest_change(), 0.0);
    // Opacity 0 to 0.8 over a tenth of [0, 2].
    const TransferFunction ramp({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}, {1.0, 0.0}, {1.2, 0.8}, {2.0, 0.8}});
    EXPECT_NEAR(ramp.steepest_change(), 0.8 * 2.0 / 0.2, 1e-12);
    const TransferFunction step({{0.0, glm::dvec3(0.0)}, {1.0, glm::dvec3(0.0)}, {1.0, glm::dvec3(1.0)}}, {{0.0, 1.0}});
    EXPECT_TRUE(std::isinf(step.steepest_change()));
    // M's narrow shells: far steeper than any smooth map.
    EXPECT_GT(make_shell_transfer({{3.8, 0.2, {0.0, 1.0, 0.0}, 1.0}, {1.0, 0.5, {1.0, 0.0, 0.0}, 0.5}}).steepest_change(),
              8.0);
}

TEST(TransferFunction, ControlPointsAreSortedHere) {
    std::vector<ColorPoint> colors(kColors.rbegin(), kColors.rend());
    std::vector<OpacityPoint> opacities = {{4.0, 0.2}, {0.0, 0.0}, {2.0, 0.8}};
    const TransferFunction shuffled(colors, opacities);
    const TransferFunction sorted(kColors, kOpacities);
    for (double v = -1.0; v <= 5.0; v += 0.25) {
        EXPECT_EQ(shuffled.color(v), sorted.color(v)) << v;
        EXPECT_EQ(shuffled.opacity(v), sorted.opacity(v)) << v;
    }
    EXPECT_EQ(shuffled.domain_min(), 0.0);
    EXPECT_EQ(shuffled.domain_max(), 4.0);
}

TEST(TransferFunction, ConstantBeyondTheEnds) {
    const TransferFunction tf(kColors, kOpacities);
    // Below the first point the first table entry itself; above the last, the
    // last entry reached by interpolation (a + 1·(b − a): a few ulps).
    for (double v : {-1e30, -100.0, -1.0, -1e-9}) {
        EXPECT_EQ(tf.color(v), glm::dvec3(0.0, 0.0, 0.0)) << v;
        EXPECT_EQ(tf.opacity(v), 0.0) << v;
    }
    for (double v : {4.0 + 1e-9, 5.0, 100.0, 1e30}) {
        EXPECT_DOUBLE_EQ(tf.color(v).x, 0.25) << v;
        EXPECT_DOUBLE_EQ(tf.color(v).y, 0.25) << v;
        EXPECT_DOUBLE_EQ(tf.color(v).z, 0.75) << v;
        EXPECT_DOUBLE_EQ(tf.opacity(v), 0.2) << v;
    }
    // The domain spans both lists, even when they cover different ranges.
    const TransferFunction wide({{-2.0, {1.0, 0.0, 0.0}}, {0.0, {0.0, 0.0, 1.0}}}, {{1.0, 0.1}, {3.0, 0.9}});
    EXPECT_EQ(wide.domain_min(), -2.0);
    EXPECT_EQ(wide.domain_max(), 3.0);
    EXPECT_NEAR(wide.opacity(-2.0), 0.1, kRounding);
    EXPECT_NEAR(wide.opacity(0.5), 0.1, kRounding);
    EXPECT_NEAR(wide.color(2.0).z, 1.0, kRounding);
    EXPECT_NEAR(wide.color(2.0).x, 0.0, kRounding);
}

TEST(TransferFunction, SinglePointsGiveConstants) {
    const TransferFunction tf({{5.0, {0.1, 0.2, 0.3}}}, {{5.0, 0.4}});
    for (double v : {-10.0, 5.0, 5.5, 100.0}) {
        EXPECT_NEAR(tf.color(v).x, 0.1, kRounding);
        EXPECT_NEAR(tf.color(v).y, 0.2, kRounding);
        EXPECT_NEAR(tf.color(v).z, 0.3, kRounding);
        EXPECT_NEAR(tf.opacity(v), 0.4, kRounding);
    }
}

TEST(TransferFunction, PaperIsGreenBlueRedWithOpacityRisingLinearly) {
    const double lo = -3.0, hi = 5.0, mid = 1.0;
    const TransferFunction tf = TransferFunction::paper(lo, hi);
    const double h = max_entry_spacing(tf);
    // The colour turns from green to blue to red at mid: each channel's slope
    // changes by at most 2 / (range / 2) there.
    const double kink = 2.0 / ((hi - lo) / 2.0) * h / 4.0 + kRounding;
    EXPECT_NEAR(tf.color(lo).x, 0.0, kRounding);
    EXPECT_NEAR(tf.color(lo).y, 1.0, kRounding);
    EXPECT_NEAR(tf.color(lo).z, 0.0, kRounding);
    EXPECT_NEAR(tf.color(mid).x, 0.0, kink);
    EXPECT_NEAR(tf.color(mid).y, 0.0, kink);
    EXPECT_NEAR(tf.color(mid).z, 1.0, kink);
    EXPECT_NEAR(tf.color(hi).x, 1.0, kRounding);
    EXPECT_NEAR(tf.color(hi).y, 0.0, kRounding);
    EXPECT_NEAR(tf.color(hi).z, 0.0, kRounding);
    // A quarter of the way: halfway from green to blue.
    EXPECT_NEAR(tf.color(-1.0).y, 0.5, kRounding);
    EXPECT_NEAR(tf.color(-1.0).z, 0.5, kRounding);
    EXPECT_NEAR(tf.color(3.0).x, 0.5, kRounding);
    EXPECT_NEAR(tf.color(3.0).z, 0.5, kRounding);
    // Opacity has no kink inside [lo, hi]: linear to rounding everywhere.
    for (double v = lo; v <= hi; v += 0.01) EXPECT_NEAR(tf.opacity(v), (v - lo) / (hi - lo), kRounding) << v;
    EXPECT_NEAR(tf.opacity(hi), 1.0, kRounding);
    EXPECT_EQ(tf.opacity(lo - 1.0), 0.0);
    EXPECT_DOUBLE_EQ(tf.opacity(hi + 1.0), 1.0);
    EXPECT_EQ(tf.opacity_unit(), 1.0);
    EXPECT_EQ(TransferFunction::paper(0.0, 1.0, 2.5).opacity_unit(), 2.5);
}

TEST(TransferFunction, OpacityForLengthIsTheSlabFormula) {
    // A constant opacity: every table entry is exactly 0.3, so the formula is
    // checked on an exact α; what may differ is pow's last bit and 1 − 0.3
    // not being the double nearest 0.7: a few 1e-16 on values below 1.
    const double unit = 2.5, a = 0.3;
    const TransferFunction tf({{0.0, {1.0, 1.0, 1.0}}}, {{0.0, a}, {1.0, a}}, unit);
    EXPECT_EQ(tf.opacity(0.5), a);
    constexpr double kFormula = 1e-15;
    EXPECT_NEAR(tf.opacity_for_length(0.5, unit), a,
                kFormula);  // a slab one unit thick: the table's own opacity
    EXPECT_NEAR(tf.opacity_for_length(0.5, 2.0 * unit), 1.0 - 0.7 * 0.7, kFormula);
    EXPECT_NEAR(tf.opacity_for_length(0.5, 0.5 * unit), 1.0 - std::sqrt(0.7), kFormula);
    for (double length : {0.001, 0.1, 0.37, 1.0, 4.0, 12.5})
        EXPECT_NEAR(tf.opacity_for_length(0.5, length), 1.0 - std::pow(1.0 - a, length / unit), kFormula)
            << length;
    // Not the unit-1 formula: a slab of length 1 here is 1/2.5 of a unit.
    EXPECT_GT(std::abs(tf.opacity_for_length(0.5, 1.0) - a), 0.1);
    EXPECT_EQ(tf.opacity_for_length(0.5, 0.0), 0.0);

    // Fully transparent and fully opaque stay so for any length.
    const TransferFunction ends({{0.0, {1.0, 1.0, 1.0}}}, {{0.0, 0.0}, {1.0, 1.0}}, unit);
    EXPECT_EQ(ends.opacity_for_length(-1.0, 10.0), 0.0);
    EXPECT_EQ(ends.opacity_for_length(2.0, 0.01), 1.0);
}

TEST(TransferFunction, BeerLambertSameTransparencyForAnyStep) {
    const double unit = 0.7, a = 0.45, total_length = 3.2;
    const TransferFunction tf({{0.0, {0.2, 0.6, 1.0}}}, {{0.0, a}, {1.0, a}}, unit);
    const double expected = std::pow(1.0 - a, total_length / unit);
    for (int n : {1, 10, 1000}) {
        const double step = total_length / n;
        double transparency = 1.0;
        Pixel pixel(1.0);
        for (int s = 0; s < n; ++s) {
            const double alpha = tf.opacity_for_length(0.5, step);
            transparency *= 1.0 - alpha;
            pixel.composite(tf.color(0.5), alpha);
        }
        // n products each rounded (and pow rounded n times): relative error
        // grows like n·ε ≈ 2e-13 for n = 1000; 1e-12 covers it.
        EXPECT_NEAR(transparency, expected, 1e-12) << n;
        EXPECT_NEAR(1.0 - pixel.alpha(), expected, 1e-12) << n;
        // A constant colour slab composites to colour · (1 − T).
        EXPECT_NEAR(pixel.color().y, 0.6 * (1.0 - expected), 1e-12) << n;
    }
}

TEST(TransferFunction, MaxOpacityIsZeroExactlyOverATransparentRange) {
    // Transparent below 2, rising to 1 at 3, transparent again from 6.
    const TransferFunction tf({{0.0, {1.0, 1.0, 1.0}}},
                              {{0.0, 0.0}, {2.0, 0.0}, {3.0, 1.0}, {5.0, 1.0}, {6.0, 0.0}, {10.0, 0.0}});
    const double h = max_entry_spacing(tf);
    // More than one table entry clear of the ramps, every entry involved is 0.
    EXPECT_EQ(tf.max_opacity(0.0, 2.0 - 2.0 * h), 0.0);
    EXPECT_EQ(tf.max_opacity(0.5, 1.5), 0.0);
    EXPECT_EQ(tf.max_opacity(6.0 + 2.0 * h, 10.0), 0.0);
    EXPECT_EQ(tf.max_opacity(7.0, 7.0), 0.0);
    EXPECT_EQ(tf.max_opacity(-5.0, -1.0), 0.0);  // below the domain
    EXPECT_EQ(tf.max_opacity(11.0, 50.0), 0.0);  // above it
    // Ranges reaching into the visible part are not.
    EXPECT_NEAR(tf.max_opacity(0.0, 2.5), 0.5, kRounding);
    EXPECT_NEAR(tf.max_opacity(0.0, 10.0), 1.0, kRounding);
    EXPECT_NEAR(tf.max_opacity(5.5, 9.0), 0.5, kRounding);
    EXPECT_NEAR(tf.max_opacity(4.0, 4.5), 1.0, kRounding);
}

TEST(TransferFunction, MaxOpacityCatchesANarrowSpikeInsideARange) {
    const double spike = 0.5, half_width = 1e-4;
    const TransferFunction tf(
        {{0.0, {1.0, 1.0, 1.0}}},
        {{0.0, 0.0}, {spike - half_width, 0.0}, {spike, 0.9}, {spike + half_width, 0.0}, {1.0, 0.0}});
    // Neither end of the range sees the spike; only the entries between do.
    EXPECT_EQ(tf.opacity(0.3), 0.0);
    EXPECT_EQ(tf.opacity(0.7), 0.0);
    const double m = tf.max_opacity(0.3, 0.7);
    // The map's own peak, a control point inside the range: exactly.
    EXPECT_EQ(m, 0.9);
    // The largest table opacity bounds every interpolated opacity in the range.
    double swept = 0.0;
    for (double v = 0.3; v <= 0.7; v += 1e-6) swept = std::max(swept, tf.opacity(v));
    EXPECT_GE(m, swept);
    // The table puts the closest control points about 4 entries apart (the
    // size is truncated and counts entries, not intervals: a little under 4),
    // so an entry lies within half_width / 7.8 of the peak.
    EXPECT_GE(swept, 0.9 * (1.0 - 1.0 / 7.8));
    // Beside the spike the range is clear again.
    EXPECT_EQ(tf.max_opacity(0.6, 0.9), 0.0);
    EXPECT_EQ(tf.max_opacity(0.0, 0.45), 0.0);
}

TEST(TransferFunction, ShellsAreOpaqueInsideAndTransparentOutside) {
    const TransferFunction tf =
        make_shell_transfer({{3.8, 0.2, {0.0, 1.0, 0.0}, 1.0}, {1.0, 0.5, {1.0, 0.0, 0.0}, 0.5}});
    EXPECT_NEAR(tf.domain_min(), 0.5, kRounding);
    EXPECT_NEAR(tf.domain_max(), 4.0, kRounding);
    // Inside a shell, more than one table entry clear of its edges: every entry
    // involved is the shell's own opacity, exactly.
    const double h = 1.5 * max_entry_spacing(tf);
    for (double v = 0.5 + h; v <= 1.5 - h; v += 0.01) {
        EXPECT_EQ(tf.opacity(v), 0.5) << v;
        EXPECT_NEAR(tf.color(v).x, 1.0, kRounding) << v;
        EXPECT_NEAR(tf.color(v).y, 0.0, kRounding) << v;
    }
    for (double v = 3.6 + h; v <= 4.0 - h; v += 0.01) {
        EXPECT_EQ(tf.opacity(v), 1.0) << v;
        EXPECT_NEAR(tf.color(v).y, 1.0, kRounding) << v;
    }
    // Well outside: exactly zero.
    for (double v = 1.5 + h; v <= 3.6 - h; v += 0.01) EXPECT_EQ(tf.opacity(v), 0.0) << v;
    EXPECT_EQ(tf.opacity(-10.0), 0.0);
    EXPECT_EQ(tf.opacity(0.5 - h), 0.0);
    EXPECT_EQ(tf.opacity(4.0 + 1.0), 0.0);
    EXPECT_EQ(tf.max_opacity(1.5 + h, 3.6 - h), 0.0);
    EXPECT_EQ(tf.max_opacity(0.0, 10.0), 1.0);
}

TEST(TransferFunction, NarrowShellSurvivesTabulation) {
    // Domain [0, 1]; a shell 1e-3 of it wide on either side of 0.5.
    const double width = 1e-3;
    const TransferFunction tf = make_shell_transfer({{0.05, 0.05, {1.0, 1.0, 1.0}, 0.2},
                                                     {0.5, width, {0.0, 0.0, 1.0}, 0.75},
                                                     {0.95, 0.05, {1.0, 1.0, 1.0}, 0.2}});
    EXPECT_NEAR(tf.domain_max() - tf.domain_min(), 1.0, kRounding);
    const double h = 1.5 * max_entry_spacing(tf);  // clear of the edges by more than one entry
    ASSERT_LT(2.0 * h, width);                     // the shell spans several entries
    for (double v = 0.5 - width + h; v <= 0.5 + width - h; v += width / 16.0) {
        EXPECT_EQ(tf.opacity(v), 0.75) << v;
        EXPECT_NEAR(tf.color(v).z, 1.0, kRounding) << v;
        EXPECT_NEAR(tf.color(v).x, 0.0, kRounding) << v;
    }
    EXPECT_EQ(tf.opacity(0.5 - width - h), 0.0);
    EXPECT_EQ(tf.opacity(0.5 + width + h), 0.0);
    EXPECT_EQ(tf.opacity(0.3), 0.0);
    EXPECT_EQ(tf.max_opacity(0.2, 0.8), 0.75);
    EXPECT_EQ(tf.max_opacity(0.2, 0.5 - width - h), 0.0);

    // Ten times narrower: the table grows so that control points stay about
    // 4 entries apart (entries about thin / 2 apart), so the entries
    // either side of the shell's value both hold its opacity.
    const double thin = 1e-4;
    const TransferFunction narrower = make_shell_transfer({{0.05, 0.05, {1.0, 1.0, 1.0}, 0.2},
                                                           {0.5, thin, {0.0, 0.0, 1.0}, 0.75},
                                                           {0.95, 0.05, {1.0, 1.0, 1.0}, 0.2}});
    EXPECT_EQ(narrower.opacity(0.5), 0.75);
    EXPECT_EQ(narrower.max_opacity(0.3, 0.7), 0.75);
    EXPECT_EQ(narrower.opacity(0.5 - 2.0 * thin), 0.0);
    EXPECT_EQ(narrower.opacity(0.5 + 2.0 * thin), 0.0);
}

TEST(TransferFunction, OverlappingShellsThrow) {
    EXPECT_THROW(make_shell_transfer({{1.0, 0.5, {1.0, 1.0, 1.0}, 1.0}, {1.8, 0.5, {1.0, 1.0, 1.0}, 1.0}}),
                 std::invalid_argument);
    // In either order, and one inside another.
    EXPECT_THROW(make_shell_transfer({{1.8, 0.5, {1.0, 1.0, 1.0}, 1.0}, {1.0, 0.5, {1.0, 1.0, 1.0}, 1.0}}),
                 std::invalid_argument);
    EXPECT_THROW(make_shell_transfer({{1.0, 2.0, {1.0, 1.0, 1.0}, 1.0}, {1.5, 0.1, {1.0, 1.0, 1.0}, 1.0}}),
                 std::invalid_argument);
    // A wide shell reaching over its neighbour's neighbour.
    EXPECT_THROW(make_shell_transfer({{0.0, 1.0, {1.0, 1.0, 1.0}, 1.0},
                                      {3.0, 1.0, {1.0, 1.0, 1.0}, 1.0},
                                      {10.0, 9.5, {1.0, 1.0, 1.0}, 1.0}}),
                 std::invalid_argument);
    EXPECT_NO_THROW(
        make_shell_transfer({{1.0, 0.4, {1.0, 1.0, 1.0}, 1.0}, {2.0, 0.4, {1.0, 1.0, 1.0}, 1.0}}));
}

TEST(TransferFunction, InvalidInputsThrow) {
    const std::vector<ColorPoint> colors = {{0.0, {1.0, 1.0, 1.0}}};
    const std::vector<OpacityPoint> opacities = {{0.0, 0.5}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(TransferFunction({}, opacities), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {}), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {{0.0, 1.5}}), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {{0.0, -0.1}}), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {{0.0, nan}}), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {{nan, 0.5}}), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, {{inf, 0.5}}), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{nan, {1.0, 1.0, 1.0}}}, opacities), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{-inf, {1.0, 1.0, 1.0}}}, opacities), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, opacities, 0.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, opacities, -1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, opacities, nan), std::invalid_argument);
    EXPECT_THROW(TransferFunction(colors, opacities, inf), std::invalid_argument);
    EXPECT_NO_THROW(TransferFunction(colors, {{0.0, 0.0}, {1.0, 1.0}}));  // the bounds themselves are fine

    EXPECT_THROW(TransferFunction::paper(1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction::paper(2.0, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction::paper(nan, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction::paper(0.0, inf), std::invalid_argument);
    EXPECT_THROW(TransferFunction::paper(0.0, 1.0, 0.0), std::invalid_argument);

    EXPECT_THROW(make_shell_transfer({}), std::invalid_argument);
    EXPECT_THROW(make_shell_transfer({{1.0, 0.0, {1.0, 1.0, 1.0}, 1.0}}), std::invalid_argument);
    EXPECT_THROW(make_shell_transfer({{1.0, -0.1, {1.0, 1.0, 1.0}, 1.0}}), std::invalid_argument);
    EXPECT_THROW(make_shell_transfer({{1.0, 0.1, {1.0, 1.0, 1.0}, 1.5}}), std::invalid_argument);
    EXPECT_THROW(make_shell_transfer({{1.0, 0.1, {1.0, 1.0, 1.0}, 1.0}}, -2.0), std::invalid_argument);
}

TEST(TransferFunction, MaxOpacityIsNeverBelowTheTableOverTheRange) {
    // Against the table scanned finely: never below it (what decides that a
    // stretch is invisible must not hide a visible one), and at most the
    // table's rounding of the map above it.
    const TransferFunction tf({{0.0, glm::dvec3(1.0)}},
                              {{0.0, 0.0}, {2.0, 0.0}, {3.0, 0.8}, {3.5, 0.2}, {5.0, 1.0}, {6.0, 0.0}, {10.0, 0.0}});
    for (double lo = -1.0; lo < 11.0; lo += 0.37)
        for (double hi = lo; hi < 11.0; hi += 0.53) {
            double scanned = 0.0;
            for (int i = 0; i <= 2000; ++i) scanned = std::max(scanned, tf.opacity(lo + (hi - lo) * i / 2000.0));
            EXPECT_GE(tf.max_opacity(lo, hi), scanned - kRounding) << lo << " " << hi;
            EXPECT_LE(tf.max_opacity(lo, hi), scanned + 2e-3) << lo << " " << hi;
        }
}

}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

// A second colour field keeps its own colour map and range: colour is looked
// up in the colour field's values, opacity in the opacity field's.
TEST(TransferFunction, ASecondFieldsColourMapKeepsItsOwnDomain) {
    const TransferFunction opacity = TransferFunction::paper(0.29, 4.83);
    const TransferFunction both =
        TransferFunction::with_color_map(opacity, {{0.0, {0.0, 0.0, 1.0}}, {3.39, {1.0, 0.0, 0.0}}});
    EXPECT_TRUE(both.colors_a_second_field());
    EXPECT_FALSE(opacity.colors_a_second_field());
    EXPECT_DOUBLE_EQ(both.color_domain_min(), 0.0);
    EXPECT_DOUBLE_EQ(both.color_domain_max(), 3.39);
    EXPECT_DOUBLE_EQ(both.domain_min(), 0.29);
    EXPECT_DOUBLE_EQ(both.domain_max(), 4.83);
    EXPECT_NEAR(both.color(1.695).x, 0.5, 1e-9);
    EXPECT_NEAR(both.color(1.695).z, 0.5, 1e-9);
    EXPECT_NEAR(both.opacity(0.29 + 0.25 * (4.83 - 0.29)), 0.25, 1e-9);
    // Only the opacity map's control points break a segment, and set the
    // value resolution (the colour field's values are another quantity).
    std::vector<double> splits;
    both.control_values_between(-10.0, 10.0, splits);
    EXPECT_EQ(splits, (std::vector<double>{0.29, 4.83}));
    EXPECT_DOUBLE_EQ(both.value_resolution(), 4.83 - 0.29);
}

TEST(TransferFunction, OneFieldsColourDomainIsItsColourMapsSpan) {
    const TransferFunction tf({{1.0, {0.0, 0.0, 0.0}}, {2.0, {1.0, 1.0, 1.0}}}, {{0.0, 0.0}, {5.0, 1.0}});
    EXPECT_EQ(tf.color_domain_min(), 1.0);
    EXPECT_EQ(tf.color_domain_max(), 2.0);
    EXPECT_EQ(tf.domain_min(), 0.0);
    EXPECT_EQ(tf.domain_max(), 5.0);
    EXPECT_NEAR(tf.color(1.5).x, 0.5, 1e-9);
    EXPECT_NEAR(tf.opacity(2.5), 0.5, 1e-9);
}

TEST(TransferFunction, TheTwoValueOnPieceFormsAreTheOneValueFormsBitForBit) {
    // segment_integral asks for both ends of a piece with one search; each
    // value must be what the one-value form gives, at steps (the shells'
    // edges), beyond the ends and inside pieces, so pre-integrated images
    // do not move.
    const TransferFunction smooth(kColors, kOpacities);
    const TransferFunction shells =
        make_shell_transfer({{3.8, 0.2, {0.0, 1.0, 0.0}, 1.0}, {1.0, 0.5, {1.0, 0.0, 0.0}, 0.5}});
    for (const TransferFunction* tf : {&smooth, &shells}) {
        const double lo = tf->domain_min(), hi = tf->domain_max(), span = hi - lo;
        for (int i = -3; i <= 43; ++i) {
            const double inside = lo + span * i / 40.0;
            for (const double a : {inside - 0.013 * span, inside, inside + 0.021 * span})
                for (const double b : {inside - 0.007 * span, inside + 0.011 * span}) {
                    const auto opacities = tf->opacity_on_piece(a, b, inside);
                    EXPECT_EQ(opacities[0], tf->opacity_on_piece(a, inside)) << a << " in " << inside;
                    EXPECT_EQ(opacities[1], tf->opacity_on_piece(b, inside)) << b << " in " << inside;
                    const auto colors = tf->color_on_piece(a, b, inside);
                    EXPECT_EQ(colors[0], tf->color_on_piece(a, inside)) << a << " in " << inside;
                    EXPECT_EQ(colors[1], tf->color_on_piece(b, inside)) << b << " in " << inside;
                }
        }
    }
}

}  // namespace
}  // namespace hexray

namespace hexray {

TEST(TransferFunction, HasControlValueBetweenIsWhetherTheListWouldHoldAny) {
    const TransferFunction paper = TransferFunction::paper(0.2, 1.8);
    const TransferFunction shells = make_shell_transfer({{0.5, 0.05, {1.0, 0.0, 0.0}, 0.5}, {1.0, 0.1, {0.0, 1.0, 0.0}, 1.0}});
    const TransferFunction second = TransferFunction::with_color_map(paper, {{-3.0, {0.0, 0.0, 0.0}}, {0.7, {1.0, 1.0, 1.0}}});
    std::vector<double> splits;
    int with = 0, without = 0;
    for (const TransferFunction* tf : {&paper, &shells, &second}) {
        // Ends on and between the control values, both orders, empty ranges.
        std::vector<double> ends{-4.0, 0.0, 0.2, 0.45, 0.5, 0.55, 0.7, 0.9, 1.0, 1.1, 1.8, 2.5};
        for (double e : std::vector<double>(ends)) {
            ends.push_back(std::nextafter(e, -10.0));
            ends.push_back(std::nextafter(e, 10.0));
        }
        for (double lo : ends)
            for (double hi : ends) {
                tf->control_values_between(lo, hi, splits);
                ASSERT_EQ(tf->has_control_value_between(lo, hi), !splits.empty()) << lo << " " << hi;
                (splits.empty() ? without : with) += 1;
            }
    }
    EXPECT_GT(with, 100);
    EXPECT_GT(without, 100);
    // The second field's colour points (-3, 0.7) break nothing.
    EXPECT_FALSE(second.has_control_value_between(0.6, 0.8));
    EXPECT_TRUE(paper.has_control_value_between(0.9, 1.1));  // the colour map's middle, 1.0
    EXPECT_FALSE(paper.has_control_value_between(1.0, 1.0));
    EXPECT_FALSE(paper.has_control_value_between(std::nan(""), 1.5));
}

}  // namespace hexray
