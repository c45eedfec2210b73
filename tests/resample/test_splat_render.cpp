// A splatted grid with holes renders as a rectilinear_volume with its empty
// nodes transparent (M §4.6: cells with an empty corner are skipped), not
// blended with a flag value: pixels whose rays cross only holes stay clear,
// pixels through filled cells show the splatted value's colour alone.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/scene_file.h"
#include "io/volume_file.h"
#include "resample/plane_spacing.h"
#include "resample/splat_grid.h"
#include "scanline/frame.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

// Two blobs of points, value 1, at x < −0.5 and x > 0.5 of [−1, 1]³: the
// middle slab of the output holds no point, so its nodes are empty.
RectilinearGrid two_blobs() {
    SplatPoints p;
    for (int k = 0; k <= 20; ++k)
        for (int j = 0; j <= 20; ++j)
            for (int i = 0; i <= 20; ++i) {
                const glm::dvec3 q(-1.0 + i * 0.1, -1.0 + j * 0.1, -1.0 + k * 0.1);
                if (std::abs(q.x) < 0.55) continue;
                p.positions.push_back(q);
                p.values.push_back(1.0f);
            }
    SplatSettings s;
    s.filter = SplatFilter::gaussian;
    s.radius = 0.1;
    const std::vector<double> planes = constant_planes(-1.0, 1.0, 21);
    return splat_points(p, {planes, planes, planes}, s, "v").grid;
}

TEST(SplatRender, EmptyNodesRenderTransparent) {
    const fs::path dir = test::test_folder("hexray_splat_render");
    const RectilinearGrid grid = two_blobs();
    ASSERT_FALSE(grid.is_valid(grid.node_index(10, 10, 10)));  // x = 0: a hole
    ASSERT_TRUE(grid.is_valid(grid.node_index(2, 10, 10)));
    VolumeWriteOptions options;
    options.always_write_mask = true;
    write_volume(dir / "blobs.vti", grid, options);
    const fs::path scene = dir / "blobs.toml";
    std::ofstream(scene) << R"(
[image]
width = 64
height = 64
[camera]
projection = "orthographic"
eye = [0.0, 0.0, 10.0]
look_at = [0.0, 0.0, 0.0]
view_height = 2.4
[render]
step = 0.02
adaptive_tolerance = 0.0
[[object]]
type = "rectilinear_volume"
file = "blobs.vti"
field = "v"
transfer = { points = [[0.0, 0.0, 0.0, 1.0, 0.0], [2.0, 1.0, 0.0, 0.0, 1.0]], opacity_unit = 1.0 }
)";
    Scene s = read_scene(scene);
    const Image image = render_frame(s);
    // Looking down z: the middle columns (|x| < 0.45) see only empty cells.
    EXPECT_EQ(image.at(32, 32).w, 0.0f);
    EXPECT_EQ(image.at(30, 20).w, 0.0f);
    // The blobs (value 1 everywhere they are filled): opaque-ish, and the
    // colour of value 1 alone: equal red and blue. A flag (twice the largest,
    // 2, pure red) blended in would push red past blue.
    const glm::vec4 blob = image.at(6, 32);
    EXPECT_GT(blob.w, 0.3f);
    EXPECT_NEAR(blob.x, blob.z, 1e-4f);
    EXPECT_EQ(blob.y, 0.0f);
}

}  // namespace
}  // namespace hexray
