// Scene files with rectilinear_volume objects: every transfer-function form,
// the volume keys, and their errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "composite/colormap_presets.h"
#include "core/error.h"
#include "io/scene_file.h"
#include "primitives/rectilinear_volume.h"
#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

fs::path scene_dir() {
    const fs::path dir = hexray::test::fresh_test_dir();
    fs::create_directories(dir);
    return dir;
}

fs::path write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

const std::string kVolumeHead = "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:sphere_distance\"\ndims = [9, 9, 9]\n";

const RectilinearVolume& only_volume(const Scene& scene) {
    EXPECT_EQ(scene.objects.size(), 1u);
    return dynamic_cast<const RectilinearVolume&>(*scene.objects.at(0));
}

std::string error_of(const fs::path& scene) {
    return test::input_error_of([&] { read_scene(scene); }, "read_scene(" + scene.string() + ")");
}

TEST(VolumeScene, GeneratedVolumeWithDefaults) {
    const fs::path dir = scene_dir();
    const Scene scene = read_scene(write(dir / "s.toml", kVolumeHead));
    const RectilinearVolume& v = only_volume(scene);
    EXPECT_EQ(v.grid().dims(), (GridDims{9, 9, 9}));
    // The paper preset over the field's range: |p| from 0 to sqrt(3).
    EXPECT_NEAR(v.style().transfer.opacity(0.0), 0.0, 1e-12);
    EXPECT_NEAR(v.style().transfer.opacity(std::sqrt(3.0)), 1.0, 1e-6);
    EXPECT_NEAR(v.preferred_step(), 0.125, 1e-12);  // half of 2/8
}

TEST(VolumeScene, PointsShellsAndPaperForms) {
    const fs::path dir = scene_dir();
    const Scene points = read_scene(write(dir / "p.toml", kVolumeHead +
        "transfer = { points = [[0.0, 1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 1.0, 0.5]], opacity_unit = 2.0 }\n"));
    const auto& tp = only_volume(points).style().transfer;
    EXPECT_NEAR(tp.opacity(0.5), 0.25, 1e-3);
    EXPECT_NEAR(tp.color(1.0).z, 1.0, 1e-12);
    EXPECT_EQ(tp.opacity_unit(), 2.0);

    const Scene shells = read_scene(write(dir / "s.toml", kVolumeHead +
        "transfer = { shells = [{ value = 0.5, width = 0.05, color = [0, 1, 0], opacity = 0.7 }] }\n"));
    const auto& ts = only_volume(shells).style().transfer;
    EXPECT_NEAR(ts.opacity(0.5), 0.7, 1e-12);
    EXPECT_NEAR(ts.opacity(0.7), 0.0, 1e-12);

    const Scene paper = read_scene(write(dir / "r.toml", kVolumeHead + "transfer = { preset = \"paper\", range = [0.2, 0.4] }\n"));
    EXPECT_NEAR(only_volume(paper).style().transfer.opacity(0.3), 0.5, 1e-3);
}

TEST(VolumeScene, ParaViewColormapWithOpacityPoints) {
    const fs::path dir = scene_dir();
    write(dir / "maps.json", R"([{"Name": "Two", "RGBPoints": [0.0, 1, 0, 0, 1.0, 0, 0, 1]}])");
    const Scene scene = read_scene(write(dir / "c.toml", kVolumeHead +
        "transfer = { colormap = \"maps.json\", name = \"Two\", range = [0.0, 1.0], opacity = [[0.0, 0.0], [1.0, 1.0]] }\n"));
    const auto& t = only_volume(scene).style().transfer;
    EXPECT_NEAR(t.color(0.0).x, 1.0, 1e-12);
    EXPECT_NEAR(t.color(1.0).z, 1.0, 1e-12);
    EXPECT_NEAR(t.opacity(0.5), 0.5, 1e-3);
}

// ParaView's presets are normalised: the points, whatever their own values
// (here -5 to 5), stretch over the field's range, or `range`; their sRGB
// colours are decoded to linear (sRGB 0.5 is linear 0.214).
TEST(VolumeScene, ColormapsAndPresetsStretchOverTheFieldsRange) {
    const fs::path dir = scene_dir();
    write(dir / "maps.json", R"([{"Name": "Grey", "RGBPoints": [-5.0, 0, 0, 0, 0.0, 0.5, 0.5, 0.5, 5.0, 1, 1, 1]}])");
    const Scene scene = read_scene(write(dir / "c.toml", kVolumeHead + "transfer = { colormap = \"maps.json\" }\n"));
    const auto& t = only_volume(scene).style().transfer;
    const double lo = t.color_domain_min(), hi = t.color_domain_max();
    EXPECT_GT(hi, lo);
    EXPECT_NEAR(t.color(0.5 * (lo + hi)).x, 0.21404114, 2e-4);  // through the table
    EXPECT_NEAR(t.opacity(hi), 1.0, 1e-12) << "default opacity: a ramp over the range";
    const Scene ranged = read_scene(write(dir / "v.toml", kVolumeHead + "transfer = { preset = \"viridis\", range = [2.0, 4.0] }\n"));
    const auto& v = only_volume(ranged).style().transfer;
    EXPECT_EQ(v.color_domain_min(), 2.0);
    EXPECT_EQ(v.color_domain_max(), 4.0);
    EXPECT_NEAR(v.color(2.0).x, srgb_to_linear(0.267004), 1e-12);
    EXPECT_NEAR(v.color(4.0).y, srgb_to_linear(0.906157), 1e-12);
}

