// The walk over the intersection list, with stand-in renderables that record
// what they were asked to shade: a surface of fixed colour and opacity, and a
// volume that composites a fixed opacity per unit depth.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scanline/ray_walk.h"

namespace hexray {
namespace {

struct ShadeCall {
    std::uint32_t object;
    double t_begin, t_end;
};

class Recorder : public Renderable {
public:
    Recorder(std::uint32_t id, double alpha, std::vector<ShadeCall>& log) : id_(id), alpha_(alpha), log_(&log) {}
    std::string_view kind() const override { return "recorder"; }
    std::vector<ScreenFootprint> prepare(const Camera&) override { return {}; }
    void intersect(const Ray&, std::span<const ElementId>, std::uint32_t, IntersectionList&) const override {}
    void shade(const Ray&, const Intersection&, const DepthInterval& interval, const ShadeContext&,
               Pixel& pixel) const override {
        log_->push_back({id_, interval.t_begin, interval.t_end});
        const double thickness = interval.t_end - interval.t_begin;
        // A surface composites alpha_; a volume 1 - (1 - alpha_)^thickness.
        const double a = thickness == 0.0 ? alpha_ : 1.0 - std::pow(1.0 - alpha_, thickness);
        pixel.composite(glm::dvec3(1.0), a);
    }

private:
    std::uint32_t id_;
    double alpha_;
    std::vector<ShadeCall>* log_;
};

Intersection event(double t, std::uint32_t object, IntersectionKind kind, std::uint32_t element = 0) {
    return Intersection{t, object, element, kind, 0.0, 0.0};
}

struct Walk {
    std::vector<ShadeCall> log;
    std::vector<std::unique_ptr<Recorder>> owners;
    std::vector<const Renderable*> objects;
    IntersectionList list;
    Pixel pixel{0.99};

    void add_object(double alpha) {
        owners.push_back(std::make_unique<Recorder>(static_cast<std::uint32_t>(owners.size()), alpha, log));
        objects.push_back(owners.back().get());
    }
    void run() {
        list.sort();
        walk_intersections(Ray{}, list, objects, ShadeContext{}, pixel);
    }
};

TEST(RayWalk, AnOpaqueSurfaceEndsTheRay) {
    Walk w;
    w.add_object(1.0);
    w.add_object(1.0);
    w.list.add(event(5.0, 1, IntersectionKind::surface));
    w.list.add(event(2.0, 0, IntersectionKind::surface));
    w.run();
    ASSERT_EQ(w.log.size(), 1u);
    EXPECT_EQ(w.log[0].object, 0u);  // the nearer one, though added second
    EXPECT_DOUBLE_EQ(w.log[0].t_begin, 2.0);
}

TEST(RayWalk, ATranslucentSurfaceLetsTheNextOneShow) {
    Walk w;
    w.add_object(0.5);
    w.add_object(1.0);
    w.list.add(event(1.0, 0, IntersectionKind::surface));
    w.list.add(event(3.0, 1, IntersectionKind::surface));
    w.run();
    ASSERT_EQ(w.log.size(), 2u);
    EXPECT_DOUBLE_EQ(w.pixel.alpha(), 1.0);
}

TEST(RayWalk, AVolumeShadesFromEntryToExit) {
    Walk w;
    w.add_object(0.1);
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(6.0, 0, IntersectionKind::volume_exit));
    w.run();
    ASSERT_EQ(w.log.size(), 1u);
    EXPECT_DOUBLE_EQ(w.log[0].t_begin, 2.0);
    EXPECT_DOUBLE_EQ(w.log[0].t_end, 6.0);
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.9, 4.0), 1e-15);
}

TEST(RayWalk, ASurfaceInsideAVolumeEndsItWithTheVolumeInFrontComposited) {
    Walk w;
    w.add_object(0.1);  // volume
    w.add_object(1.0);  // surface
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(9.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(5.0, 1, IntersectionKind::surface));
    w.run();
    ASSERT_EQ(w.log.size(), 2u);
    EXPECT_EQ(w.log[0].object, 0u);
    EXPECT_DOUBLE_EQ(w.log[0].t_begin, 2.0);
    EXPECT_DOUBLE_EQ(w.log[0].t_end, 5.0);
    EXPECT_EQ(w.log[1].object, 1u);
    EXPECT_DOUBLE_EQ(w.pixel.alpha(), 1.0);
}

TEST(RayWalk, OverlappingVolumesAreBothOpenOverTheirOverlap) {
    Walk w;
    w.add_object(0.1);
    w.add_object(0.2);
    w.list.add(event(1.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(4.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(2.0, 1, IntersectionKind::volume_entry));
    w.list.add(event(6.0, 1, IntersectionKind::volume_exit));
    w.run();
    // [1,2] volume 0; [2,4] both; [4,6] volume 1.
    ASSERT_EQ(w.log.size(), 4u);
    EXPECT_EQ(w.log[0].object, 0u);
    EXPECT_DOUBLE_EQ(w.log[0].t_end, 2.0);
    EXPECT_DOUBLE_EQ(w.log[1].t_begin, 2.0);
    EXPECT_DOUBLE_EQ(w.log[2].t_end, 4.0);
    EXPECT_EQ(w.log[3].object, 1u);
    EXPECT_DOUBLE_EQ(w.log[3].t_begin, 4.0);
    EXPECT_DOUBLE_EQ(w.log[3].t_end, 6.0);
}

TEST(RayWalk, AdjacentCellsShareTheirFaceWithoutAGap) {
    // Exit of cell 0 and entry of cell 1 at the same depth: exits sort first,
    // so the volume is open over [1,2] then [2,3] and never twice over one stretch.
    Walk w;
    w.add_object(0.3);
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry, 1));
    w.list.add(event(1.0, 0, IntersectionKind::volume_entry, 0));
    w.list.add(event(2.0, 0, IntersectionKind::volume_exit, 0));
    w.list.add(event(3.0, 0, IntersectionKind::volume_exit, 1));
    w.run();
    ASSERT_EQ(w.log.size(), 2u);
    EXPECT_DOUBLE_EQ(w.log[0].t_end, 2.0);
    EXPECT_DOUBLE_EQ(w.log[1].t_begin, 2.0);
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.7, 2.0), 1e-15);
}

TEST(RayWalk, StopsOnceThePixelIsOpaque) {
    Walk w;
    w.add_object(0.999);
    w.add_object(1.0);
    w.list.add(event(0.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(10.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(11.0, 1, IntersectionKind::surface));
    w.run();
    EXPECT_EQ(w.log.size(), 1u);
    EXPECT_TRUE(w.pixel.is_opaque());
}

TEST(IntersectionList, SortsByDepthThenKindThenOwner) {
    IntersectionList list;
    list.add(event(1.0, 2, IntersectionKind::volume_entry));
    list.add(event(1.0, 1, IntersectionKind::surface));
    list.add(event(1.0, 0, IntersectionKind::surface));
    list.add(event(1.0, 3, IntersectionKind::volume_exit));
    list.add(event(0.5, 9, IntersectionKind::volume_entry));
    list.sort();
    const auto& e = list.entries();
    EXPECT_EQ(e[0].object, 9u);
    EXPECT_EQ(e[1].kind, IntersectionKind::volume_exit);
    EXPECT_EQ(e[2].object, 0u);
    EXPECT_EQ(e[3].object, 1u);
    EXPECT_EQ(e[4].kind, IntersectionKind::volume_entry);
}

}  // namespace
}  // namespace hexray
