// The colour legend: a bar on an opaque panel of its own along one edge,
// labels in a colour that contrasts with the panel, and a free region beside
// it where a framing camera puts the data.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/legend.h"

namespace hexray {
namespace {

const glm::vec4 background{0.1f, 0.2f, 0.3f, 1.0f};
const char* const missing_font = "/nonexistent/hexray/no-such-font.ttf";

Image filled_image(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) image.at(x, y) = background;
    return image;
}

TransferFunction rainbow() {
    return TransferFunction({{-2.0, {0.0, 0.0, 1.0}}, {1.0, {0.0, 1.0, 0.0}}, {6.0, {1.0, 0.2, 0.0}}},
                            {{-2.0, 0.0}, {6.0, 1.0}});
}

LegendOptions options_at(LegendPosition position, std::string font = missing_font, std::string title = "") {
    LegendOptions o;
    o.position = position;
    o.font = std::move(font);
    o.title = std::move(title);
    return o;
}

void expect_bar_shows(const Image& image, const TransferFunction& transfer, const LegendLayout& layout) {
    const PixelRect& b = layout.bar;
    ASSERT_GT(b.width, 0);
    for (int y = b.y; y < b.bottom(); ++y)
        for (int x = b.x; x < b.right(); ++x) {
            const glm::dvec3 expected = transfer.color(legend_bar_value(layout, transfer, layout.vertical ? y : x));
            const glm::vec4 pixel = image.at(x, y);
            ASSERT_NEAR(pixel.x, expected.x, 1e-6) << x << "," << y;
            ASSERT_NEAR(pixel.y, expected.y, 1e-6) << x << "," << y;
            ASSERT_NEAR(pixel.z, expected.z, 1e-6) << x << "," << y;
            ASSERT_EQ(pixel.w, 1.0f) << x << "," << y;
        }
}

TEST(Legend, TheBarRunsFromTheLowestColourToTheHighest) {
    const TransferFunction transfer = rainbow();
    for (LegendPosition p : {LegendPosition::right, LegendPosition::left, LegendPosition::top, LegendPosition::bottom}) {
        Image image = filled_image(320, 240);
        const LegendOptions o = options_at(p);
        draw_legend(image, transfer, o);
        const LegendLayout layout = legend_layout(320, 240, o, transfer);
        expect_bar_shows(image, transfer, layout);
        const int low = layout.vertical ? layout.bar.bottom() - 1 : layout.bar.x;
        const int high = layout.vertical ? layout.bar.y : layout.bar.right() - 1;
        EXPECT_EQ(legend_bar_value(layout, transfer, low), -2.0);
        EXPECT_EQ(legend_bar_value(layout, transfer, high), 6.0);
    }
}

// The panel is opaque and wholly painted: every pixel of it differs from the
// background and has alpha 1, whatever lay beneath (here a half-transparent
// frame); nothing outside it changes.
TEST(Legend, ThePanelIsOpaqueAndNothingOutsideItChanges) {
    const TransferFunction transfer = rainbow();
    Image image(300, 200);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 300; ++x) image.at(x, y) = {0.2f, 0.1f, 0.0f, 0.4f};
    const LegendOptions o = options_at(LegendPosition::right, "", "density");
    draw_legend(image, transfer, o);
    const LegendLayout layout = legend_layout(300, 200, o, transfer);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 300; ++x) {
            if (layout.panel.contains(x, y)) ASSERT_EQ(image.at(x, y).w, 1.0f) << x << "," << y;
            else ASSERT_EQ(image.at(x, y), glm::vec4(0.2f, 0.1f, 0.0f, 0.4f)) << x << "," << y;
        }
}

