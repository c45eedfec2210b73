// Every scene in scenes/ loads and renders: they are the README's promise
// that hexray works out of the box. Rendered small, checked for content and
// for finite pixels.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/scene_file.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

double coverage_of_scene(const fs::path& scene_file, const std::vector<SceneOverride>& overrides = {}) {
    Scene scene = read_scene(scene_file, overrides);
    scene.image.width = scene.image.height = 48;
    scene.image.samples_per_pixel = 1;
    const Image image = render_frame(scene);
    double coverage = 0.0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(image.at(x, y)[c])) << scene_file;
            coverage += image.at(x, y).w;
        }
    return coverage / (48.0 * 48.0);
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, RendersSomething) {
    const fs::path file = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / GetParam();
    EXPECT_GT(coverage_of_scene(file), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene,
                         ::testing::Values("demo.toml", "rectilinear.toml", "shells.toml", "ogrid.toml", "octree.toml"));

TEST(ShippedScenes, EveryFileInScenesIsCovered) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(HEXRAY_SOURCE_DIR) / "scenes"))
        count += entry.path().extension() == ".toml";
    EXPECT_EQ(count, 7);  // the five above, bluntfin.toml and bluntfin_wall.toml
}

TEST(ShippedScenes, BluntFinWithTheSharedData) {
    const fs::path data = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
    if (!fs::exists(data / "bluntfinxyz.bin")) GTEST_SKIP() << "skipped: " << data << " is absent";
    const fs::path file = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "bluntfin.toml";
    EXPECT_GT(coverage_of_scene(file, {{"object.0.grid", (data / "bluntfinxyz.bin").string()},
                                       {"object.0.solution", (data / "bluntfinq.bin").string()}}),
              0.05);
}

TEST(ShippedScenes, BluntFinWallWithTheSharedData) {
    const fs::path data = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
    if (!fs::exists(data / "bluntfinxyz.bin")) GTEST_SKIP() << "skipped: " << data << " is absent";
    const fs::path file = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "bluntfin_wall.toml";
    const std::string grid = (data / "bluntfinxyz.bin").string(), solution = (data / "bluntfinq.bin").string();
    const std::vector<SceneOverride> set{{"object.0.grid", grid}, {"object.0.solution", solution},
                                         {"object.1.grid", grid}, {"object.1.solution", solution}};
    const Scene scene = read_scene(file, set);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[1]->kind(), "grid_surface");
    EXPECT_GT(coverage_of_scene(file, set), 0.05);
}

TEST(ShippedScenes, TheOGridsWallIsAGridSurface) {
    const Scene scene = read_scene(fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "ogrid.toml");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[1]->kind(), "grid_surface");
}

}  // namespace
}  // namespace hexray
