// `type = "grid_surface"` in a scene (src/io/grid_surface_reader.cpp): the
// O-grid's cylinder wall picked by index, alone and inside its volume.

#include <filesystem>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/scene_description.h"
#include "io/scene_file.h"
#include "primitives/grid_surface.h"
#include "scanline/frame.h"
#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Seen from +x, orthographic: the cylinder (radius 0.5, z in [-1, 1]) fills the middle.
const std::string kHead =
    "[image]\nwidth = 16\nheight = 16\n[render]\nadaptive_tolerance = 0.0\n"
    "[camera]\nprojection = \"orthographic\"\neye = [10.0, 0.0, 0.0]\nup = [0.0, 0.0, 1.0]\nview_height = 4.0\n";
const std::string kWall =
    "[[object]]\ntype = \"grid_surface\"\nsource = \"generate:o_grid_cylinder\"\nsurface = \"j=0\"\n";
const std::string kFlow =
    "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:o_grid_cylinder\"\n"
    "transfer = { points = [[0.0, 0.0, 0.0, 1.0, 0.3], [10.0, 0.0, 0.0, 1.0, 0.3]] }\n";

fs::path scene_file(const std::string& text) { return test::write_file(test::fresh_test_dir() / "s.toml", text); }

glm::vec4 centre_of(const std::string& text) {
    Scene scene = read_scene(scene_file(text));
    const Image image = render_frame(scene);
    return image.at(8, 8);
}

TEST(GridSurfaceScene, TheWallOfTheOGridIsItsFirstRing) {
    const Scene scene = read_scene(scene_file(kHead + kWall + "field = \"pressure\"\n"));
    ASSERT_EQ(scene.objects.size(), 1u);
    const auto& wall = dynamic_cast<const GridSurface&>(*scene.objects[0]);
    EXPECT_EQ(wall.triangle_count(), 2u * 64 * 4);  // 65 x 5 wall nodes
    for (const glm::dvec3& p : wall.mesh().positions())
        EXPECT_NEAR(std::hypot(p.x, p.y), 0.5, 1e-12);
}

TEST(GridSurfaceScene, RangesAndSeveralFaces) {
    const Scene scene = read_scene(
        scene_file(kHead + "[[object]]\ntype = \"grid_surface\"\nsource = \"generate:o_grid_cylinder\"\n"
                           "surface = [\"j=0,i=0:16\", \"k=max, i=:8, j=2:max\"]\ncolor = [1.0, 0.0, 0.0]\n"));
    const auto& s = dynamic_cast<const GridSurface&>(*scene.objects[0]);
    EXPECT_EQ(s.triangle_count(), 2u * (16 * 4 + 8 * 30));
}

TEST(GridSurfaceScene, DrawsAloneOpaqueAndColouredByTheField) {
    const glm::vec4 flat = centre_of(kHead + kWall + "color = [1.0, 0.0, 0.0]\n");
    EXPECT_FLOAT_EQ(flat.w, 1.0f);
    EXPECT_GT(flat.x, 0.3f);
    EXPECT_EQ(flat.y, 0.0f);
    const glm::vec4 coloured = centre_of(kHead + kWall + "field = \"pressure\"\n");
    EXPECT_FLOAT_EQ(coloured.w, 1.0f);
    EXPECT_FALSE(coloured.x == coloured.y && coloured.y == coloured.z) << "the paper preset's colours, not grey";
}

TEST(GridSurfaceScene, DrawsInDepthOrderWithAVolume) {
    const glm::vec4 wall = centre_of(kHead + kWall + "color = [1.0, 0.0, 0.0]\n");
    const glm::vec4 flow = centre_of(kHead + kFlow);
    const glm::vec4 both = centre_of(kHead + kFlow + kWall + "color = [1.0, 0.0, 0.0]\n");
    ASSERT_GT(flow.w, 0.05f);
    ASSERT_LT(flow.w, 0.99f);
    EXPECT_FLOAT_EQ(both.w, 1.0f);  // the opaque wall behind the flow
    // Blue flow in front of the red wall: both show, the wall dimmed by what lies before it.
    EXPECT_GT(both.z, 0.0f);
    EXPECT_GT(both.x, 0.0f);
    EXPECT_LT(both.x, wall.x);
}

