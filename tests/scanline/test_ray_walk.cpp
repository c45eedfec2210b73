// The walk over the intersection list, with stand-in renderables that record
// what they were asked to shade: a surface of fixed colour and opacity, and a
// volume that composites a fixed opacity per unit depth.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "composite/sample_mix.h"
#include "scanline/ray_walk.h"

namespace hexray {
namespace {

struct ShadeCall {
    std::uint32_t object;
    double t_begin, t_end;  // a surface: t, t; a volume sample: t, t + length
};

class Recorder : public Renderable {
public:
    Recorder(std::uint32_t id, double alpha, std::vector<ShadeCall>& log, glm::dvec3 color = glm::dvec3(1.0))
        : id_(id), alpha_(alpha), color_(color), log_(&log) {}
    std::string_view kind() const override { return "recorder"; }
    std::vector<ScreenFootprint> prepare(const Camera&) override { return {}; }
    void intersect(const Ray&, std::span<const ElementId>, std::uint32_t, IntersectionList&) const override {}
    void shade(const Ray&, const Intersection&, const DepthInterval& interval, const ShadeContext&,
               Pixel& pixel) const override {
        log_->push_back({id_, interval.t_begin, interval.t_end});
        pixel.composite(color_, alpha_);
    }
    // A medium of opacity alpha_ per unit length.
    void sample(const Ray&, const Intersection&, double t, double length, const ShadeContext&, VolumeRayState&,
                SampleMix& mix) const override {
        log_->push_back({id_, t, t + length});
        const double a = 1.0 - std::pow(1.0 - alpha_, length);
        mix.add_medium(color_ * a, a);
    }

private:
    std::uint32_t id_;
    double alpha_;
    glm::dvec3 color_;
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

    void add_object(double alpha, glm::dvec3 color = glm::dvec3(1.0)) {
        owners.push_back(std::make_unique<Recorder>(static_cast<std::uint32_t>(owners.size()), alpha, log, color));
        objects.push_back(owners.back().get());
    }
    void run(double dt = 1.0) {
        list.sort();
        walk_intersections(Ray{}, list, objects, ShadeContext{{}, SamplePositions{0.0, dt}}, pixel);
    }
    double length_sampled(std::uint32_t object) const {
        double sum = 0.0;
        for (const ShadeCall& c : log)
            if (c.object == object) sum += c.t_end - c.t_begin;
        return sum;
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

TEST(RayWalk, AVolumeIsSampledAtTheSharedPositionsFromEntryToExit) {
    Walk w;
    w.add_object(0.1);
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(6.0, 0, IntersectionKind::volume_exit));
    w.run();
    // Positions 2, 3, 4, 5; each stands for the ray nearest to it, cut at the span's ends.
    ASSERT_EQ(w.log.size(), 4u);
    const double expected[4][2] = {{2.0, 2.5}, {3.0, 4.0}, {4.0, 5.0}, {5.0, 6.5}};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(w.log[i].t_begin, expected[i][0]);
        EXPECT_DOUBLE_EQ(w.log[i].t_end, expected[i][1]);
    }
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.9, 4.0), 1e-15);
}

TEST(RayWalk, SampleLengthsAddUpToTheSpanForAnyStep) {
    for (double dt : {0.5, 0.1, 0.01, 0.37}) {
        Walk w;
        w.add_object(0.3);
        w.list.add(event(1.23, 0, IntersectionKind::volume_entry));
        w.list.add(event(3.71, 0, IntersectionKind::volume_exit));
        w.run(dt);
        EXPECT_NEAR(w.length_sampled(0), 2.48, 1e-12) << dt;
        EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.7, 2.48), 1e-12) << dt;
    }
}

TEST(RayWalk, ASpanShorterThanTheStepIsSampledOnceAtItsMiddle) {
    Walk w;
    w.add_object(0.5);
    w.list.add(event(2.2, 0, IntersectionKind::volume_entry));
    w.list.add(event(2.7, 0, IntersectionKind::volume_exit));
    w.run();
    ASSERT_EQ(w.log.size(), 1u);
    EXPECT_DOUBLE_EQ(w.log[0].t_begin, 2.45);
    EXPECT_NEAR(w.log[0].t_end - w.log[0].t_begin, 0.5, 1e-15);
}

