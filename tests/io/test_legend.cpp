#include <gtest/gtest.h>

#include <filesystem>

#include "io/legend.h"

namespace hexray {
namespace {

const glm::vec4 background{0.1f, 0.2f, 0.3f, 0.4f};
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

void expect_bar_shows(const Image& image, const TransferFunction& transfer) {
    const LegendLayout layout = legend_layout(image.width(), image.height());
    for (int y = layout.bar_top; y <= layout.bar_bottom(); ++y) {
        const glm::dvec3 expected = transfer.color(legend_bar_value(layout, transfer, y));
        for (int x = layout.bar_left; x < layout.bar_left + layout.bar_width; ++x) {
            const glm::vec4 pixel = image.at(x, y);
            ASSERT_NEAR(pixel.x, expected.x, 1e-6) << x << "," << y;
            ASSERT_NEAR(pixel.y, expected.y, 1e-6) << x << "," << y;
            ASSERT_NEAR(pixel.z, expected.z, 1e-6) << x << "," << y;
            ASSERT_EQ(pixel.w, 1.0f) << x << "," << y;
        }
    }
}

/// Pixels for which `outside(x, y)` holds still show the background.
template <typename Predicate>
void expect_untouched(const Image& image, Predicate outside) {
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (outside(x, y)) {
                ASSERT_EQ(image.at(x, y), background) << x << "," << y;
            }
}

TEST(Legend, LayoutIsAVerticalBarAlongTheRightEdge) {
    const LegendLayout layout = legend_layout(500, 400);
    EXPECT_EQ(layout.bar_height, 240);
    EXPECT_EQ(layout.bar_width, 20);
    EXPECT_EQ(layout.bar_top, 80);
    EXPECT_EQ(layout.bar_bottom(), 319);
    EXPECT_GT(layout.bar_left, 450);
    EXPECT_LT(layout.bar_left + layout.bar_width, 500);
    EXPECT_TRUE(layout.labels);
    EXPECT_EQ(legend_layout(40, 400).bar_width, 3);  // at least a few pixels
    EXPECT_FALSE(legend_layout(63, 400).labels);
    EXPECT_FALSE(legend_layout(400, 63).labels);
}

TEST(Legend, BarRunsFromDomainMinAtTheBottomToDomainMaxAtTheTop) {
    const TransferFunction transfer = rainbow();
    const LegendLayout layout = legend_layout(320, 240);
    EXPECT_EQ(legend_bar_value(layout, transfer, layout.bar_bottom()), -2.0);
    EXPECT_EQ(legend_bar_value(layout, transfer, layout.bar_top), 6.0);
    const int middle = layout.bar_bottom() - (layout.bar_height - 1) / 2;
    EXPECT_NEAR(legend_bar_value(layout, transfer, middle), 2.0, 8.0 / (layout.bar_height - 1));

    Image image = filled_image(320, 240);
    draw_legend(image, transfer, {"pressure", 5, ""});
    expect_bar_shows(image, transfer);
    const glm::vec4 bottom = image.at(layout.bar_left, layout.bar_bottom());
    const glm::vec4 top = image.at(layout.bar_left + layout.bar_width - 1, layout.bar_top);
    EXPECT_EQ(bottom, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_NEAR(top.x, 1.0f, 1e-6);
    EXPECT_NEAR(top.y, 0.2f, 1e-6);
    EXPECT_NEAR(top.z, 0.0f, 1e-6);
}

TEST(Legend, PixelsAwayFromTheBarAreUntouched) {
    Image image = filled_image(400, 300);
    draw_legend(image, TransferFunction::paper(0.0, 1.0), {"a title", 5, ""});
    const LegendLayout layout = legend_layout(400, 300);
    expect_untouched(image, [&](int x, int y) {
        return x < 200 || x >= layout.bar_left + layout.bar_width + 2 || y < layout.bar_top - 30 ||
               y > layout.bar_bottom() + 20;
    });
}

TEST(Legend, TinyImagesGetTheBarAlone) {
    const TransferFunction transfer = rainbow();
    for (const auto& [width, height] : std::vector<std::pair<int, int>>{
             {1, 1}, {2, 5}, {5, 2}, {3, 3}, {10, 10}, {63, 63}, {63, 200}, {200, 63}}) {
        Image image = filled_image(width, height);
        draw_legend(image, transfer, {"title", 5, ""});
        expect_bar_shows(image, transfer);
        const LegendLayout layout = legend_layout(width, height);
        EXPECT_GE(layout.bar_left, 0);
        EXPECT_LE(layout.bar_left + layout.bar_width, width);
        expect_untouched(image, [&](int x, int y) { return !layout.contains(x, y); });
    }
    Image empty;
    EXPECT_NO_THROW(draw_legend(empty, transfer));
}

TEST(Legend, AMissingFontStillDrawsTheBarAndTickMarks) {
    Image image = filled_image(300, 200);
    const TransferFunction transfer = rainbow();
    EXPECT_NO_THROW(draw_legend(image, transfer, {"title", 3, missing_font}));
    expect_bar_shows(image, transfer);
    const LegendLayout layout = legend_layout(300, 200);
    const int middle = layout.bar_bottom() - static_cast<int>(std::lround((layout.bar_height - 1) * 0.5));
    for (int y : {layout.bar_bottom(), middle, layout.bar_top})
        EXPECT_EQ(image.at(layout.bar_left - 1, y), glm::vec4(1.0f)) << "tick mark at row " << y;
    expect_untouched(image, [&](int x, int y) {
        return !layout.contains(x, y) && !(x >= layout.bar_left - 6 && x < layout.bar_left);
    });
}

TEST(Legend, LabelsDrawNearTheBarWhenTheFontIsPresent) {
    if (!std::filesystem::exists(default_legend_font()))
        GTEST_SKIP() << "no font at " << default_legend_font() << " (Debian package fonts-dejavu-core)";
    const TransferFunction transfer = rainbow();
    Image without_text = filled_image(300, 200);
    draw_legend(without_text, transfer, {"", 5, missing_font});
    Image with_text = filled_image(300, 200);
    draw_legend(with_text, transfer, {"", 5, ""});
    expect_bar_shows(with_text, transfer);

    const LegendLayout layout = legend_layout(300, 200);
    int changed = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < layout.bar_left; ++x)
            if (with_text.at(x, y) != without_text.at(x, y)) {
                ++changed;
                EXPECT_GT(x, layout.bar_left - 100) << "a label pixel far from the bar at " << x << "," << y;
            }
    EXPECT_GT(changed, 20) << "the labels changed too few pixels";

    Image titled = filled_image(300, 200);
    draw_legend(titled, transfer, {"Mach", 5, ""});
    int title_pixels = 0;
    for (int y = 0; y < layout.bar_top - 5; ++y)
        for (int x = 0; x < 300; ++x) title_pixels += titled.at(x, y) != with_text.at(x, y) ? 1 : 0;
    EXPECT_GT(title_pixels, 10) << "the title drew too few pixels above the bar";
}

TEST(Legend, AConstantTransferFunctionDrawsOneColour) {
    const TransferFunction flat({{3.0, {0.5, 0.25, 1.0}}}, {{3.0, 1.0}});
    Image image = filled_image(100, 100);
    draw_legend(image, flat);
    expect_bar_shows(image, flat);
}

}  // namespace
}  // namespace hexray