TEST(Legend, ThePanelContrastsWithTheBackground) {
    const LegendColors dark = legend_colors({0.0, 0.0, 0.0});
    const LegendColors light = legend_colors({1.0, 1.0, 1.0});
    EXPECT_EQ(dark.ink, glm::vec4(1.0f));
    EXPECT_LT(dark.panel.x, 0.05f);
    EXPECT_EQ(light.ink, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_GT(light.panel.x, 0.5f);
    EXPECT_EQ(dark.panel.w, 1.0f);
    EXPECT_EQ(light.panel.w, 1.0f);
}

// The free region and the panel do not overlap, and the free region is
// most of the image.
TEST(Legend, TheFreeRegionLeavesThePanelOut) {
    for (LegendPosition p : {LegendPosition::right, LegendPosition::left, LegendPosition::top, LegendPosition::bottom}) {
        const LegendLayout l = legend_layout(640, 480, options_at(p, "", "mach"), 8);
        const ScreenRegion free = legend_free_region(l, 640, 480);
        const bool apart = free.x1 <= l.panel.x || free.x0 >= l.panel.right() || free.y1 <= l.panel.y ||
                           free.y0 >= l.panel.bottom();
        EXPECT_TRUE(apart) << static_cast<int>(p);
        EXPECT_GT((free.x1 - free.x0) * (free.y1 - free.y0), 0.6 * 640 * 480) << static_cast<int>(p);
        EXPECT_GE(l.panel.x, 0);
        EXPECT_LE(l.panel.right(), 640);
        EXPECT_GE(l.panel.y, 0);
        EXPECT_LE(l.panel.bottom(), 480);
    }
}

TEST(Legend, SizeSetsTheBarLength) {
    LegendOptions o = options_at(LegendPosition::right);
    o.size = 0.25;
    EXPECT_EQ(legend_layout(400, 400, o).bar.height, 100);
    o.position = LegendPosition::bottom;
    EXPECT_EQ(legend_layout(400, 400, o).bar.width, 100);
}

TEST(Legend, PositionsParse) {
    EXPECT_EQ(parse_legend_position("left"), LegendPosition::left);
    EXPECT_EQ(parse_legend_position("bottom"), LegendPosition::bottom);
    EXPECT_FALSE(parse_legend_position("middle").has_value());
}

TEST(Legend, TinyImagesGetTheBarAlone) {
    const TransferFunction transfer = rainbow();
    for (auto [width, height] : {std::pair{1, 1}, {2, 9}, {16, 16}, {63, 200}}) {
        Image image = filled_image(width, height);
        draw_legend(image, transfer);
        const LegendLayout layout = legend_layout(width, height, LegendOptions{}, transfer);
        EXPECT_FALSE(layout.labels);
        EXPECT_GE(layout.panel.x, 0);
        EXPECT_LE(layout.panel.right(), width);
    }
    Image empty;
    EXPECT_NO_THROW(draw_legend(empty, transfer));
}

TEST(Legend, AMissingFontStillDrawsTheBarAndTickMarks) {
    Image image = filled_image(300, 200);
    const TransferFunction transfer = rainbow();
    const LegendOptions o = options_at(LegendPosition::right, missing_font, "title");
    EXPECT_NO_THROW(draw_legend(image, transfer, o));
    const LegendLayout layout = legend_layout(300, 200, o, transfer);
    expect_bar_shows(image, transfer, layout);
    const glm::vec4 ink = legend_colors(o.background).ink;
    for (int y : {layout.bar.bottom() - 1, layout.bar.y}) EXPECT_EQ(image.at(layout.bar.right(), y), ink) << y;
}

// Labels land inside the panel, beside the bar, in the ink colour.
TEST(Legend, LabelsDrawInsideThePanelWhenTheFontIsPresent) {
    if (!std::filesystem::exists(default_legend_font()))
        GTEST_SKIP() << "no font at " << default_legend_font() << " (Debian package fonts-dejavu-core)";
    const TransferFunction transfer = rainbow();
    for (LegendPosition p : {LegendPosition::right, LegendPosition::bottom}) {
        Image without_text = filled_image(300, 200);
        draw_legend(without_text, transfer, options_at(p, missing_font, "Mach"));
        Image with_text = filled_image(300, 200);
        draw_legend(with_text, transfer, options_at(p, "", "Mach"));
        const LegendLayout layout = legend_layout(300, 200, options_at(p, "", "Mach"), transfer);
        int changed = 0;
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 300; ++x)
                if (with_text.at(x, y) != without_text.at(x, y)) {
                    ++changed;
                    ASSERT_TRUE(layout.panel.contains(x, y)) << "a label pixel outside the panel at " << x << "," << y;
                    ASSERT_FALSE(layout.bar.contains(x, y)) << "a label over the bar at " << x << "," << y;
                }
        EXPECT_GT(changed, 60) << "the labels and title changed too few pixels";
    }
}