TEST(VolumeScene, IsosurfacesShadingAndMaterial) {
    const fs::path dir = scene_dir();
    const Scene scene = read_scene(write(dir / "i.toml", kVolumeHead +
        "isosurfaces = [{ value = 0.5, color = [1, 0, 0], opacity = 0.5 }, { value = 0.8 }]\n"
        "shading = true\ngradient_threshold = 0.1\nmaterial = { ambient = 0.1, shininess = 8.0 }\n"));
    const VolumeStyle& s = only_volume(scene).style();
    ASSERT_EQ(s.isosurfaces.size(), 2u);
    EXPECT_EQ(s.isosurfaces[0].opacity, 0.5);
    EXPECT_EQ(s.isosurfaces[1].opacity, 1.0);
    EXPECT_TRUE(s.shading);
    EXPECT_EQ(s.gradient_threshold, 0.1);
    EXPECT_EQ(s.material.ambient, 0.1);
    EXPECT_EQ(s.material.diffuse, 0.7);
    EXPECT_EQ(s.material.shininess, 8.0);
}

TEST(VolumeScene, SharpFeaturesOverridesTheIsosurfaceRule) {
    const fs::path dir = scene_dir();
    const std::string iso = "isosurfaces = [{ value = 0.5 }]\n";
    EXPECT_TRUE(only_volume(read_scene(write(dir / "a.toml", kVolumeHead + iso))).has_sharp_features())
        << "isosurfaces: every pixel of the footprint traced";
    EXPECT_FALSE(only_volume(read_scene(write(dir / "b.toml", kVolumeHead + iso + "sharp_features = false\n")))
                     .has_sharp_features());
    EXPECT_FALSE(only_volume(read_scene(write(dir / "c.toml", kVolumeHead))).has_sharp_features());
    EXPECT_TRUE(only_volume(read_scene(write(dir / "d.toml", kVolumeHead + "sharp_features = true\n")))
                    .has_sharp_features());
    const fs::path bad = write(dir / "e.toml", kVolumeHead + "sharp_features = 1\n");
    EXPECT_THAT(error_of(bad), StartsWith(bad.string() + ":5:"));
}

TEST(VolumeScene, LegendAndRenderStep) {
    const fs::path dir = scene_dir();
    const Scene scene = read_scene(write(dir / "l.toml", "[image]\nlegend = true\nlegend_title = \"rho\"\n[render]\nstep = 0.01\n" + kVolumeHead));
    EXPECT_TRUE(scene.image.legend);
    EXPECT_EQ(scene.image.legend_title, "rho");
    EXPECT_EQ(scene.render.step, 0.01);
}

TEST(VolumeSceneErrors, MixedTransferForms) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "m.toml", kVolumeHead + "transfer = { preset = \"paper\", points = [[0, 1, 1, 1, 1]] }\n");
    EXPECT_THAT(error_of(f), StartsWith(f.string() + ":5:12: "));
    EXPECT_THAT(error_of(f), HasSubstr("mixes transfer-function forms"));
}

TEST(VolumeSceneErrors, UnknownFieldListsTheFields) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "u.toml", kVolumeHead + "field = \"density\"\n");
    EXPECT_THAT(error_of(f), StartsWith(f.string() + ":5:1: key 'field'"));
    EXPECT_THAT(error_of(f), HasSubstr("one of: value"));
}

TEST(VolumeSceneErrors, IsoparametricIsForCurvilinearVolumes) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "i.toml", kVolumeHead + "interpolation = \"isoparametric\"\n");
    EXPECT_THAT(error_of(f), HasSubstr("key 'interpolation'"));
    EXPECT_THAT(error_of(f), HasSubstr("\"nearest\", \"trilinear\" or \"inverse_distance\""));
}

TEST(VolumeSceneErrors, OverlappingShells) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "o.toml", kVolumeHead +
        "transfer = { shells = [{ value = 0.5, width = 0.1 }, { value = 0.55, width = 0.1 }] }\n");
    EXPECT_THAT(error_of(f), HasSubstr("shells overlap"));
}

TEST(VolumeSceneErrors, FileAndSourceTogether) {
    const fs::path dir = scene_dir();
    write(dir / "v.vti", "not a volume");
    const fs::path f = write(dir / "b.toml", kVolumeHead + "file = \"v.vti\"\n");
    EXPECT_THAT(error_of(f), HasSubstr("needs exactly one of 'file' and 'source'"));
}

TEST(VolumeSceneErrors, UnknownGenerator) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "g.toml", "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:teapot\"\n");
    EXPECT_THAT(error_of(f), StartsWith(f.string() + ":3:1: key 'source'"));
    EXPECT_THAT(error_of(f), HasSubstr("sphere_distance"));
}

TEST(VolumeSceneErrors, UnknownVolumeKey) {
    const fs::path dir = scene_dir();
    const fs::path f = write(dir / "k.toml", kVolumeHead + "opacity = 0.5\n");
    EXPECT_THAT(error_of(f), StartsWith(f.string() + ":5:1: unknown key 'opacity'"));
}

}  // namespace
}  // namespace hexray
