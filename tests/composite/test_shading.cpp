#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "composite/shading.h"
#include "composite/volume_style.h"

#include "support/light_builders.h"

namespace hexray {
namespace {

// Normalising, a dot product, a pow: a few roundings on values of order 1.
constexpr double kRounding = 1e-14;

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tolerance = kRounding) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << "channel " << c;
}

using test::ambient;
using test::directional;
using test::point;

const glm::dvec3 kAlbedo(0.8, 0.5, 0.25);
const glm::dvec3 kUp(0.0, 0.0, 1.0);

TEST(Shading, LambertAmbientIgnoresTheNormal) {
    const std::vector<Light> lights = {ambient(0.5, {1.0, 0.5, 0.0})};
    for (glm::dvec3 n : {kUp, -kUp, glm::dvec3(1.0, 0.0, 0.0)})
        expect_near(shade_lambert(kAlbedo, glm::dvec3(3.0), n, lights),
                    kAlbedo * 0.5 * glm::dvec3(1.0, 0.5, 0.0));
}

TEST(Shading, LambertDirectionalIsTheCosine) {
    // The light travels along (0, −1, −1): towards it is (0, 1, 1)/√2, 45° off the normal.
    const std::vector<Light> lights = {directional({0.0, -1.0, -1.0}, 2.0)};
    expect_near(shade_lambert(kAlbedo, glm::dvec3(0.0), kUp, lights), kAlbedo * 2.0 * std::sqrt(0.5));
    // Straight down onto the surface: the full intensity; the direction need not be unit length.
    expect_near(
        shade_lambert(kAlbedo, glm::dvec3(0.0), kUp, std::vector<Light>{directional({0.0, 0.0, -7.0})}),
        kAlbedo);
    // Grazing: nothing.
    expect_near(
        shade_lambert(kAlbedo, glm::dvec3(0.0), kUp, std::vector<Light>{directional({1.0, 0.0, 0.0})}),
        glm::dvec3(0.0));
}

TEST(Shading, LambertPointLightHasNoFalloff) {
    // From (1, 2, 0) the light at (4, 2, 4) is 5 away along (3, 0, 4)/5: cosine 0.8.
    const glm::dvec3 p(1.0, 2.0, 0.0);
    const std::vector<Light> lights = {point({4.0, 2.0, 4.0}, 1.5, {1.0, 1.0, 0.5})};
    expect_near(shade_lambert(kAlbedo, p, kUp, lights), kAlbedo * 1.5 * 0.8 * glm::dvec3(1.0, 1.0, 0.5));
    // Ten times as far along the same direction: the same light.
    const std::vector<Light> far = {point(p + 10.0 * glm::dvec3(3.0, 0.0, 4.0), 1.5, {1.0, 1.0, 0.5})};
    expect_near(shade_lambert(kAlbedo, p, kUp, far), kAlbedo * 1.5 * 0.8 * glm::dvec3(1.0, 1.0, 0.5));
    EXPECT_NEAR(glm::length(direction_to_light(lights[0], p) - glm::dvec3(0.6, 0.0, 0.8)), 0.0, kRounding);
}

TEST(Shading, LambertBackFacingLightGivesZero) {
    const std::vector<Light> below = {directional({0.0, 0.0, 1.0}), point({0.0, 0.0, -3.0}),
                                      directional({0.3, 0.2, 0.5})};
    EXPECT_EQ(shade_lambert(kAlbedo, glm::dvec3(0.0), kUp, below), glm::dvec3(0.0));
}

TEST(Shading, LambertSumsItsLights) {
    const std::vector<Light> lights = {ambient(0.2), directional({0.0, 0.0, -1.0}, 0.5),
                                       point({0.0, 3.0, 3.0}, 1.0, {0.0, 1.0, 0.0}),
                                       directional({0.0, 0.0, 1.0}, 9.0)};  // from behind: nothing
    const glm::dvec3 want =
        kAlbedo * (glm::dvec3(0.2) + glm::dvec3(0.5) + std::sqrt(0.5) * glm::dvec3(0.0, 1.0, 0.0));
    expect_near(shade_lambert(kAlbedo, glm::dvec3(0.0), kUp, lights), want);
}

// A viewer and a light in the xz plane, at angles from the normal (z).
glm::dvec3 at_angle(double radians) { return {std::sin(radians), 0.0, std::cos(radians)}; }

