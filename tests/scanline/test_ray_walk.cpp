// The walk over the intersection list, with stand-in renderables that record
// what they were asked: a surface of fixed colour and opacity, and a volume
// of a constant field whose transfer function gives a fixed opacity per unit
// depth; the ray integrator composites the volume.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scanline/ray_walk.h"

namespace hexray {
namespace {

struct ShadeCall {
    std::uint32_t object;
    double t;  // a surface's hit, or a point a volume was asked its value at
};

VolumeStyle constant_style(double alpha, glm::dvec3 color, Integration integration) {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, color}, {1.0, color}}, {{0.0, alpha}, {1.0, alpha}}, 1.0);
    style.integration = integration;
    return style;
}

class Recorder : public Renderable, public VolumeSource {
public:
    Recorder(std::uint32_t id, double alpha, std::vector<ShadeCall>& log, glm::dvec3 color, Integration integration)
        : VolumeSource(constant_style(alpha, color, integration), false),
          id_(id),
          alpha_(alpha),
          color_(color),
          log_(&log) {}
    std::string_view kind() const override { return "recorder"; }
    std::vector<ScreenFootprint> prepare(const Camera&) override { return {}; }
    void intersect(const Ray&, std::span<const ElementId>, std::uint32_t, IntersectionList&) const override {}
    void shade(const Ray&, const Intersection& hit, const DepthInterval&, const ShadeContext&,
               Pixel& pixel) const override {
        log_->push_back({id_, hit.t});
        pixel.composite(color_, alpha_);
    }
    const VolumeSource* volume_source() const override { return this; }
    void values_along(const Ray&, std::uint32_t, std::span<const double> t, FieldRole, VolumeRayState&,
                      std::span<double> out, std::span<std::uint8_t>) const override {
        for (std::size_t i = 0; i < t.size(); ++i) {
            log_->push_back({id_, t[i]});
            out[i] = 0.5;
        }
    }
    void gradients_along(const Ray&, std::uint32_t, std::span<const double>, std::span<glm::dvec3> out) const override {
        for (auto& g : out) g = glm::dvec3(0.0);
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
    explicit Walk(Integration integration = Integration::sampled) : integration(integration) {}
    Integration integration;
    std::vector<ShadeCall> log;
    std::vector<std::unique_ptr<Recorder>> owners;
    std::vector<const Renderable*> objects;
    IntersectionList list;
    Pixel pixel{0.99};

    void add_object(double alpha, glm::dvec3 color = glm::dvec3(1.0)) {
        owners.push_back(
            std::make_unique<Recorder>(static_cast<std::uint32_t>(owners.size()), alpha, log, color, integration));
        objects.push_back(owners.back().get());
    }
    void run(double dt = 1.0) {
        list.sort();
        std::vector<const VolumeSource*> sources;
        for (const Renderable* o : objects) sources.push_back(o->volume_source());
        const IntegratorSetup setup(sources, Integration::sampled, {}, SamplePositions{0.0, dt});
        RayIntegrator integrator(setup);
        walk_intersections(Ray{}, list, objects, ShadeContext{{}, SamplePositions{0.0, dt}}, integrator, pixel);
    }
    std::vector<double> positions(std::uint32_t object) const {
        std::vector<double> out;
        for (const ShadeCall& c : log)
            if (c.object == object) out.push_back(c.t);
        return out;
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
    EXPECT_DOUBLE_EQ(w.log[0].t, 2.0);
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
    EXPECT_EQ(w.positions(0), (std::vector<double>{2.0, 3.0, 4.0, 5.0}));
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.9, 4.0), 1e-15);
}

TEST(RayWalk, SampleLengthsAddUpToTheSpanForAnyStep) {
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
        for (double dt : {0.5, 0.1, 0.01, 0.37}) {
            Walk w(integration);
            w.add_object(0.3);
            w.list.add(event(1.23, 0, IntersectionKind::volume_entry));
            w.list.add(event(3.71, 0, IntersectionKind::volume_exit));
            w.run(dt);
            EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.7, 2.48), 1e-12) << dt;
            EXPECT_NEAR(w.pixel.color().x, 1.0 - std::pow(0.7, 2.48), 1e-12) << dt;
        }
}

TEST(RayWalk, ASpanShorterThanTheStepIsSampledOnceAtItsMiddle) {
    Walk w;
    w.add_object(0.5);
    w.list.add(event(2.2, 0, IntersectionKind::volume_entry));
    w.list.add(event(2.7, 0, IntersectionKind::volume_exit));
    w.run();
    EXPECT_EQ(w.positions(0), (std::vector<double>{2.45}));
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.5, 0.5), 1e-15);
}

TEST(RayWalk, PreintegrationEvaluatesEachStretchAtItsEndsAndThirds) {
    Walk w(Integration::preintegrated);
    w.add_object(0.5);
    w.list.add(event(2.25, 0, IntersectionKind::volume_entry));
    w.list.add(event(3.75, 0, IntersectionKind::volume_exit));
    w.run();
    // Breakpoints 2.25, 3 (the shared position), 3.75.
    const std::vector<double> expected{2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75};
    const std::vector<double> got = w.positions(0);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-15) << i;
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.5, 1.5), 1e-15);
}

TEST(RayWalk, ASurfaceInsideAVolumeEndsItWithTheVolumeInFrontComposited) {
    for (const Integration integration : {Integration::sampled, Integration::preintegrated}) {
        Walk w(integration);
        w.add_object(0.1);  // volume
        w.add_object(1.0);  // surface
        w.list.add(event(2.0, 0, IntersectionKind::volume_entry));
        w.list.add(event(9.0, 0, IntersectionKind::volume_exit));
        w.list.add(event(5.0, 1, IntersectionKind::surface));
        w.run();
        ASSERT_FALSE(w.positions(1).empty());
        EXPECT_DOUBLE_EQ(w.positions(1).back(), 5.0);
        for (double t : w.positions(0)) EXPECT_LE(t, 5.0);
        const double volume_alpha = 1.0 - std::pow(0.9, 3.0);
        EXPECT_NEAR(w.pixel.color().x, volume_alpha + (1.0 - volume_alpha), 1e-15);
        EXPECT_DOUBLE_EQ(w.pixel.alpha(), 1.0);
    }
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
    // Inside the overlap both volumes are asked at the same positions.
    EXPECT_EQ(w.positions(0), (std::vector<double>{1.0, 2.0, 3.0}));
    EXPECT_EQ(w.positions(1), (std::vector<double>{2.0, 3.0, 4.0, 5.0}));
    EXPECT_NEAR(w.pixel.alpha(), 1.0 - std::pow(0.9, 3.0) * std::pow(0.8, 4.0), 1e-12);
}

TEST(RayWalk, OverlappingVolumesGiveTheSamePixelInEitherOrder) {
    for (const Integration integration : {Integration::sampled, Integration::preintegrated}) {
        Pixel pixels[2];
        for (int order = 0; order < 2; ++order) {
            Walk w(integration);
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
        EXPECT_NEAR(pixels[0].alpha(), 1.0 - std::pow(0.7 * 0.4, 2.5), 1e-12);
    }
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
    EXPECT_EQ(w.positions(0), (std::vector<double>{1.0, 2.0}));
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
    // Transparency 0.1^0.5, 0.1^1.5, then 0.1^2.5 < 0.01: the surface is never shaded.
    EXPECT_TRUE(w.positions(1).empty());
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
