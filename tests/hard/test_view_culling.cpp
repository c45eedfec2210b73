// Hard cases for culling in prepare: elements wholly behind the eye or
// outside the view are never candidates, so a frame with nothing in view
// costs no ray–element test at all; elements across the eye plane keep a
// footprint that covers every pixel they are hit in.
//
// Found bug (2026-12-16): a point behind a perspective eye made its
// element's footprint the whole screen, so every ray tested every element
// behind the camera: 12–13 s for an empty 256² frame of the combustor.

#include <gtest/gtest.h>

#include "core/mesh_data.h"
#include "grid/curvilinear_generators.h"
#include "primitives/curvilinear_volume.h"
#include "primitives/rectilinear_volume.h"
#include "primitives/shapes.h"
#include "primitives/triangle_mesh.h"
#include "scanline/frame.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

using namespace test;

std::shared_ptr<CurvilinearGrid> generated(const char* name) {
    return std::make_shared<CurvilinearGrid>(make_curvilinear({name, std::nullopt}).grid);
}

// Everything a scene can hold, in the box [−1, 1]³ about the origin.
void add_every_kind(Scene& s) {
    s.objects.push_back(std::make_unique<CurvilinearVolume>(generated("warped_box"), settings(CellStrategy::walk),
                                                            constant_style(0.5)));
    s.objects.push_back(std::make_unique<CurvilinearVolume>(generated("warped_box"), settings(CellStrategy::scanline),
                                                            constant_style(0.5)));
    s.objects.push_back(std::make_unique<TriangleMesh>(make_box(glm::dvec3(2.0)), Transform{}, glm::dvec3(0.8)));
    auto lattice = std::make_shared<RectilinearGrid>(RectilinearGrid::uniform({3, 3, 3}, glm::dvec3(-1.0), glm::dvec3(1.0)));
    lattice->add_field("value", std::vector<float>(lattice->node_count(), 0.5f));
    RectilinearVolumeSettings rectilinear;
    rectilinear.field = "value";
    s.objects.push_back(std::make_unique<RectilinearVolume>(lattice, rectilinear, Transform{}, constant_style(0.5)));
}

TEST(ViewCulling, NothingBehindOrBesideTheCameraIsEverTested) {
    for (Projection projection : {Projection::perspective, Projection::orthographic}) {
        for (const glm::dvec3& look : {glm::dvec3(0, 0, 20), glm::dvec3(20, 0, 10)}) {  // away; beside
            Scene s;
            s.image.width = s.image.height = 32;
            s.camera.projection = projection;
            s.camera.eye = {0.0, 0.0, 3.0};
            s.camera.look_at = look;
            s.camera.view_height = 1.0;
            s.render.adaptive_tolerance = 0.0;
            add_every_kind(s);
            FrameStats stats;
            const Image image = render_frame(s, &stats);
            EXPECT_EQ(stats.element_tests, 0u) << "looking at " << look.x << "," << look.z;
            EXPECT_EQ(stats.objects_in_view, 0u);
            for (int y = 0; y < 32; ++y)
                for (int x = 0; x < 32; ++x) ASSERT_EQ(image.at(x, y).w, 0.0f);
        }
    }
}

TEST(ViewCulling, ObjectsInViewAreCounted) {
    Scene s = orthographic_down_z(8, 3.0);
    s.camera.eye = {0.0, 0.0, 5.0};
    s.camera.look_at = {0.0, 0.0, 0.0};
    add_every_kind(s);
    FrameStats stats;
    render_frame(s, &stats);
    EXPECT_EQ(stats.objects_in_view, 4u);
    EXPECT_GT(stats.element_tests, 0u);
}

}  // namespace
}  // namespace hexray