TEST(GridSurfaceScene, BadSelectionsAreErrorsAtTheKey) {
    const fs::path bad = scene_file(kHead + "[[object]]\ntype = \"grid_surface\"\nsource = \"generate:o_grid_cylinder\"\n"
                                            "surface = \"q=0\"\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(bad); }, "read_scene"), HasSubstr("'q=0' picks no face"));
    const fs::path outside = scene_file(kHead + "[[object]]\ntype = \"grid_surface\"\n"
                                                "source = \"generate:o_grid_cylinder\"\nsurface = \"k=7\"\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(outside); }, "read_scene"),
                HasSubstr("key 'surface' in [[object]] #1: block 0: the face's k range 7:7 is not inside"));
    const fs::path both = scene_file(kHead + kWall + "field = \"pressure\"\ncolor = [1.0, 0.0, 0.0]\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(both); }, "read_scene"), HasSubstr("both 'field' and 'color'"));
}

// `legend = { ... }` on a field-coloured surface: its own legend, of the
// renderable the surface's first block became, read back by --print-scene.
TEST(GridSurfaceScene, AFieldColouredSurfaceAsksForItsOwnLegend) {
    const fs::path path = scene_file(kHead + kFlow + kWall + "field = \"pressure\"\n"
                                     "legend = { position = \"bottom\", title = \"wall p\", size = 0.4 }\n");
    const SceneDescription description = parse_scene(path);
    const Scene scene = build_scene(description);
    ASSERT_EQ(scene.object_legends.size(), 1u);
    const ObjectLegend& legend = scene.object_legends[0];
    EXPECT_EQ(legend.position, "bottom");
    EXPECT_EQ(legend.title, "wall p");
    EXPECT_EQ(legend.size, 0.4);
    ASSERT_LT(legend.object, scene.objects.size());
    const auto* wall = dynamic_cast<const GridSurface*>(scene.objects[legend.object].get());
    ASSERT_NE(wall, nullptr) << "the volume's renderable comes first";
    ASSERT_NE(wall->colours(), nullptr);
    EXPECT_EQ(wall->colours()->field, "pressure");
    EXPECT_THAT(print_scene(description),
                HasSubstr("legend = { position = 'bottom', size = 0.4, title = 'wall p' }"));
    const Scene reread = read_scene(scene_file(print_scene(description)));
    ASSERT_EQ(reread.object_legends.size(), 1u);
    EXPECT_EQ(reread.object_legends[0].position, "bottom");
}

TEST(GridSurfaceScene, ALegendNeedsAFieldAndASideOfItsOwn) {
    const fs::path flat = scene_file(kHead + kWall + "color = [1.0, 0.0, 0.0]\nlegend = true\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(flat); }, "read_scene"),
                HasSubstr("key 'legend' in [[object]] #1: shows a field's colours (expected field = \"NAME\" beside it)"));
    const fs::path same_side = scene_file("[image]\nlegend = true\n" + kWall + "field = \"pressure\"\n"
                                          "legend = { position = \"right\" }\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(same_side); }, "read_scene"),
                HasSubstr("legend: position 'right' already has a legend"));
    const fs::path bad_side = scene_file(kHead + kWall + "field = \"pressure\"\nlegend = { position = \"middle\" }\n");
    EXPECT_THAT(test::input_error_of([&] { read_scene(bad_side); }, "read_scene"), HasSubstr("is 'middle'"));
    const Scene none = read_scene(scene_file(kHead + kWall + "field = \"pressure\"\nlegend = false\n"));
    EXPECT_TRUE(none.object_legends.empty());
}

}  // namespace
}  // namespace hexray
