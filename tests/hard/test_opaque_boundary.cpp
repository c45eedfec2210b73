// A field whose largest value lies on the grid's boundary, carried to
// opacity 1 there: M's spherical shells (value = radius, the outer shell at
// the maximum) under the default ramp, opacity 0 at the smallest value to 1 at
// the largest. Each ray enters at the maximum up to rounding; before opacity
// 1 had a finite extinction (composite/segment_integral.h), rays whose entry
// value rounded up were opaque at once and the rest were not, which speckled
// the disk red and magenta.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grid/curvilinear_generators.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

Image render_shells(Integration integration, double step_scale) {
    auto grid = std::make_shared<CurvilinearGrid>(make_curvilinear({"spherical_shells", GridDims{17, 33, 8}}).grid);
    const auto& values = grid->field("value").values;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    VolumeStyle style;
    style.transfer = TransferFunction::paper(*lo, *hi, 1.0);
    style.integration = integration;
    Scene s;
    s.image.width = s.image.height = 48;
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {0.0, 0.0, -10.0};
    s.camera.look_at = {0.0, 0.0, 0.0};
    s.camera.view_height = 2.2 * *hi;
    s.render.adaptive_tolerance = 0.0;
    s.render.step_scale = step_scale;
    s.objects.push_back(
        std::make_unique<CurvilinearVolume>(grid, test::settings(CellStrategy::walk), std::move(style)));
    return render_frame(s);
}

TEST(OpaqueBoundary, PreintegratedShellsAgreeWithFineSamplingPixelByPixel) {
    const Image exact = render_shells(Integration::preintegrated, 1.0);
    const Image fine = render_shells(Integration::sampled, 1.0 / 32.0);
    double worst = 0.0, covered = 0.0;
    for (int y = 0; y < exact.height(); ++y)
        for (int x = 0; x < exact.width(); ++x) {
            if (fine.at(x, y).w < 0.5) continue;
            covered += 1.0;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(exact.at(x, y)[c] - fine.at(x, y)[c])));
        }
    EXPECT_GT(covered, 0.5 * exact.width() * exact.height()) << "the disk fills most of the frame";
    EXPECT_LT(worst, 0.03) << "no pixel of the disk differs from the fine reference by a speckle";
}

}  // namespace
}  // namespace hexray
