// The ray integrator with stand-in volumes whose field is a known function
// of depth along the ray: crossings between blocks of one group, the two
// integrations' agreement where the answer is known, and batching.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "composite/ray_integrator.h"

namespace hexray {
namespace {

// A volume whose field at ray depth t is f(t) (the ray starts at the origin
// along x, so the world point's x is t).
class DepthField : public VolumeSource {
public:
    DepthField(VolumeStyle style, std::function<double(double)> f) : VolumeSource(std::move(style), false), f_(f) {}
    void values_along(const Ray& ray, std::uint32_t, std::span<const double> t, FieldRole, VolumeRayState&,
                      std::span<double> out, std::span<std::uint8_t>) const override {
        ++batches;
        for (std::size_t i = 0; i < t.size(); ++i) out[i] = f_(ray.at(t[i]).x);
    }
    void gradients_along(const Ray& ray, std::uint32_t, std::span<const double> t,
                         std::span<glm::dvec3> out) const override {
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double x = ray.at(t[i]).x, h = 1e-6;
            out[i] = {(f_(x + h) - f_(x - h)) / (2 * h), 0.0, 0.0};
        }
    }
    mutable int batches = 0;

private:
    std::function<double(double)> f_;
};

VolumeStyle iso_style(double level) {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.0}});  // invisible medium
    style.isosurfaces = {Isosurface{level, glm::dvec3(1.0), 0.5}};
    return style;
}

Ray along_x() {
    Ray ray;
    ray.direction = {1.0, 0.0, 0.0};
    return ray;
}

// Two blocks meeting at depth 1 (block A over [0, 1], B over [1, 2]), field
// f(t) = t, an isosurface at `level`; returns the crossings found.
std::vector<double> crossings_of_two_blocks(double level, bool same_group, Integration integration, double dt) {
    DepthField a(iso_style(level), [](double t) { return t; });
    DepthField b(iso_style(level), [](double t) { return t; });
    if (same_group) b.set_volume_group(a.volume_group());
    const IntegratorSetup setup({&a, &b}, integration, {}, SamplePositions{0.0, dt});
    RayIntegrator integrator(setup);
    integrator.keep_crossings(true);
    Pixel pixel(2.0);
    integrator.begin_ray(along_x());
    integrator.enter({0.0, 0, 0, 0.0});
    integrator.integrate(0.0, 1.0, pixel);
    integrator.leave(1.0, 0, 0);
    integrator.enter({1.0, 1, 0, 0.0});
    integrator.integrate(1.0, 2.0, pixel);
    integrator.leave(2.0, 1, 0);
    return integrator.crossings();
}

TEST(RayIntegrator, ACrossingExactlyOnABlockBoundaryIsFoundOnce) {
    for (const Integration integration : {Integration::sampled, Integration::preintegrated})
        for (double dt : {0.25, 0.1, 0.3, 0.7}) {
            const auto found = crossings_of_two_blocks(1.0, true, integration, dt);
            ASSERT_EQ(found.size(), 1u) << dt;
            EXPECT_NEAR(found[0], 1.0, 1e-9 * dt) << dt;
        }
}

TEST(RayIntegrator, BlocksOfOneGroupShareTheLastValueAcrossTheirBoundary) {
    // Sampled at 0.25 from 0: A's last sample is at 0.75, B's first at 1.0;
    // the level 0.9 lies between them. Kept per object (separate groups)
    // the crossing is lost; per group it is found.
    EXPECT_TRUE(crossings_of_two_blocks(0.9, false, Integration::sampled, 0.25).empty());
    const auto found = crossings_of_two_blocks(0.9, true, Integration::sampled, 0.25);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(found[0], 0.9, 1e-7);
}

TEST(RayIntegrator, AGapInTheGroupForgetsTheLastValue) {
    DepthField a(iso_style(1.5), [](double t) { return t; });
    const IntegratorSetup setup({&a}, Integration::sampled, {}, SamplePositions{0.0, 0.25});
    RayIntegrator integrator(setup);
    integrator.keep_crossings(true);
    Pixel pixel(2.0);
    integrator.begin_ray(along_x());
    integrator.enter({0.0, 0, 0, 0.0});
    integrator.integrate(0.0, 1.0, pixel);
    integrator.leave(1.0, 0, 0);
    integrator.enter({2.0, 0, 1, 0.0});  // the object again, after a gap
    integrator.integrate(2.0, 3.0, pixel);
    EXPECT_TRUE(integrator.crossings().empty());
}

TEST(RayIntegrator, PreintegrationIsExactForALinearFieldWhereSamplingIsNot) {
    // A narrow shell (width 0.05 about 0.5) crossed by f(t) = t at any step:
    // the shell spans 0.1 of depth. Pre-integrated: exactly 1 − 0.4^(0.1/unit).
    const TransferFunction shell = make_shell_transfer({Shell{0.5, 0.05, glm::dvec3(1.0), 0.6}}, 0.5);
    VolumeStyle style;
    style.transfer = shell;
    DepthField v(style, [](double t) { return t; });
    const double expected = 1.0 - std::pow(0.4, 0.1 / 0.5);
    for (double dt : {0.01, 0.07, 0.3, 1.0}) {
        const IntegratorSetup setup({&v}, Integration::preintegrated, {}, SamplePositions{0.0, dt});
        RayIntegrator integrator(setup);
        Pixel pixel;
        integrator.begin_ray(along_x());
        integrator.enter({0.0, 0, 0, 0.0});
        integrator.integrate(0.0, 1.0, pixel);
        EXPECT_NEAR(pixel.alpha(), expected, 1e-14) << dt;
    }
}

TEST(RayIntegrator, ACubicFieldIsSubdividedUntilNearlyLinear) {
    // f(t) = t³ on [0, 1] through a linear opacity map: against the slab sum.
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}, {1.0, glm::dvec3(1.0)}}, {{0.0, 0.0}, {1.0, 0.9}});
    DepthField v(style, [](double t) { return t * t * t; });
    const IntegratorSetup setup({&v}, Integration::preintegrated, {}, SamplePositions{0.0, 1.0});
    RayIntegrator integrator(setup);
    Pixel pixel;
    integrator.begin_ray(along_x());
    integrator.enter({0.0, 0, 0, 0.0});
    integrator.integrate(0.0, 1.0, pixel);
    double transmitted = 1.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) / n;
        transmitted *= std::pow(1.0 - 0.9 * t * t * t, 1.0 / n);
    }
    // The tolerance is 1/32 of the map's resolution (1): the value may err by
    // that much, the opacity by less.
    EXPECT_NEAR(pixel.alpha(), 1.0 - transmitted, 2e-3);
    EXPECT_GT(v.batches, 1);  // subdivided
}

TEST(RayIntegrator, ValuesComeInBatchesNotOneCallPerSample) {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0)}}, {{0.0, 0.01}});
    DepthField v(style, [](double) { return 0.5; });
    for (const Integration integration : {Integration::sampled, Integration::preintegrated}) {
        v.batches = 0;
        const IntegratorSetup setup({&v}, integration, {}, SamplePositions{0.0, 0.01});
        RayIntegrator integrator(setup);
        Pixel pixel;
        integrator.begin_ray(along_x());
        integrator.enter({0.0, 0, 0, 0.0});
        integrator.integrate(0.0, 1.0, pixel);  // 100 positions
        EXPECT_LE(v.batches, 7);
    }
}

}  // namespace
}  // namespace hexray
