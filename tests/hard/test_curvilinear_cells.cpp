// Hard cases for curvilinear cells (R §3.3): rays exactly through nodes and
// along edges of warped grids, collapsed and inverted cells.
//
// Found bug (2026-12-12): a ray through a node touches some cells over zero
// length; their exit sorted before their entry at the same depth and left
// the span open, counting the rest of the ray twice.

#include <gtest/gtest.h>

#include <cmath>

#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

using namespace test;

TEST(CurvilinearHard, RaysThroughNodesAndAlongEdgesCrossEachCellOnce) {
    // Orthographic rays aimed exactly at the grid's interior node columns of
    // an undisplaced box (so they run along cell edges) and through warped
    // nodes of a warped one.
    const double sigma = 0.8;
    for (double amplitude : {0.0, 0.3})
        for (CellStrategy strategy : {CellStrategy::scanline, CellStrategy::walk}) {
            // 5 pixels over a view 1 wide, shifted by a pixel's half: pixel
            // centres land on x, y = 0.2, 0.4, 0.6, 0.8, the nodes of a 6-node box.
            Scene s = orthographic_down_z(5, 1.0);
            s.camera.eye = {0.5 + 0.1, 0.5 - 0.1, 5.0};
            s.camera.look_at = {0.5 + 0.1, 0.5 - 0.1, 0.0};
            s.objects.push_back(std::make_unique<CurvilinearVolume>(warped_box(6, amplitude, constant),
                                                                    settings(strategy, Interpolation::isoparametric, 0.05),
                                                                    constant_style(1.0 - std::exp(-sigma))));
            const Image image = render(s);
            for (int y = 0; y < 4; ++y)
                for (int x = 0; x < 4; ++x)
                    EXPECT_NEAR(image.at(x, y + 1).w, 1.0 - std::exp(-sigma), 1e-6)
                        << "amplitude " << amplitude << " pixel " << x << "," << y + 1;
        }
}


TEST(CurvilinearHard, CollapsedAndInvertedCellsNeverCrash) {
    // A 3 × 3 × 3 grid: one corner column collapsed onto its neighbour (a
    // zero-length edge, as at the blunt fin's wall) and one node pushed
    // through its cell (inverted).
    auto grid = warped_box(3, 0.0, constant);
    std::vector<glm::dvec3> points = grid->points();
    for (std::size_t k = 0; k < 3; ++k) points[grid->node_index(0, 0, k)] = points[grid->node_index(1, 0, k)];
    points[grid->node_index(2, 2, 2)] = {0.2, 0.2, 0.2};
    auto bent = std::make_shared<CurvilinearGrid>(grid->dims(), points);
    bent->add_field("value", std::vector<float>(points.size(), 0.5f));
    for (CellStrategy strategy : {CellStrategy::scanline, CellStrategy::walk}) {
        Scene s;
        s.image.width = s.image.height = 16;
        s.render.adaptive_tolerance = 0.0;  // every pixel traced: each ray is checked
        s.camera.eye = {1.8, 1.4, 2.2};
        s.camera.look_at = {0.5, 0.5, 0.5};
        s.objects.push_back(std::make_unique<CurvilinearVolume>(bent, settings(strategy), constant_style(0.5)));
        const Image image = render(s);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(image.at(x, y)[c]));
    }
}


}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

// Found bug (2026-12-12): the walk forgot a volume's previous sample at every
// cell boundary (an exit closes the object's last open span for an instant),
// so isosurfaces crossed between samples in different cells were missed.
TEST(CurvilinearHard, IsosurfaceCrossedBetweenCellsIsFoundOnEveryRay) {
    for (CellStrategy strategy : {CellStrategy::scanline, CellStrategy::walk}) {
        Scene s = orthographic_down_z(20);
        VolumeStyle style;
        style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});
        style.isosurfaces = {Isosurface{0.5, glm::dvec3(1.0), 1.0}};  // the plane z = 0.5 of a field z
        auto grid = warped_box(6, 0.3, [](const glm::dvec3& p) { return p.z; });
        s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, settings(strategy), style));
        const Image image = render(s);
        int missed = 0;
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x) missed += image.at(x, y).w < 0.999f;
        EXPECT_EQ(missed, 0) << (strategy == CellStrategy::walk ? "walk" : "scanline");
    }
}

}  // namespace
}  // namespace hexray
