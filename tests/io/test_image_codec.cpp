// io/image_codec.h: the two image modules. libhexray_png.so's PNG files read
// back the same through OpenImageIO (what other tools see), and its
// FreeType lettering places a string's ink where the alignment asks.

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "io/image_codec.h"
#include "io/image_file.h"
#include "io/legend.h"  // default_legend_font

#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

TEST(ImageCodec, PngsReadTheSameThroughOpenImageIo) {
    const fs::path path = test::fresh_test_dir() / "p.png";
    Image frame(7, 2);
    for (int x = 0; x < 7; ++x) {
        const float a = x / 6.0f;
        frame.at(x, 0) = {0.5f * a, 0.2f * a, 0.9f * a, a};
        frame.at(x, 1) = {x / 6.0f, 1.0f - x / 6.0f, 0.03f, 1.0f};
    }
    write_image(path, frame);
    const ImageCodec& oiio = image_codec_for("any.exr");
    ASSERT_NE(&oiio, &image_codec_for(path.string())) << "PNG goes through its own module";
    Image by_oiio;
    ASSERT_EQ(oiio.read(path.string(), by_oiio, /*decode=*/false), "");
    const Image ours = read_stored_image(path);
    ASSERT_EQ(by_oiio.width(), 7);
    ASSERT_EQ(by_oiio.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 7; ++x)
            for (int c = 0; c < 4; ++c)  // the same byte (the two scale it to [0, 1] a float step apart)
                EXPECT_EQ(std::lround(by_oiio.at(x, y)[c] * 255.0f), std::lround(ours.at(x, y)[c] * 255.0f))
                    << x << "," << y << " channel " << c;
    std::string space;
    ASSERT_EQ(oiio.color_space(path.string(), space), "");
    EXPECT_EQ(space, "sRGB");
}

struct InkBox {
    int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
};

InkBox ink_of(const Image& image) {
    InkBox box;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.at(x, y).w > 0.0f) {
                box.x0 = std::min(box.x0, x);
                box.x1 = std::max(box.x1, x + 1);
                box.y0 = std::min(box.y0, y);
                box.y1 = std::max(box.y1, y + 1);
            }
    return box;
}

class Lettering : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_regular_file(default_legend_font())) GTEST_SKIP() << "skipped: no font at " << default_legend_font();
        style.font = default_legend_font();
        style.size = 20;
    }
    InkBox draw(const std::string& text, TextAlignX ax, TextAlignY ay) {
        Image image(120, 80);
        style.align_x = ax;
        style.align_y = ay;
        EXPECT_TRUE(text_codec().draw_text(image, 60, 40, text, style));
        return ink_of(image);
    }
    TextStyle style;
};

TEST_F(Lettering, CentreAlignmentCentresTheInk) {
    const InkBox box = draw("0.25", TextAlignX::center, TextAlignY::center);
    ASSERT_LT(box.x0, box.x1);
    EXPECT_NEAR((box.x0 + box.x1) / 2.0, 60.0, 1.0);
    EXPECT_NEAR((box.y0 + box.y1) / 2.0, 40.0, 1.0);
    EXPECT_GT(box.y1 - box.y0, 10) << "a 20-pixel font's digits are over half its size tall";
    EXPECT_LT(box.y1 - box.y0, 20);
}

TEST_F(Lettering, EdgeAlignmentsPutTheInkBesideThePoint) {
    const InkBox left_top = draw("42", TextAlignX::left, TextAlignY::top);
    EXPECT_NEAR(left_top.x0, 60, 2) << "the pen starts at x; the glyph's side bearing is small";
    EXPECT_EQ(left_top.y0, 40);
    const InkBox right_bottom = draw("42", TextAlignX::right, TextAlignY::bottom);
    EXPECT_EQ(right_bottom.x1, 60);
    EXPECT_EQ(right_bottom.y1, 40);
    const InkBox baseline = draw("42", TextAlignX::left, TextAlignY::baseline);
    EXPECT_EQ(baseline.y1, 40) << "digits sit on the baseline";
}

TEST_F(Lettering, InkIsTheStylesColourAtFullCoverage) {
    style.color[0] = 1.0f;
    style.color[1] = 0.5f;
    style.color[2] = 0.0f;
    Image image(120, 80);
    style.align_x = TextAlignX::center;
    style.align_y = TextAlignY::center;
    ASSERT_TRUE(text_codec().draw_text(image, 60, 40, "I", style));
    float strongest = 0.0f;
    glm::vec4 core(0.0f);
    for (int y = 0; y < 80; ++y)
        for (int x = 0; x < 120; ++x)
            if (image.at(x, y).w > strongest) strongest = image.at(x, y).w, core = image.at(x, y);
    EXPECT_EQ(strongest, 1.0f) << "an I's stem covers whole pixels";
    EXPECT_EQ(core, glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
}

TEST_F(Lettering, AMissingFontIsRefused) {
    style.font = "/no/such/font.ttf";
    Image image(10, 10);
    EXPECT_FALSE(text_codec().draw_text(image, 5, 5, "x", style));
}

}  // namespace
}  // namespace hexray
