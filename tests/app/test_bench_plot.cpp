// The trade-off plot's log axes map decades evenly and put the ends where
// asked; the plot puts each row's mark where its axes say.

#include <gtest/gtest.h>

#include "app/bench_plot.h"

namespace hexray {
namespace {

TEST(BenchPlot, LogAxisMapsDecadesEvenly) {
    const LogAxis x{1.0, 1000.0, 100.0, 400.0};
    EXPECT_DOUBLE_EQ(x.to_pixel(1.0), 100.0);
    EXPECT_DOUBLE_EQ(x.to_pixel(10.0), 200.0);
    EXPECT_DOUBLE_EQ(x.to_pixel(1000.0), 400.0);
    EXPECT_NEAR(x.to_pixel(std::sqrt(10.0)), 150.0, 1e-9);
    EXPECT_DOUBLE_EQ(x.to_pixel(0.0), 100.0);  // the floor
    const LogAxis y{1e-3, 1e-1, 500.0, 50.0};  // upwards
    EXPECT_DOUBLE_EQ(y.to_pixel(1e-3), 500.0);
    EXPECT_NEAR(y.to_pixel(1e-2), 275.0, 1e-9);
    EXPECT_DOUBLE_EQ(y.to_pixel(1e-1), 50.0);
}

TEST(BenchPlot, CoveringRoundsOutToDecades) {
    const LogAxis a = LogAxis::covering(3.2, 450.0, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(a.lo, 1.0);
    EXPECT_DOUBLE_EQ(a.hi, 1000.0);
    const LogAxis one = LogAxis::covering(10.0, 10.0, 0.0, 1.0);  // a single value: one decade
    EXPECT_DOUBLE_EQ(one.lo, 10.0);
    EXPECT_DOUBLE_EQ(one.hi, 100.0);
    EXPECT_EQ(a.decades(), (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
    const std::vector<double> ticks = LogAxis{1.0, 100.0, 0, 1}.ticks();
    EXPECT_EQ(ticks, (std::vector<double>{1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}));
}

TEST(BenchPlot, DecadeLabels) {
    EXPECT_EQ(decade_label(0.01), "0.01");
    EXPECT_EQ(decade_label(1000.0), "1000");
    EXPECT_EQ(decade_label(1e-4), "1e-04");
    EXPECT_EQ(decade_label(1e5), "1e+05");
}

TEST(BenchPlot, MarksLandWhereTheAxesSay) {
    // Two points, one panel: x from 1 to 100 ms, y from 1e-3 to 1e-1, so the
    // axes cover exactly those decades and each mark's centre is its colour.
    PlotPanel panel{"p", {{1.0, 1e-3, "a", 0}, {100.0, 1e-1, "b", 1}}};
    const Image image = tradeoff_plot({panel}, {"first", "second"}, "x", "y");
    ASSERT_EQ(image.width(), 640);
    // The panel's plot area: x from 78 to 610, y from 464 (bottom) up to 36.
    const glm::vec4 low = image.at(78, 464), high = image.at(610, 36);
    EXPECT_GT(low.x, 0.7f);  // series 0: red
    EXPECT_LT(low.z, 0.1f);
    EXPECT_GT(high.x, 0.9f);  // series 1: orange
    EXPECT_GT(high.y, 0.4f);
    EXPECT_EQ(image.at(300, 300), glm::vec4(1.0f));  // empty paper between (no grid line there)
}

}  // namespace
}  // namespace hexray