TEST(Legend, AConstantTransferFunctionDrawsOneColour) {
    const TransferFunction flat({{3.0, {0.5, 0.25, 1.0}}}, {{3.0, 1.0}});
    Image image = filled_image(100, 100);
    draw_legend(image, flat);
    expect_bar_shows(image, flat, legend_layout(100, 100, LegendOptions{}, flat));
}

// With a second colour field the bar shows the colour map over that field's
// values, not the opacity field's.
TEST(Legend, ASecondColourFieldsMapIsShown) {
    const TransferFunction opacity = TransferFunction::paper(0.29, 4.83);
    const TransferFunction both =
        TransferFunction::with_color_map(opacity, {{0.0, {0.0, 0.0, 1.0}}, {3.39, {1.0, 0.0, 0.0}}});
    const LegendLayout layout = legend_layout(200, 200, LegendOptions{}, both);
    EXPECT_EQ(legend_bar_value(layout, both, layout.bar.bottom() - 1), 0.0);
    EXPECT_EQ(legend_bar_value(layout, both, layout.bar.y), 3.39);
}

TEST(Legend, RoundValuesAreMultiplesOfOneTwoOrFiveTimesAPowerOfTen) {
    EXPECT_EQ(round_values_between(0.29, 4.83, 5), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
    EXPECT_EQ(round_values_between(-2.0, 6.0, 5), (std::vector<double>{0.0, 2.0, 4.0}));  // the ends are not repeated
    EXPECT_EQ(round_values_between(0.0, 1000.0, 3), (std::vector<double>{500.0}));
    const std::vector<double> tenths = round_values_between(0.0, 1.0, 11);
    ASSERT_EQ(tenths.size(), 9u);
    EXPECT_EQ(tenths[2], 3 * 0.1);  // a multiple, not a running sum
    EXPECT_TRUE(round_values_between(1.0, 1.0, 5).empty());
    EXPECT_TRUE(round_values_between(0.0, 1.0, 1).empty());
}

std::vector<std::string> labels_of(const std::vector<LegendTick>& ticks) {
    std::vector<std::string> out;
    for (const LegendTick& t : ticks) out.push_back(t.label);
    return out;
}

// ParaView's scalar bar: the range at the ends, round numbers between.
TEST(Legend, TicksLabelTheRangeAndRoundNumbersBetween) {
    const TransferFunction transfer = TransferFunction::paper(0.29, 4.83);
    const LegendLayout layout = legend_layout(512, 512, LegendOptions{}, transfer);
    const std::vector<LegendTick> ticks = legend_ticks(layout, transfer, 5);
    EXPECT_EQ(labels_of(ticks), (std::vector<std::string>{"0.29", "4.83", "1", "2", "3", "4"}));
    EXPECT_EQ(ticks[0].pixel, layout.bar.bottom() - 1);
    EXPECT_EQ(ticks[1].pixel, layout.bar.y);
    for (const LegendTick& t : ticks) EXPECT_EQ(t.pixel, ticks[0].pixel - std::lround((t.value - 0.29) / 4.54 * (layout.bar.height - 1)));
}

TEST(Legend, RoundLabelsCarryTheDigitsTheirStepNeeds) {
    const TransferFunction transfer({{0.0, {0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0}}}, {{0.0, 0.0}, {1.0, 1.0}});
    const LegendLayout layout = legend_layout(1024, 1024, LegendOptions{}, transfer);
    EXPECT_EQ(labels_of(legend_ticks(layout, transfer, 11)),
              (std::vector<std::string>{"0", "1", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9"}));
}

// On a short bar, round numbers whose labels would touch another are left
// out; the ends never are.
TEST(Legend, CrowdedLabelsAreLeftOutButNeverTheEnds) {
    const TransferFunction transfer = rainbow();
    for (LegendPosition p : {LegendPosition::right, LegendPosition::bottom}) {
        const LegendLayout layout = legend_layout(64, 64, options_at(p), transfer);
        const std::vector<LegendTick> ticks = legend_ticks(layout, transfer, 9);
        ASSERT_GE(ticks.size(), 2u);
        EXPECT_EQ(ticks[0].label, "-2");
        EXPECT_EQ(ticks[1].label, "6");
        EXPECT_LT(ticks.size(), 9u);
        for (std::size_t a = 0; a < ticks.size(); ++a)
            for (std::size_t b = a + 1; b < ticks.size(); ++b) {
                const double chars = static_cast<double>(ticks[a].label.size() + ticks[b].label.size());
                const double needed = p == LegendPosition::right ? 1.15 * layout.font_size
                                                                 : (0.33 * chars + 0.5) * layout.font_size;
                EXPECT_GE(std::abs(ticks[a].pixel - ticks[b].pixel), needed) << ticks[a].label << " " << ticks[b].label;
            }
    }
}

// Round numbers within a third of a step of an end say nothing new.
// scenes/ogrid.toml's pressure, 0.64 to 0.76 in steps of 0.05: 0.65 and 0.75
// would sit a fifth of a step from the ends' labels.
TEST(Legend, RoundNumbersBesideAnEndAreLeftOut) {
    const TransferFunction transfer({{0.64, {0.0, 0.0, 1.0}}, {0.76, {1.0, 0.0, 0.0}}}, {{0.64, 0.5}, {0.76, 0.5}});
    const LegendLayout layout = legend_layout(512, 512, LegendOptions{}, transfer);
    EXPECT_EQ(labels_of(legend_ticks(layout, transfer, 5)), (std::vector<std::string>{"0.64", "0.76", "0.7"}));
    // scenes/shells.toml's radius, 1.85 to 3.65 in steps of 0.5: 2 and 3.5 are 0.3 of a step from the ends.
    const TransferFunction radius({{1.85, {0.0, 0.0, 1.0}}, {3.65, {1.0, 0.0, 0.0}}}, {{1.85, 0.5}, {3.65, 0.5}});
    EXPECT_EQ(labels_of(legend_ticks(legend_layout(512, 512, LegendOptions{}, radius), radius, 5)),
              (std::vector<std::string>{"1.85", "3.65", "2.5", "3"}));
}

// Round numbers of a step of 100 read as 100, 200, 300 (the combustor's
// Momentum_magnitude, 0 to 382.3), not 1e+02; labels keep their integer
// part up to six digits (50000, not 5e+04).
TEST(Legend, RoundHundredsArePlainNumbers) {
    const TransferFunction momentum({{0.0, {0.0, 0.0, 1.0}}, {382.347, {1.0, 0.0, 0.0}}}, {{0.0, 0.5}, {382.347, 0.5}});
    EXPECT_EQ(labels_of(legend_ticks(legend_layout(512, 512, LegendOptions{}, momentum), momentum, 5)),
              (std::vector<std::string>{"0", "382.3", "100", "200", "300"}));
    const TransferFunction big({{0.0, {0.0, 0.0, 1.0}}, {50000.0, {1.0, 0.0, 0.0}}}, {{0.0, 0.5}, {50000.0, 0.5}});
    EXPECT_EQ(labels_of(legend_ticks(legend_layout(512, 512, LegendOptions{}, big), big, 5)),
              (std::vector<std::string>{"0", "50000", "10000", "20000", "30000", "40000"}));
}

TEST(Legend, OneTickLabelsTheMiddleAndZeroNone) {
    const LegendLayout layout = legend_layout(300, 200, LegendOptions{}, rainbow());
    const std::vector<LegendTick> one = legend_ticks(layout, rainbow(), 1);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].label, "2");
    EXPECT_TRUE(legend_ticks(layout, rainbow(), 0).empty());
}

}  // namespace
}  // namespace hexray
