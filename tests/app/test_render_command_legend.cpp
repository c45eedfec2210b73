// The legends `hexray render` draws (src/app/render_command_legend.h):
// [image]'s of the first volume and a grid surface's own, each on its side,
// a bar along the bottom shortened to clear one along the right, and the
// framed camera fitted into what both leave free.

#include <filesystem>
#include <string>

#include "app/render_command_legend.h"
#include "gtest/gtest.h"
#include "io/scene_file.h"
#include "scanline/frame.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

// The O-grid's flow with its wall coloured by pressure, no camera (framed).
const std::string kScene =
    "[image]\nwidth = 256\nheight = 256\nlegend = true\n"
    "[render]\nadaptive_tolerance = 0.0\n"
    "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:o_grid_cylinder\"\nfield = \"mach\"\n"
    "[[object]]\ntype = \"grid_surface\"\nsource = \"generate:o_grid_cylinder\"\nsurface = \"j=0\"\n"
    "field = \"pressure\"\nlegend = { position = \"bottom\", size = 1.0 }\n";

Scene scene_of(const std::string& text) {
    return read_scene(test::write_file(test::fresh_test_dir() / "s.toml", text));
}

bool overlap(const PixelRect& a, const PixelRect& b) {
    return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

TEST(RenderCommandLegend, TheVolumesAndTheSurfacesLegendsEachOnTheirSide) {
    const Scene scene = scene_of(kScene);
    const std::vector<SceneLegend> legends = scene_legends(scene);
    ASSERT_EQ(legends.size(), 2u);
    EXPECT_EQ(legends[0].options.title, "mach");
    EXPECT_EQ(legends[0].options.position, LegendPosition::right);
    EXPECT_EQ(legends[1].options.title, "pressure");
    EXPECT_EQ(legends[1].options.position, LegendPosition::bottom);
    EXPECT_LT(legends[1].options.size, 1.0) << "a full-width bar would run under the right-hand panel";
    EXPECT_LT(legends[1].options.centre, 0.5) << "moved towards the room left of that panel";
    const std::vector<LegendLayout> layouts = scene_legend_layouts(scene);
    ASSERT_EQ(layouts.size(), 2u);
    EXPECT_FALSE(overlap(layouts[0].panel, layouts[1].panel));
    EXPECT_LE(layouts[1].panel.right() + layouts[1].margin, layouts[0].panel.x) << "a margin between them";
    EXPECT_TRUE(layouts[0].vertical);
    EXPECT_FALSE(layouts[1].vertical);
}

TEST(RenderCommandLegend, ABarThatClearsTheSidePanelsStaysCentredAndWhole) {
    std::string text = kScene;
    text.replace(text.find("size = 1.0"), 10, "size = 0.2");
    text.replace(text.find("width = 256"), 11, "width = 512");
    const std::vector<SceneLegend> legends = scene_legends(scene_of(text));
    ASSERT_EQ(legends.size(), 2u);
    EXPECT_EQ(legends[1].options.centre, 0.5);
    EXPECT_EQ(legends[1].options.size, 0.2);
}

TEST(RenderCommandLegend, BothAreDrawnAndTheFramedDataStaysOutOfBoth) {
    Scene scene = scene_of(kScene);
    const std::vector<LegendLayout> layouts = scene_legend_layouts(scene);
    frame_camera(scene);
    Image image = render_frame(scene);
    for (const LegendLayout& layout : layouts)
        for (int y = layout.panel.y; y < layout.panel.bottom(); ++y)
            for (int x = layout.panel.x; x < layout.panel.right(); ++x)
                ASSERT_LT(image.at(x, y).w, 0.02f) << "data under a panel at " << x << "," << y;
    draw_scene_legends(image, scene);
    for (const LegendLayout& layout : layouts) {
        const PixelRect& bar = layout.bar;
        EXPECT_EQ(image.at(bar.x + bar.width / 2, bar.y + bar.height / 2).w, 1.0f) << "each bar is drawn";
    }
}

TEST(RenderCommandLegend, NoLegendAskedForNoneDrawn) {
    const Scene scene = scene_of(
        "[[object]]\ntype = \"grid_surface\"\nsource = \"generate:o_grid_cylinder\"\nsurface = \"j=0\"\n"
        "field = \"pressure\"\n");
    EXPECT_TRUE(scene_legends(scene).empty());
}

}  // namespace
}  // namespace hexray
