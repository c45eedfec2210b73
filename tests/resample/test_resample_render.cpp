// What `hexray resample` writes renders as a rectilinear_volume (scene key
// `file`), its empty nodes transparent, and looks like the curvilinear grid
// rendered directly: the RMSE between the two frames is bounded.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "io/curvilinear_input.h"
#include "io/scene_file.h"
#include "io/volume_file.h"
#include "resample/block_choice.h"
#include "resample/resample_grid.h"
#include "scanline/frame.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

// R's Interpolate-2 of `grids`, isoparametric, written as a .vti as the command writes it.
void write_interpolate2(const std::vector<CurvilinearGrid>& grids, const std::string& field, const fs::path& out) {
    const auto blocks = choose_blocks(grids, std::nullopt, std::nullopt);
    const CurvilinearSampler sampler(blocks, field, Interpolation::isoparametric);
    const OutputBox box =
        sampled_bounds_box(sampler.bounds_min(), sampler.bounds_max(), scaled_dims(own_dims(blocks), 2.0), "test");
    const RectilinearGrid grid =
        resample_grid(box, field, [&](const glm::dvec3& p, LocatorHint& h) { return sampler.value(p, h); });
    VolumeWriteOptions options;
    options.always_write_mask = true;
    write_volume(out, grid, options);
}

Image render_scene(const fs::path& folder, const std::string& name, const std::string& text) {
    const fs::path path = folder / name;
    std::ofstream(path) << text;
    Scene scene = read_scene(path);
    return render_frame(scene);
}

// Over all pixels and RGBA, floats in [0, 1].
double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const glm::vec4 d = a.at(x, y) - b.at(x, y);
            sum += glm::dot(glm::dvec4(d), glm::dvec4(d));
        }
    return std::sqrt(sum / (4.0 * a.width() * a.height()));
}

// The O-grid round a cylinder seen from +z, orthographically: the box's
// corners (beyond radius 5) and the cylinder (radius 0.5) hold no cell.
const std::string kOgridHead = R"(
[image]
width = 96
height = 96
[camera]
projection = "orthographic"
eye = [0.0, 0.0, 10.0]
look_at = [0.0, 0.0, 0.0]
view_height = 11.0
[render]
step = 0.05
adaptive_tolerance = 0.0
[[object]]
field = "value"
transfer = { points = [[0.0, 0.1, 0.3, 1.0, 0.15], [0.35, 0.2, 0.9, 0.4, 0.4], [0.7, 1.0, 0.3, 0.1, 0.9]], opacity_unit = 1.0 }
)";

TEST(ResampleRender, OgridDirectAndInterpolate2Agree) {
    const fs::path dir = test::test_folder("hexray_resample_render");
    std::vector<CurvilinearGrid> grids;
    grids.push_back(make_curvilinear({"o_grid_cylinder", std::nullopt}).grid);
    write_interpolate2(grids, "value", dir / "ogrid.vti");
    const Image direct = render_scene(dir, "direct.toml", kOgridHead + "type = \"curvilinear_volume\"\nsource = \"generate:o_grid_cylinder\"\n");
    const Image resampled = render_scene(dir, "resampled.toml", kOgridHead + "type = \"rectilinear_volume\"\nfile = \"ogrid.vti\"\n");
    // Empty nodes are transparent: the box's corner and the cylinder's axis.
    EXPECT_EQ(resampled.at(1, 1).w, 0.0f);
    EXPECT_EQ(resampled.at(48, 48).w, 0.0f);
    EXPECT_EQ(direct.at(1, 1).w, 0.0f);
    EXPECT_GT(resampled.at(48, 20).w, 0.1f);  // the flow between, radius ~2.6
    // Measured 0.0629 (of full scale, over RGBA): nearly all of it the outer
    // rim, where the resample's cells that reach past radius 5 touch an empty
    // node and are transparent, so the disc's edge is a staircase one output
    // cell (0.077) deep — R §5's first issue, which Interpolate-2 halves but
    // cannot remove.
    EXPECT_LT(rmse(direct, resampled), 0.075);
}

// The warped box's faces are planar and its box is the output's, so no
// cell of the resample is lost at a boundary: what differs is the
// interpolation alone.
TEST(ResampleRender, WarpedBoxDirectAndInterpolate2Agree) {
    const fs::path dir = test::test_folder("hexray_resample_render");
    std::vector<CurvilinearGrid> grids;
    grids.push_back(make_curvilinear({"warped_box", std::nullopt}).grid);
    write_interpolate2(grids, "value", dir / "box.vti");
    const std::string head = R"(
[image]
width = 96
height = 96
[camera]
eye = [3.0, 2.0, 5.0]
look_at = [0.0, 0.0, 0.0]
fov = 35.0
[render]
step = 0.02
adaptive_tolerance = 0.0
[[object]]
field = "value"
transfer = { points = [[-6.0, 0.1, 0.3, 1.0, 0.05], [0.0, 0.2, 0.9, 0.4, 0.3], [6.0, 1.0, 0.3, 0.1, 0.9]], opacity_unit = 1.0 }
)";
    const Image direct = render_scene(dir, "box_direct.toml", head + "type = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\n");
    const Image resampled = render_scene(dir, "box_resampled.toml", head + "type = \"rectilinear_volume\"\nfile = \"box.vti\"\n");
    // Measured 0.00006: value = x + 2y + 3z is linear, which both ways
    // reproduce; what is left is sampling the two volumes' rays alike.
    EXPECT_LT(rmse(direct, resampled), 0.0005);
}

TEST(ResampleRender, BluntFinDirectAndInterpolate2Agree) {
    const fs::path data = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
    if (!fs::exists(data / "bluntfinxyz.bin")) GTEST_SKIP() << "blunt fin data absent (" << data << ")";
    const fs::path dir = test::test_folder("hexray_resample_render");
    CurvilinearInput input = read_curvilinear_input(data / "bluntfinxyz.bin", data / "bluntfinq.bin", {});
    provide_field(input, "density", {}, data / "bluntfinxyz.bin");
    write_interpolate2(input.blocks, "density", dir / "fin.vti");
    // R's view of the fin (the blunt fin scenes' camera before they left the
    // legend room) and their look, smaller.
    const std::string head = R"(
[image]
width = 128
height = 128
[camera]
eye = [-14.0, 22.0, 24.0]
look_at = [3.3, 4.2, 2.9]
fov = 38.0
[render]
step = 0.05
adaptive_tolerance = 0.0
[[object]]
field = "density"
transfer = { preset = "paper", range = [0.1926, 4.9775], opacity_unit = 2.0 }
)";
    const Image direct = render_scene(dir, "fin_direct.toml", head + "type = \"curvilinear_volume\"\ngrid = \"" +
                                                              (data / "bluntfinxyz.bin").string() + "\"\nsolution = \"" +
                                                              (data / "bluntfinq.bin").string() + "\"\n");
    const Image resampled = render_scene(dir, "fin_resampled.toml", head + "type = \"rectilinear_volume\"\nfile = \"fin.vti\"\n");
    // Measured 0.0065: the fin's leading edge, where the original cells are
    // far smaller than the resample's (R §5's second issue), and its rim.
    EXPECT_LT(rmse(direct, resampled), 0.008);
}

}  // namespace
}  // namespace hexray
