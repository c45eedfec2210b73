// Issue 12's scene keys: [image] transparent_background and the legend
// table, [camera] view / azimuth / elevation / zoom instead of an eye,
// colour presets, color_transfer, and one default range across the blocks of
// a multi-block grid.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/scene_description.h"
#include "io/scene_file.h"
#include "primitives/curvilinear_volume.h"
#include "primitives/rectilinear_volume.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path write(const std::string& text) {
    const fs::path dir = test::fresh_test_dir();
    fs::create_directories(dir);
    std::ofstream(dir / "s.toml") << text;
    return dir / "s.toml";
}

std::string error_of(const std::string& text) {
    try {
        read_scene(write(text));
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

const std::string kVolume = "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:linear\"\ndims = [5, 5, 5]\n";

TEST(ViewAndColourKeys, ImageKeys) {
    const Scene plain = read_scene(write(kVolume));
    EXPECT_FALSE(plain.image.transparent_background);
    EXPECT_FALSE(plain.image.legend);
    const Scene s = read_scene(write("[image]\ntransparent_background = true\n"
                                     "legend = { position = \"bottom\", size = 0.3, title = \"rho\" }\n" + kVolume));
    EXPECT_TRUE(s.image.transparent_background);
    EXPECT_TRUE(s.image.legend);
    EXPECT_EQ(s.image.legend_position, "bottom");
    EXPECT_EQ(s.image.legend_size, 0.3);
    EXPECT_EQ(s.image.legend_title, "rho");
    EXPECT_TRUE(read_scene(write("[image]\nlegend = true\n" + kVolume)).image.legend);
    EXPECT_THAT(error_of("[image]\nlegend = { position = \"middle\" }\n"), HasSubstr("\"right\", \"left\""));
    EXPECT_THAT(error_of("[image]\nlegend = { size = 2.0 }\n"), HasSubstr("size"));
}

TEST(ViewAndColourKeys, CameraFramesUnlessAnEyeIsGiven) {
    EXPECT_TRUE(read_scene(write(kVolume)).framing.has_value()) << "no [camera]";
    EXPECT_TRUE(read_scene(write("[camera]\nfov = 20.0\n" + kVolume)).framing.has_value());
    EXPECT_FALSE(read_scene(write("[camera]\neye = [0.0, 0.0, 5.0]\n" + kVolume)).framing.has_value());
    const Scene s = read_scene(write("[camera]\nview = \"+x\"\nazimuth = 10.0\nelevation = 20.0\nzoom = 1.5\n" + kVolume));
    ASSERT_TRUE(s.framing.has_value());
    EXPECT_EQ(s.framing->view, "+x");
    EXPECT_EQ(s.framing->azimuth, 10.0);
    EXPECT_EQ(s.framing->elevation, 20.0);
    EXPECT_EQ(s.framing->zoom, 1.5);
    EXPECT_THAT(error_of("[camera]\nview = \"top\"\n"), HasSubstr("\"iso\", \"+x\""));
    EXPECT_THAT(error_of("[camera]\nzoom = 0.0\n"), HasSubstr("zoom"));
    EXPECT_THAT(error_of("[camera]\neye = [0.0, 0.0, 5.0]\nview = \"iso\"\n"), HasSubstr("'view'"));
}

TEST(ViewAndColourKeys, PresetsByName) {
    const Scene s = read_scene(write(kVolume + "transfer = { preset = \"grayscale\" }\n"));
    const auto& t = dynamic_cast<const RectilinearVolume&>(*s.objects.at(0)).style().transfer;
    EXPECT_EQ(t.color(t.color_domain_max()), glm::dvec3(1.0));
    EXPECT_NEAR(t.color(0.5 * (t.color_domain_min() + t.color_domain_max())).x, 0.214041, 2e-4) << "sRGB 0.5, decoded";
    EXPECT_THAT(error_of(kVolume + "transfer = { preset = \"rainbow\" }\n"), HasSubstr("\"viridis\""));
}

// The two-block blunt fin subsample: block 0's density runs
// 0.29–4.83 and block 1's 0.199–3.18; both get the grid's 0.199–4.83.
TEST(ViewAndColourKeys, OneDefaultRangeAcrossTheBlocks) {
    const fs::path data = fs::path(HEXRAY_SHARED_DATA) / "vtk_multiblock_test";
    if (!fs::exists(data / "multi-bin.xyz")) GTEST_SKIP() << "no shared data at " << data;
    const Scene s = read_scene(write("[[object]]\ntype = \"curvilinear_volume\"\ngrid = \"" +
                                     (data / "multi-bin.xyz").string() + "\"\nsolution = \"" +
                                     (data / "multi-bin.q").string() + "\"\nfield = \"density\"\n"));
    ASSERT_EQ(s.objects.size(), 2u);
    const auto& b0 = dynamic_cast<const CurvilinearVolume&>(*s.objects[0]).style().transfer;
    const auto& b1 = dynamic_cast<const CurvilinearVolume&>(*s.objects[1]).style().transfer;
    EXPECT_EQ(b0.color_domain_min(), b1.color_domain_min());
    EXPECT_EQ(b0.color_domain_max(), b1.color_domain_max());
    EXPECT_NEAR(b0.color_domain_min(), 0.199, 1e-3);
    EXPECT_NEAR(b0.color_domain_max(), 4.83, 1e-2);
}

// The colour field has its own map and range: by default the transfer
// function's colours over the colour field's range; or color_transfer's.
TEST(ViewAndColourKeys, TheColourFieldHasItsOwnMapAndRange) {
    const std::string grid = "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:o_grid_cylinder\"\n"
                             "field = \"density\"\ncolor_field = \"mach\"\n";
    const Scene s = read_scene(write(grid));
    const auto& volume = dynamic_cast<const CurvilinearVolume&>(*s.objects.at(0));
    const auto& t = volume.style().transfer;
    EXPECT_TRUE(t.colors_a_second_field());
    EXPECT_EQ(volume.style().colors_field, "mach");
    EXPECT_NEAR(t.color_domain_min(), 0.0, 0.05) << "the Mach number's range, not the density's";
    EXPECT_LT(t.color_domain_max(), 1.0);
    EXPECT_GT(t.domain_min(), 0.5) << "opacity still over the density's range";
    const Scene own = read_scene(write(grid + "color_transfer = { preset = \"jet\", range = [0.0, 2.0] }\n"));
    const auto& o = dynamic_cast<const CurvilinearVolume&>(*own.objects.at(0)).style().transfer;
    EXPECT_EQ(o.color_domain_min(), 0.0);
    EXPECT_EQ(o.color_domain_max(), 2.0);
    EXPECT_NEAR(o.color(2.0).x, 0.2140411, 2e-4) << "jet's dark red, sRGB 0.5 decoded";
    EXPECT_THAT(error_of(kVolume + "color_transfer = { preset = \"jet\" }\n"), HasSubstr("color_field"));
}

// --print-scene writes the framing and legend keys back, and what it writes
// reads back (a volume without isosurfaces prints `isosurfaces = []`).
TEST(ViewAndColourKeys, ThePrintedDemoReadsBack) {
    const fs::path demo = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "demo.toml";
    const std::string printed = print_scene(parse_scene(demo));
    EXPECT_THAT(printed, HasSubstr("view = '-z'"));
    EXPECT_THAT(printed, HasSubstr("legend = { position = 'right'"));
    const Scene again = read_scene(write(printed));
    ASSERT_TRUE(again.framing.has_value());
    EXPECT_EQ(again.framing->zoom, 2.6);
    EXPECT_EQ(again.image.legend_title, "Mach number");
    EXPECT_EQ(again.objects.size(), 2u);
}

// A scene without [[light]] gets the headlight that follows the framed
// camera; printed back, it must still (not a light fixed where the camera
// was before framing).
TEST(ViewAndColourKeys, ThePrintedDefaultLightsStayDefault) {
    const fs::path scene = write("[camera]\nview = \"+x\"\n[[object]]\ntype = \"mesh\"\nshape = \"box\"\n");
    const std::string printed = print_scene(parse_scene(scene));
    EXPECT_THAT(printed, Not(HasSubstr("type = 'directional'")));
    EXPECT_THAT(printed, HasSubstr("# no [[light]]: a headlight along the view and an ambient light, intensities 0.85 0.15"));
    EXPECT_TRUE(read_scene(write(printed)).default_lights);
}

}  // namespace
}  // namespace hexray
