// Every scene in scenes/ loads and renders: they are the README's promise
// that hexray works out of the box. Rendered small, checked for content and
// for finite pixels; rendered at half their size, checked that the legend's
// panel does not cover the data (issue 12: "does not cover the data").
// The blunt fin scenes need the shared data and skip without it.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/render_command_legend.h"
#include "io/scene_file.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

struct ShippedScene {
    const char* file;
    int bluntfin_objects = 0;  // > 0: objects 0 .. n-1 read the blunt fin's grid and Q files
};

std::ostream& operator<<(std::ostream& out, const ShippedScene& s) { return out << s.file; }

const ShippedScene kShippedScenes[] = {
    {"demo.toml"},        {"rectilinear.toml"},        {"shells.toml"}, {"ogrid.toml"}, {"octree.toml"},
    {"bluntfin.toml", 2}, {"bluntfin_volume.toml", 1},
};

const fs::path kBluntFin = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";

fs::path scene_path(const ShippedScene& s) { return fs::path(HEXRAY_SOURCE_DIR) / "scenes" / s.file; }

// The shared data named on the command line, as the scenes' comments say.
std::vector<SceneOverride> data_overrides(const ShippedScene& s) {
    std::vector<SceneOverride> set;
    for (int i = 0; i < s.bluntfin_objects; ++i) {
        const std::string object = "object." + std::to_string(i);
        set.push_back({object + ".grid", (kBluntFin / "bluntfinxyz.bin").string()});
        set.push_back({object + ".solution", (kBluntFin / "bluntfinq.bin").string()});
    }
    return set;
}

bool data_absent(const ShippedScene& s) {
    return s.bluntfin_objects > 0 && !fs::exists(kBluntFin / "bluntfinxyz.bin");
}

double coverage_of_scene(const ShippedScene& s) {
    Scene scene = read_scene(scene_path(s), data_overrides(s));
    scene.image.width = scene.image.height = 48;
    scene.image.samples_per_pixel = 1;
    frame_camera(scene);
    const Image image = render_frame(scene);
    double coverage = 0.0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(image.at(x, y)[c])) << s.file;
            coverage += image.at(x, y).w;
        }
    return coverage / (48.0 * 48.0);
}

class ShippedScenes : public ::testing::TestWithParam<ShippedScene> {};

TEST_P(ShippedScenes, RendersSomething) {
    if (data_absent(GetParam())) GTEST_SKIP() << "skipped: " << kBluntFin << " is absent";
    EXPECT_GT(coverage_of_scene(GetParam()), 0.02);
}

// The scene as a `--scale 0.5` preview, its camera placed as `hexray render`
// places it, drawn without the legend: the legend's panel (and its margin)
// must fall where the frame holds (almost) nothing. Half size is the harder
// case for a camera placed by hand (the panel's share of the image grows as
// the image shrinks: its font has a smallest size) and a quarter of the
// work. A pixel counts as data where its alpha (the frame's coverage,
// before any background) is over 2%.
TEST_P(ShippedScenes, TheLegendCoversNoData) {
    const ShippedScene& s = GetParam();
    if (data_absent(s)) GTEST_SKIP() << "skipped: " << kBluntFin << " is absent";
    Scene scene = read_scene(scene_path(s), data_overrides(s));
    scene.image.width /= 2, scene.image.height /= 2;
    const auto layout = scene_legend_layout(scene);
    if (!layout) GTEST_SKIP() << s.file << " draws no legend";
    scene.image.samples_per_pixel = 1;
    frame_camera(scene);
    const Image image = render_frame(scene);
    const PixelRect& panel = layout->panel;
    int covered = 0;
    for (int y = std::max(0, panel.y - layout->margin);
         y < std::min(image.height(), panel.bottom() + layout->margin); ++y)
        for (int x = std::max(0, panel.x - layout->margin);
             x < std::min(image.width(), panel.right() + layout->margin); ++x)
            covered += image.at(x, y).w > 0.02f;
    const double panel_pixels =
        double(panel.width + 2 * layout->margin) * (panel.height + 2 * layout->margin);
    EXPECT_LT(covered / panel_pixels, 0.005)
        << s.file << ": " << covered << " data pixels under the legend's panel at (" << panel.x << ", "
        << panel.y << ") " << panel.width << " x " << panel.height;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScenes, ::testing::ValuesIn(kShippedScenes), [](const auto& info) {
    std::string name = info.param.file;
    name = name.substr(0, name.find('.'));
    return name;
});

TEST(ShippedScenesList, EveryFileInScenesIsCovered) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(HEXRAY_SOURCE_DIR) / "scenes"))
        count += entry.path().extension() == ".toml";
    EXPECT_EQ(count, static_cast<int>(std::size(kShippedScenes)));
}

TEST(ShippedScenesList, TheBluntFinsWallIsAGridSurfaceInsideTheDensityVolume) {
    const ShippedScene s{"bluntfin.toml", 2};
    if (data_absent(s)) GTEST_SKIP() << "skipped: " << kBluntFin << " is absent";
    const Scene scene = read_scene(scene_path(s), data_overrides(s));
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0]->kind(), "curvilinear_volume");
    EXPECT_EQ(scene.objects[1]->kind(), "grid_surface");
}

TEST(ShippedScenesList, TheOGridsWallIsAGridSurface) {
    const Scene scene = read_scene(fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "ogrid.toml");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[1]->kind(), "grid_surface");
}

}  // namespace
}  // namespace hexray