TEST(RayWalk, ASurfaceInsideAVolumeEndsItWithTheVolumeInFrontComposited) {
    Walk w;
    w.add_object(0.1);  // volume
    w.add_object(1.0);  // surface
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(9.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(5.0, 1, IntersectionKind::surface));
    w.run();
    ASSERT_EQ(w.log.size(), 4u);  // samples at 2, 3, 4 over [2, 5], then the surface
    EXPECT_NEAR(w.length_sampled(0), 3.0, 1e-15);
    EXPECT_EQ(w.log[3].object, 1u);
    EXPECT_DOUBLE_EQ(w.log[3].t_begin, 5.0);
    const double volume_alpha = 1.0 - std::pow(0.9, 3.0);
    EXPECT_NEAR(w.pixel.color().x, volume_alpha + (1.0 - volume_alpha), 1e-15);
    EXPECT_DOUBLE_EQ(w.pixel.alpha(), 1.0);
}

TEST(RayWalk, OverlappingVolumesAreSampledTogetherOverTheirOverlap) {
    Walk w;
    w.add_object(0.1);
    w.add_object(0.2);
    w.list.add(event(1.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(4.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(2.0, 1, IntersectionKind::volume_entry));
    w.list.add(event(6.0, 1, IntersectionKind::volume_exit));
    w.run();
    EXPECT_NEAR(w.length_sampled(0), 3.0, 1e-15);
    EXPECT_NEAR(w.length_sampled(1), 4.0, 1e-15);
    // Inside the overlap both volumes are asked at the same positions.
    std::vector<double> positions0, positions1;
    for (const ShadeCall& c : w.log) (c.object == 0 ? positions0 : positions1).push_back(c.t_begin);
    EXPECT_EQ(positions0, (std::vector<double>{1.0, 2.0, 3.0}));
    EXPECT_EQ(positions1, (std::vector<double>{2.0, 3.0, 4.0, 5.0}));
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.9, 3.0) * std::pow(0.8, 4.0), 1e-12);
}

TEST(RayWalk, OverlappingVolumesGiveTheSamePixelInEitherOrder) {
    Pixel pixels[2];
    for (int order = 0; order < 2; ++order) {
        Walk w;
        const glm::dvec3 red{1, 0, 0}, blue{0, 0, 1};
        w.add_object(order == 0 ? 0.3 : 0.6, order == 0 ? red : blue);
        w.add_object(order == 0 ? 0.6 : 0.3, order == 0 ? blue : red);
        for (std::uint32_t o = 0; o < 2; ++o) {
            w.list.add(event(1.0, o, IntersectionKind::volume_entry));
            w.list.add(event(3.5, o, IntersectionKind::volume_exit));
        }
        w.run(0.5);
        pixels[order] = w.pixel;
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixels[0].color()[c], pixels[1].color()[c], 1e-15);
    EXPECT_NEAR(pixels[0].alpha(), pixels[1].alpha(), 1e-15);
}

TEST(RayWalk, AdjacentCellsShareTheirFaceWithoutAGap) {
    // Exit of cell 0 and entry of cell 1 at the same depth: exits sort first,
    // so the object is open over [1, 2] then [2, 3], never twice over one stretch.
    Walk w;
    w.add_object(0.3);
    w.list.add(event(2.0, 0, IntersectionKind::volume_entry, 1));
    w.list.add(event(1.0, 0, IntersectionKind::volume_entry, 0));
    w.list.add(event(2.0, 0, IntersectionKind::volume_exit, 0));
    w.list.add(event(3.0, 0, IntersectionKind::volume_exit, 1));
    w.run();
    ASSERT_EQ(w.log.size(), 2u);
    EXPECT_NEAR(w.length_sampled(0), 2.0, 1e-15);
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.7, 2.0), 1e-15);
}

TEST(RayWalk, StopsOnceThePixelIsOpaque) {
    Walk w;
    w.add_object(0.9);
    w.add_object(1.0);
    w.list.add(event(0.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(10.0, 0, IntersectionKind::volume_exit));
    w.list.add(event(11.0, 1, IntersectionKind::surface));
    w.run();
    EXPECT_EQ(w.log.size(), 3u);  // transparency 0.1^0.5, 0.1^1.5, then 0.1^2.5 < 0.01
    EXPECT_TRUE(w.pixel.is_opaque());
}

TEST(RayWalk, NoVolumeStepMeansNoSamples) {
    Walk w;
    w.add_object(0.5);
    w.list.add(event(1.0, 0, IntersectionKind::volume_entry));
    w.list.add(event(2.0, 0, IntersectionKind::volume_exit));
    w.run(0.0);
    EXPECT_TRUE(w.log.empty());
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