TEST(Shading, PhongAmbientTermAlone) {
    const Material m{0.25, 0.0, 0.0, 10.0};
    const std::vector<Light> lights = {ambient(0.8, {1.0, 0.5, 1.0}), ambient(0.4)};
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, kUp, lights, m),
                kAlbedo * 0.25 * (0.8 * glm::dvec3(1.0, 0.5, 1.0) + glm::dvec3(0.4)));
    // Material ambient 0 switches it off.
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, kUp, lights, Material{0.0, 0.7, 0.3, 10.0}),
                glm::dvec3(0.0));
}

TEST(Shading, PhongDiffuseTermAlone) {
    const Material m{0.0, 0.6, 0.0, 10.0};
    const double theta = std::numbers::pi / 3.0;  // cosine 1/2
    const std::vector<Light> lights = {directional(-at_angle(theta), 2.0, {0.5, 1.0, 1.0})};
    // Whatever the viewer, when the normal faces it.
    for (double view : {0.0, 0.4, -1.2})
        expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(view), lights, m),
                    kAlbedo * 0.6 * 2.0 * 0.5 * glm::dvec3(0.5, 1.0, 1.0));
}

TEST(Shading, PhongSpecularTermAloneUsesTheHalfVector) {
    const Material m{0.0, 0.0, 0.5, 20.0};
    const double theta = 0.5;
    const std::vector<Light> lights = {directional(-at_angle(theta), 1.5)};
    // The viewer at the mirror angle: the half vector is the normal, the peak.
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(-theta), lights, m),
                glm::dvec3(0.5 * 1.5));
    // Elsewhere the half vector sits at (θ + φ)/2 from the normal; specular is
    // not tinted by the albedo.
    for (double phi : {-1.2, -0.7, -0.2, 0.0, 0.3, 0.9}) {
        const double n_dot_h = std::cos((theta + phi) / 2.0);
        expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(phi), lights, m),
                    glm::dvec3(0.5 * 1.5 * std::pow(n_dot_h, 20.0)));
    }
    // The mirror direction is the maximum over a sweep of viewers.
    double best = -1.0, best_phi = 0.0;
    for (double phi = -1.5; phi <= 1.5; phi += 1e-3) {
        const double s = shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(phi), lights, m).x;
        if (s > best) best = s, best_phi = phi;
    }
    EXPECT_NEAR(best_phi, -theta, 1e-3);  // the sweep's step
}

TEST(Shading, PhongTermsAddUp) {
    const Material m{0.2, 0.5, 0.4, 8.0};
    const double theta = 0.6, phi = -0.2;
    const std::vector<Light> lights = {ambient(0.5), point(10.0 * at_angle(theta), 1.2, {1.0, 0.9, 0.8})};
    const glm::dvec3 radiance = 1.2 * glm::dvec3(1.0, 0.9, 0.8);
    const glm::dvec3 want = kAlbedo * (0.2 * glm::dvec3(0.5) + 0.5 * std::cos(theta) * radiance) +
                            0.4 * std::pow(std::cos((theta + phi) / 2.0), 8.0) * radiance;
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(phi), lights, m), want);
    // The default Material's coefficients are the ones documented.
    const Material d;
    EXPECT_EQ(d.ambient, 0.3);
    EXPECT_EQ(d.diffuse, 0.7);
    EXPECT_EQ(d.specular, 0.3);
    EXPECT_EQ(d.shininess, 32.0);
}

TEST(Shading, PhongFlipsTheNormalToFaceTheViewer) {
    const Material m{0.2, 0.5, 0.4, 8.0};
    const std::vector<Light> lights = {ambient(0.3), directional(-at_angle(0.4))};
    const glm::dvec3 viewer = at_angle(-0.1);
    const glm::dvec3 up = shade_phong(kAlbedo, glm::dvec3(0.0), kUp, viewer, lights, m);
    const glm::dvec3 down = shade_phong(kAlbedo, glm::dvec3(0.0), -kUp, viewer, lights, m);
    EXPECT_EQ(up, down);
    EXPECT_GT(up.x, kAlbedo.x * 0.2 * 0.3 + 0.1);  // lit, not just ambient
}

TEST(Shading, PhongLightBehindTheSurfaceGivesNeitherDiffuseNorSpecular) {
    const Material m{0.2, 0.5, 0.4, 8.0};
    // Viewer above, light from below: after facing the viewer the normal is
    // up, and the light reaches only the far side.
    const std::vector<Light> lights = {ambient(0.5), directional(at_angle(0.3)), point({0.0, 0.0, -4.0})};
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), kUp, at_angle(0.2), lights, m), kAlbedo * 0.2 * 0.5);
    expect_near(shade_phong(kAlbedo, glm::dvec3(0.0), -kUp, at_angle(0.2), lights, m), kAlbedo * 0.2 * 0.5);
}

}  // namespace
}  // namespace hexray
