// The built-in colour maps: their control points as published, on [0, 1],
// stretched over a range and decoded from sRGB when used.

#include <gtest/gtest.h>

#include <cmath>

#include "composite/colormap_presets.h"

namespace hexray {
namespace {

void expect_color(const glm::dvec3& a, const glm::dvec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
}

const ColormapPreset& preset(std::string_view name) {
    const ColormapPreset* p = find_colormap_preset(name);
    EXPECT_NE(p, nullptr) << name;
    return *p;
}

TEST(ColormapPresets, TheIssuesSixAreThere) {
    EXPECT_EQ(colormap_preset_choices(), "\"paper\", \"viridis\", \"inferno\", \"cool_to_warm\", \"jet\", \"grayscale\"");
    EXPECT_EQ(find_colormap_preset("Viridis"), nullptr) << "names are exact";
}

TEST(ColormapPresets, EveryPresetRunsFromZeroToOneInOrder) {
    for (const ColormapPreset& p : colormap_presets()) {
        ASSERT_GE(p.points.size(), 2u) << p.name;
        EXPECT_EQ(p.points.front().value, 0.0) << p.name;
        EXPECT_EQ(p.points.back().value, 1.0) << p.name;
        for (std::size_t i = 1; i < p.points.size(); ++i) EXPECT_LT(p.points[i - 1].value, p.points[i].value) << p.name;
        for (const ColorPoint& c : p.points)
            for (int k = 0; k < 3; ++k) EXPECT_TRUE(c.color[k] >= 0.0 && c.color[k] <= 1.0) << p.name;
        EXPECT_FALSE(p.source.empty()) << p.name;
        EXPECT_EQ(p.srgb, p.name != "paper") << p.name;
    }
}

// matplotlib's _viridis_data and _inferno_data: entries 0, 128 and 255.
TEST(ColormapPresets, ViridisAndInfernoAreMatplotlibs) {
    const ColormapPreset& v = preset("viridis");
    ASSERT_EQ(v.points.size(), 17u);
    expect_color(v.points.front().color, {0.267004, 0.004874, 0.329415});
    EXPECT_DOUBLE_EQ(v.points[8].value, 128.0 / 255.0);
    expect_color(v.points[8].color, {0.127568, 0.566949, 0.550556});
    expect_color(v.points.back().color, {0.993248, 0.906157, 0.143936});
    const ColormapPreset& i = preset("inferno");
    expect_color(i.points.front().color, {0.001462, 0.000466, 0.013866});
    expect_color(i.points[8].color, {0.735683, 0.215906, 0.330245});
    expect_color(i.points.back().color, {0.988362, 0.998364, 0.644924});
}

// Moreland's CoolWarmFloat33: 33 samples, the middle one a neutral grey.
TEST(ColormapPresets, CoolToWarmIsMorelands) {
    const ColormapPreset& c = preset("cool_to_warm");
    ASSERT_EQ(c.points.size(), 33u);
    expect_color(c.points.front().color, {0.2298057, 0.298717966, 0.753683153});
    EXPECT_EQ(c.points[16].value, 0.5);
    expect_color(c.points[16].color, {0.865395197, 0.86541021, 0.865395561});
    expect_color(c.points.back().color, {0.705673158, 0.01555616, 0.150232812});
}

TEST(ColormapPresets, JetGrayscaleAndPaper) {
    const ColormapPreset& jet = preset("jet");
    expect_color(jet.points.front().color, {0.0, 0.0, 0.5625});
    expect_color(jet.points.back().color, {0.5, 0.0, 0.0});
    EXPECT_NEAR(jet.points[2].value, 0.3650795, 1e-7);  // ParaView's -0.269841 on [-1, 1]
    expect_color(preset("grayscale").points.back().color, {1.0, 1.0, 1.0});
    const ColormapPreset& paper = preset("paper");
    expect_color(paper.points[0].color, {0.0, 1.0, 0.0});
    expect_color(paper.points[1].color, {0.0, 0.0, 1.0});
    expect_color(paper.points[2].color, {1.0, 0.0, 0.0});
}

TEST(ColormapPresets, SrgbDecodesToLinear) {
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.0), 0.0);
    EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
    EXPECT_NEAR(srgb_to_linear(0.735357), 0.5, 1e-6);
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.04045), 0.04045 / 12.92);
}

// ParaView applies a preset by stretching its points over the data's range.
TEST(ColormapPresets, StretchingMapsTheEndsOntoTheRange) {
    const std::vector<ColorPoint> points{{-1.0, {0.0, 0.0, 0.0}}, {0.0, {0.5, 0.5, 0.5}}, {3.0, {1.0, 1.0, 1.0}}};
    const auto stretched = stretch_colors(points, 10.0, 30.0, false);
    ASSERT_EQ(stretched.size(), 3u);
    EXPECT_EQ(stretched[0].value, 10.0);
    EXPECT_EQ(stretched[1].value, 15.0);
    EXPECT_EQ(stretched[2].value, 30.0);
    expect_color(stretched[1].color, {0.5, 0.5, 0.5});
    // Decoded: cut into parts interpolated in sRGB (32 a piece here).
    const auto decoded = stretch_colors(points, 0.0, 1.0, true);
    ASSERT_EQ(decoded.size(), 65u);
    EXPECT_EQ(decoded[32].value, 0.25);
    EXPECT_NEAR(decoded[32].color.x, srgb_to_linear(0.5), 1e-15);
    EXPECT_NEAR(decoded[48].color.x, srgb_to_linear(0.75), 1e-15) << "half way from sRGB 0.5 to 1";
    EXPECT_EQ(decoded.back().value, 1.0);
    const auto single = stretch_colors({{2.0, {0.1, 0.2, 0.3}}}, 0.0, 4.0, false);
    ASSERT_EQ(single.size(), 2u);
    EXPECT_EQ(single[1].value, 4.0);
}

}  // namespace
}  // namespace hexray
