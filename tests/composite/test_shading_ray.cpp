// RayPhong, one ray's Phong in float without branches on the normal's side:
// it must be shade_phong (composite/shading.h) within float rounding for
// every side of the gradient a light and the viewer can be on.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "composite/shading.h"
#include "composite/shading_ray.h"
#include "composite/volume_style.h"

#include "support/light_builders.h"

namespace hexray {
namespace {

using test::ambient;
using test::directional;

// Gradients all round the unit sphere (and scaled off unit length), against
// two lights and an ambient one: each gradient faces, or faces away from,
// the viewer and each light, and its half vectors.
TEST(RayPhong, IsShadePhongOnEverySideOfTheGradient) {
    const glm::dvec3 direction = glm::normalize(glm::dvec3(-0.3, -0.5, -1.0));
    const std::vector<Light> lights = {directional({0.2, -1.0, -0.3}, 0.8, {1.0, 0.9, 0.7}),
                                       directional({-0.9, 0.1, 0.4}, 0.5, {0.3, 0.5, 1.0}), ambient(0.25)};
    for (const double shininess : {32.0, 7.5}) {  // by squaring, and std::pow
        Material m;
        m.ambient = 0.3, m.diffuse = 0.7, m.specular = 0.6, m.shininess = shininess;
        const auto phong = RayPhong::for_ray(direction, lights, m, 0.0, true);
        ASSERT_TRUE(phong.has_value());
        const glm::dvec3 albedo(0.9, 0.5, 0.2);
        int facing_away = 0, unlit_by_first = 0;
        for (int a = 0; a < 24; ++a)
            for (int b = 0; b < 12; ++b) {
                const double theta = (b + 0.5) * 3.14159265358979 / 12.0, phi = a * 2.0 * 3.14159265358979 / 24.0;
                const glm::dvec3 unit(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
                const glm::dvec3 g = unit * (0.01 + a * 0.37);  // any length: it is normalised
                const glm::dvec3 want = shade_phong(albedo, glm::dvec3(0.0), unit, -direction, lights, m);
                const glm::vec3 got = phong->shade(glm::vec3(albedo), glm::vec3(g));
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 2e-6) << a << " " << b << " channel " << c;
                facing_away += glm::dot(unit, -direction) < 0.0;
                const glm::dvec3 n = glm::dot(unit, -direction) < 0.0 ? -unit : unit;
                unlit_by_first += glm::dot(n, -lights[0].direction) <= 0.0;
            }
        EXPECT_GT(facing_away, 50);  // both branches of every select were taken
        EXPECT_GT(unlit_by_first, 50);
    }
}

// shade4 is shade() four lanes at a time: the same bits in every lane,
// whichever mix of lit, unlit (zero or sub-threshold gradient) and
// back-facing samples share a call, for either way of raising the power.
TEST(RayPhong, FourAtOnceIsShadeLaneByLane) {
    const std::vector<Light> lights = {directional({0.2, -1.0, -0.3}, 0.8, {1.0, 0.9, 0.7}),
                                       directional({-0.9, 0.1, 0.4}, 0.5, {0.3, 0.5, 1.0}), ambient(0.25)};
    for (const double shininess : {32.0, 7.5}) {
        Material m;
        m.specular = 0.6, m.shininess = shininess;
        const auto phong = RayPhong::for_ray(glm::dvec3(-0.3, -0.5, -1.0), lights, m, 0.05, true);
        ASSERT_TRUE(phong.has_value());
        int checked = 0, untouched = 0;
        for (int call = 0; call < 64; ++call) {
            RayPhong::Lanes r, g, b, gx, gy, gz;
            glm::vec3 albedo[4], gradient[4];
            for (int i = 0; i < 4; ++i) {
                const float a = 0.37f * static_cast<float>(4 * call + i);
                albedo[i] = glm::vec3(0.5f + 0.5f * std::sin(a), 0.5f + 0.4f * std::cos(1.3f * a), 0.3f);
                gradient[i] = glm::vec3(std::sin(a) * std::cos(2.1f * a), std::sin(a) * std::sin(2.1f * a), std::cos(a)) *
                              (0.02f * static_cast<float>(call % 5));  // 0, below and above the threshold
                r[i] = albedo[i].x, g[i] = albedo[i].y, b[i] = albedo[i].z;
                gx[i] = gradient[i].x, gy[i] = gradient[i].y, gz[i] = gradient[i].z;
            }
            phong->shade4(r, g, b, gx, gy, gz);
            for (int i = 0; i < 4; ++i) {
                const glm::vec3 want = phong->shade(albedo[i], gradient[i]);
                EXPECT_EQ(r[i], want.x) << call << " lane " << i;
                EXPECT_EQ(g[i], want.y) << call << " lane " << i;
                EXPECT_EQ(b[i], want.z) << call << " lane " << i;
                ++checked;
                untouched += want == albedo[i];
            }
        }
        EXPECT_EQ(checked, 256);
        EXPECT_GT(untouched, 64);       // the unlit lanes were in the mix
        EXPECT_LT(untouched, 256 - 64);  // and the lit ones
    }
}

TEST(RayPhong, AtOrBelowTheThresholdASampleKeepsItsColour) {
    const std::vector<Light> lights = {directional({0.0, 0.0, -1.0}, 1.0, glm::dvec3(1.0))};
    const auto phong = RayPhong::for_ray({0.0, 0.0, -1.0}, lights, Material{}, 0.5, true);
    ASSERT_TRUE(phong.has_value());
    const glm::vec3 c(0.2f, 0.4f, 0.6f);
    EXPECT_EQ(phong->shade(c, {0.0f, 0.3f, 0.4f}), c);  // |g| = 0.5: not above
    EXPECT_EQ(phong->shade(c, glm::vec3(0.0f)), c);
    EXPECT_NE(phong->shade(c, {0.0f, 0.0f, 0.6f}), c);
}

TEST(RayPhong, UnlitLeavesColoursAlone) {
    const auto phong = RayPhong::for_ray({1.0, 0.0, 0.0}, {}, Material{}, 0.0, false);
    ASSERT_TRUE(phong.has_value());
    EXPECT_FALSE(phong->lit());
    EXPECT_EQ(phong->shade({0.2f, 0.4f, 0.6f}, {1.0f, 2.0f, 3.0f}), glm::vec3(0.2f, 0.4f, 0.6f));
}

TEST(RayPhong, PointLightsAndTooManyLightsAreLeftToTheGeneralPath) {
    Light point;
    point.type = Light::Type::point;
    const std::vector<Light> with_point = {point};
    EXPECT_FALSE(RayPhong::for_ray({1.0, 0.0, 0.0}, with_point, Material{}, 0.0, true).has_value());
    const std::vector<Light> many(RayPhong::kMaxDirectionalLights + 1, directional({0.0, -1.0, 0.0}, 0.1, glm::dvec3(1.0)));
    EXPECT_FALSE(RayPhong::for_ray({1.0, 0.0, 0.0}, many, Material{}, 0.0, true).has_value());
    const std::vector<Light> enough(RayPhong::kMaxDirectionalLights, directional({0.0, -1.0, 0.0}, 0.1, glm::dvec3(1.0)));
    EXPECT_TRUE(RayPhong::for_ray({1.0, 0.0, 0.0}, enough, Material{}, 0.0, true).has_value());
}

}  // namespace
}  // namespace hexray
