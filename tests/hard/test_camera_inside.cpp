// Hard cases for a camera inside a curvilinear grid: a ray that starts
// inside must start in the cell that holds its origin, and both strategies
// must find the same cells.
//
// Found bug (2026-12-16): the walk only entered the grid through boundary
// faces, so from inside it drew nothing (the blunt fin, eye = [3, 3, 2]: an
// empty image after 10 s); the scanline strategy drew it but, with every
// cell behind the eye covering the whole screen, took 24 s at 128².

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <tuple>

#include "grid/curvilinear_generators.h"
#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

using namespace test;

std::shared_ptr<CurvilinearGrid> warped_box_grid() {
    auto grid = std::make_shared<CurvilinearGrid>(make_curvilinear({"warped_box", GridDims{9, 9, 9}}).grid);
    grid->add_field("constant", std::vector<float>(grid->node_count(), 0.5f));
    return grid;
}

CameraSettings inside_camera(Projection projection, const glm::dvec3& eye) {
    CameraSettings c;
    c.projection = projection;
    c.eye = eye;
    c.look_at = eye + glm::dvec3(1.0, 0.3, -0.2);
    c.up = {0.0, 0.0, 1.0};
    c.fov_degrees = 70.0;
    c.view_height = 0.2;  // orthographic: every ray origin inside the box too
    return c;
}

// Eyes inside the box: in a cell, and exactly on interior vertices where 8
// warped cells meet (a ray from there starts in the one it goes into).
std::vector<glm::dvec3> inside_eyes(const CurvilinearGrid& grid) {
    return {{0.13, -0.21, 0.37}, grid.point(grid.node_index(4, 4, 4)), grid.point(grid.node_index(2, 5, 3))};
}

using Span = std::tuple<double, double, std::uint32_t>;

std::vector<Span> spans_of(CurvilinearVolume& volume, const Camera& camera, const Ray& ray) {
    const auto footprints = volume.prepare(camera);
    std::vector<ElementId> all(footprints.size());
    std::iota(all.begin(), all.end(), ElementId{0});
    IntersectionList list;
    volume.intersect(ray, all, 0, list);
    std::vector<Span> spans;
    std::vector<std::pair<std::uint32_t, double>> open;
    for (const Intersection& e : list.entries())
        if (e.kind == IntersectionKind::volume_entry) open.push_back({e.element, e.t});
    for (const Intersection& e : list.entries())
        if (e.kind == IntersectionKind::volume_exit)
            for (auto& o : open)
                if (o.first == e.element && o.second <= e.t) {
                    spans.push_back({o.second, e.t, e.element});
                    o.first = ~0u;
                    break;
                }
    std::sort(spans.begin(), spans.end());
    return spans;
}

TEST(CameraInside, BothStrategiesFindTheSameSpansFromTheCellHoldingTheOrigin) {
    auto grid = warped_box_grid();
    for (Projection projection : {Projection::perspective, Projection::orthographic})
        for (const glm::dvec3& eye : inside_eyes(*grid)) {
            const Camera camera(inside_camera(projection, eye), 12, 12);
            CurvilinearVolume walk(grid, settings(CellStrategy::walk), constant_style(0.5));
            CurvilinearVolume scanline(grid, settings(CellStrategy::scanline), constant_style(0.5));
            for (int y = 0; y < 12; ++y)
                for (int x = 0; x < 12; ++x) {
                    const Ray ray = camera.ray_through(x + 0.5, y + 0.5);
                    const auto walked = spans_of(walk, camera, ray);
                    const auto scanned = spans_of(scanline, camera, ray);
                    ASSERT_FALSE(walked.empty()) << "pixel " << x << "," << y << " eye " << eye.x << "," << eye.y << "," << eye.z << " projection " << static_cast<int>(projection);
                    EXPECT_EQ(std::get<0>(walked.front()), ray.t_min) << "the first span starts at the origin";
                    EXPECT_EQ(walked, scanned) << "pixel " << x << "," << y;
                }
        }
}

TEST(CameraInside, BothStrategiesDrawTheSameImageFromInside) {
    auto grid = warped_box_grid();
    for (Projection projection : {Projection::perspective, Projection::orthographic})
        for (const glm::dvec3& eye : inside_eyes(*grid))
            for (Interpolation method : {Interpolation::trilinear, Interpolation::isoparametric}) {
                Image images[2];
                for (CellStrategy strategy : {CellStrategy::walk, CellStrategy::scanline}) {
                    Scene s;
                    s.image.width = s.image.height = 16;
                    s.camera = inside_camera(projection, eye);
                    s.render.adaptive_tolerance = 0.0;
                    s.render.opacity_threshold = 1.0;
                    CurvilinearVolumeSettings v = settings(strategy, method);
                    v.field = "value";  // x + 2y + 3z: not constant, so the cells matter
                    VolumeStyle style;  // colour from the field, opacity everywhere
                    style.transfer = TransferFunction({{-6.0, glm::dvec3(1, 0, 0)}, {6.0, glm::dvec3(0, 0, 1)}}, {{0.0, 0.3}});
                    s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, v, style));
                    images[strategy == CellStrategy::walk ? 0 : 1] = render(s);
                }
                int drawn = 0;
                for (int y = 0; y < 16; ++y)
                    for (int x = 0; x < 16; ++x) {
                        EXPECT_EQ(images[0].at(x, y), images[1].at(x, y)) << "pixel " << x << "," << y;
                        if (images[0].at(x, y).w > 0.0f) ++drawn;
                    }
                EXPECT_EQ(drawn, 256) << "every ray starts inside the grid";
            }
}

TEST(CameraInside, ConstantFieldFromInsideGathersTheDistanceToTheBoundary) {
    // From inside the warped box, whose faces are planar ([−1, 1]³), every
    // ray's opacity is that of the distance from the eye to where it leaves.
    const double alpha = 0.3;
    auto grid = warped_box_grid();
    for (CellStrategy strategy : {CellStrategy::walk, CellStrategy::scanline}) {
        Scene s;
        s.image.width = s.image.height = 12;
        s.camera = inside_camera(Projection::perspective, inside_eyes(*grid)[0]);
        s.render.adaptive_tolerance = 0.0;
        s.render.opacity_threshold = 1.0;
        CurvilinearVolumeSettings v = settings(strategy);
        v.field = "constant";
        s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, v, constant_style(alpha)));
        const Camera camera(s.camera, 12, 12);
        const Image image = render(s);
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                const Ray ray = camera.ray_through(x + 0.5, y + 0.5);
                double leave = std::numeric_limits<double>::infinity();
                for (int a = 0; a < 3; ++a)
                    if (ray.direction[a] != 0.0)
                        leave = std::min(leave, ((ray.direction[a] > 0 ? 1.0 : -1.0) - ray.origin[a]) / ray.direction[a]);
                EXPECT_NEAR(image.at(x, y).w, 1.0 - std::pow(1.0 - alpha, leave), 1e-6) << "pixel " << x << "," << y;
            }
    }
}

}  // namespace
}  // namespace hexray
