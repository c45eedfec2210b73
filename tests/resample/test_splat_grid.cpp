// The splatting loop (M §4.5–4.6): what every filter must keep, the
// filters' own shapes, ties, empty nodes, and the same bits for any number
// of threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <optional>
#include <random>
#include <set>

#include <tbb/task_arena.h>

#include "resample/plane_spacing.h"
#include "resample/splat_grid.h"

namespace hexray {
namespace {

std::array<std::vector<double>, 3> cube_planes(std::size_t n, double lo = 0.0, double hi = 1.0) {
    return {constant_planes(lo, hi, n), constant_planes(lo, hi, n), constant_planes(lo, hi, n)};
}

// `count` points spread at random over [−0.1, 1.1]³, values from `value`.
template <class Value>
SplatPoints random_points(std::size_t count, unsigned seed, Value&& value) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    SplatPoints p;
    for (std::size_t n = 0; n < count; ++n) {
        const glm::dvec3 q(u(rng), u(rng), u(rng));
        p.positions.push_back(q);
        p.values.push_back(value(q, n));
    }
    return p;
}

constexpr SplatFilter kFilters[] = {SplatFilter::gaussian, SplatFilter::density, SplatFilter::zbuffer};

TEST(SplatGrid, ConstantFieldComesOutExactlyConstantForEveryFilter) {
    const SplatPoints points = random_points(3000, 7, [](const glm::dvec3&, std::size_t) { return 0.3f; });
    for (SplatFilter f : kFilters) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.keep_weights = true;
        s.filter = f;
        s.radius = 0.09;
        const SplatResult r = splat_points(points, cube_planes(21), s, "v");
        std::size_t filled = 0;
        for (std::size_t n = 0; n < r.grid.node_count(); ++n) {
            if (!r.grid.is_valid(n)) {
                EXPECT_TRUE(std::isnan(r.grid.field("v").values[n]));
                continue;
            }
            ++filled;
            ASSERT_EQ(r.grid.field("v").values[n], 0.3f) << "node " << n;
        }
        EXPECT_GT(filled, 100u);
        EXPECT_LT(filled, r.grid.node_count());  // some holes: the test sees empty nodes too
    }
}

TEST(SplatGrid, ZBufferHoldsOnlyInputValuesTheNearestPointsOwn) {
    const SplatPoints points =
        random_points(2000, 11, [](const glm::dvec3&, std::size_t n) { return static_cast<float>(n) * 0.25f; });
    SplatSettings s;
    s.keep_weights = true;
    s.filter = SplatFilter::zbuffer;
    s.radius = 0.2;
    const auto planes = cube_planes(11);
    const SplatResult r = splat_points(points, planes, s, "v");
    const std::set<float> inputs(points.values.begin(), points.values.end());
    std::size_t filled = 0;
    for (std::size_t n = 0; n < r.grid.node_count(); ++n) {
        if (!r.grid.is_valid(n)) continue;
        ++filled;
        const float v = r.grid.field("v").values[n];
        ASSERT_TRUE(inputs.count(v)) << v;
        // The point that won is within r of the node, at the distance kept.
        const glm::dvec3 q = points.positions[static_cast<std::size_t>(v / 0.25f)];
        const glm::dvec3 node = r.grid.node_position(n % 11, n / 11 % 11, n / 121);
        EXPECT_DOUBLE_EQ(glm::length(q - node), r.weights[n]);
        EXPECT_LE(r.weights[n], s.radius);
    }
    EXPECT_GT(filled, 500u);
}

// M: each point assigns the corners of its own cell; a node is taken by a
// strictly closer point only, so of two at the same distance the first wins.
TEST(SplatGrid, ZBufferTiesGoToTheEarlierPoint) {
    const std::array<std::vector<double>, 3> one_cell{std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0},
                                                      std::vector<double>{0.0, 1.0}};
    SplatSettings s;
    s.keep_weights = true;
    s.filter = SplatFilter::zbuffer;
    s.radius = 10.0;
    SplatPoints p;
    p.positions = {{0.25, 0.5, 0.5}, {0.75, 0.5, 0.5}, {0.5, 0.5, 0.5}};
    p.values = {1.0f, 2.0f, 3.0f};
    // Nodes at x = 0 are nearest point 0, at x = 1 point 1; point 2 is farther from all.
    const SplatResult r = splat_points(p, one_cell, s, "v");
    for (std::size_t n = 0; n < 8; ++n) EXPECT_EQ(r.grid.field("v").values[n], n % 2 == 0 ? 1.0f : 2.0f);
    // Two points at one place tie at every node: the first in input order wins.
    SplatPoints tie;
    tie.positions = {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}};
    tie.values = {4.0f, 5.0f};
    const SplatResult first = splat_points(tie, one_cell, s, "v");
    for (float v : first.grid.field("v").values) EXPECT_EQ(v, 4.0f);
    std::swap(tie.values[0], tie.values[1]);
    const SplatResult swapped = splat_points(tie, one_cell, s, "v");
    for (float v : swapped.grid.field("v").values) EXPECT_EQ(v, 5.0f);
}

// One point: every node within r holds its value, with Σw the filter's own
// weight at the node's distance; every node beyond r is empty.
TEST(SplatGrid, SinglePointGivesTheFiltersOwnShape) {
    SplatPoints p;
    p.positions = {{0.52, 0.47, 0.5}};
    p.values = {7.5f};
    for (SplatFilter f : {SplatFilter::gaussian, SplatFilter::density}) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.keep_weights = true;
        s.filter = f;
        s.radius = 0.3;
        s.sigmas = 2.0;
        const SplatResult r = splat_points(p, cube_planes(11), s, "v");
        const FilterShape shape{f, s.radius, s.sigmas};
        std::size_t reached = 0;
        for (std::size_t k = 0; k < 11; ++k)
            for (std::size_t j = 0; j < 11; ++j)
                for (std::size_t i = 0; i < 11; ++i) {
                    const std::size_t n = r.grid.node_index(i, j, k);
                    const glm::dvec3 d = r.grid.node_position(i, j, k) - p.positions[0];
                    const double d2 = d.x * d.x + (d.y * d.y + d.z * d.z);
                    const bool inside = d2 <= s.radius * s.radius;
                    ASSERT_EQ(r.grid.is_valid(n), inside) << i << " " << j << " " << k;
                    ASSERT_DOUBLE_EQ(r.weights[n], shape.weight(d2));
                    if (inside) {
                        ++reached;
                        EXPECT_EQ(r.grid.field("v").values[n], 7.5f);
                    }
                }
        EXPECT_EQ(reached, 113u);  // the lattice nodes within 3 spacings of the point, counted apart
    }
}

TEST(SplatGrid, DensityWeightIsOneOnThePointAndZeroAtTheRadius) {
    SplatPoints p;
    p.positions = {{0.5, 0.5, 0.5}};
    p.values = {1.0f};
    SplatSettings s;
    s.keep_weights = true;
    s.filter = SplatFilter::density;
    s.radius = 0.2;  // exactly two planes away along each axis
    const SplatResult r = splat_points(p, cube_planes(11), s, "v");
    EXPECT_EQ(r.weights[r.grid.node_index(5, 5, 5)], 1.0);
    EXPECT_NEAR(r.weights[r.grid.node_index(6, 5, 5)], 0.25, 1e-12);  // planes 0.1·n round
    // At d = r the weight is 0, so the node stays empty (0/0 is no value).
    EXPECT_EQ(r.weights[r.grid.node_index(7, 5, 5)], 0.0);
    EXPECT_FALSE(r.grid.is_valid(r.grid.node_index(7, 5, 5)));
}

TEST(SplatGrid, OneThreadAndTwoGiveTheSameBits) {
    // More points than three of the filing's chunks (2^15 points each).
    const SplatPoints points = random_points(110000, 3, [](const glm::dvec3& q, std::size_t) {
        return static_cast<float>(std::sin(7.0 * q.x) + q.y * q.z);
    });
    for (SplatFilter f : kFilters) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.keep_weights = true;
        s.filter = f;
        s.radius = 0.05;
        std::optional<SplatResult> one, two;
        tbb::task_arena(1).execute([&] { one = splat_points(points, cube_planes(33), s, "v"); });
        tbb::task_arena(2).execute([&] { two = splat_points(points, cube_planes(33), s, "v"); });
        const auto& a = one->grid.field("v").values;
        const auto& b = two->grid.field("v").values;
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
        EXPECT_EQ(std::memcmp(one->weights.data(), two->weights.data(), a.size() * sizeof(double)), 0);
        EXPECT_EQ(one->grid.validity(), two->grid.validity());
    }
}

// Points whose positions are all floats are filed as floats (half the
// memory), read back as the same doubles: the bits of the double filing.
// One extra point off a float, radius 0, inside the grid but on no node,
// turns the double filing on and changes no node.
TEST(SplatGrid, FloatPositionsGiveTheBitsOfDoubleOnes) {
    SplatPoints floats = random_points(5000, 8, [](const glm::dvec3& q, std::size_t) {
        return static_cast<float>(std::cos(5.0 * q.y) - q.x);
    });
    for (glm::dvec3& q : floats.positions) q = glm::dvec3(glm::vec3(q));
    floats.radii.assign(floats.size(), 0.09);
    SplatPoints doubles = floats;
    doubles.positions.push_back({0.5 + 1e-10, 0.51, 0.52});
    doubles.values.push_back(1000.0f);
    doubles.radii.push_back(0.0);
    for (SplatFilter f : kFilters) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.filter = f;
        s.keep_weights = true;
        const SplatResult a = splat_points(floats, cube_planes(21), s, "v");
        const SplatResult b = splat_points(doubles, cube_planes(21), s, "v");
        const auto& va = a.grid.field("v").values;
        const auto& vb = b.grid.field("v").values;
        EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * sizeof(float)), 0);
        EXPECT_EQ(std::memcmp(a.weights.data(), b.weights.data(), va.size() * sizeof(double)), 0);
        EXPECT_EQ(a.grid.validity(), b.grid.validity());
        EXPECT_GT(std::count(a.grid.validity().begin(), a.grid.validity().end(), 1), 1000);
    }
}

TEST(SplatGrid, PerPointRadiiReachAsFarAsEachPointsOwn) {
    SplatPoints p;
    p.positions = {{0.2, 0.5, 0.5}, {0.8, 0.5, 0.5}};
    p.values = {1.0f, 2.0f};
    p.radii = {0.05, 0.25};
    SplatSettings s;
    s.keep_weights = true;
    s.radius = 100.0;  // unused: every point has its own
    const SplatResult r = splat_points(p, cube_planes(11), s, "v");
    std::size_t ones = 0, twos = 0;
    for (std::size_t n = 0; n < r.grid.node_count(); ++n) {
        if (!r.grid.is_valid(n)) continue;
        (r.grid.field("v").values[n] == 1.0f ? ones : twos)++;
    }
    EXPECT_EQ(ones, 1u);   // only node (2, 5, 5) lies within 0.05
    EXPECT_EQ(twos, 81u);  // offsets (a, b, c) with a² + b² + c² ≤ 2.5², all inside the grid
}

TEST(SplatGrid, VariablePlanesAreSplattedOntoWhereTheyLie) {
    SplatPoints p;
    p.positions = {{0.1, 0.0, 0.0}};
    p.values = {3.0f};
    SplatSettings s;
    s.keep_weights = true;
    s.filter = SplatFilter::density;
    s.radius = 0.15;
    const SplatResult r = splat_points(
        p, {std::vector<double>{0.0, 0.05, 0.3, 1.0}, std::vector<double>{0.0}, std::vector<double>{0.0}}, s, "v");
    EXPECT_TRUE(r.grid.is_valid(0));
    EXPECT_TRUE(r.grid.is_valid(1));
    EXPECT_FALSE(r.grid.is_valid(2));  // 0.2 away
    EXPECT_DOUBLE_EQ(r.weights[1], std::pow((0.15 - 0.05) / 0.15, 2));
}

TEST(SplatGrid, PointsWithoutAFiniteValueOrPositionAreLeftOut) {
    SplatPoints p;
    p.positions = {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {NAN, 0.5, 0.5}};
    p.values = {1.0f, NAN, 9.0f};
    SplatSettings s;
    s.keep_weights = true;
    s.radius = 0.9;  // the corners lie √3/2 from the centre
    for (SplatFilter f : kFilters) {
        s.filter = f;
        const SplatResult r = splat_points(p, cube_planes(2), s, "v");
        for (std::size_t n = 0; n < 8; ++n) EXPECT_EQ(r.grid.field("v").values[n], 1.0f);
    }
}

// Without keep_weights a plane's sums are read, and emptied for the next
// plane, only on the rows its points touched; with it, on every row. One
// thread reuses one plane of sums for every plane, so a row left unemptied
// (or a touched row missed) shows as a node that differs. The points lie in
// two thin slabs in y and a few z-bands, so most rows of most planes are
// untouched, and neighbouring planes touch different rows.
TEST(SplatGrid, TouchedRowsAloneGiveWhatEveryRowGives) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SplatPoints points;
    for (std::size_t n = 0; n < 4000; ++n) {
        const double y = n % 2 == 0 ? 0.1 + 0.05 * u(rng) : 0.7 + 0.05 * u(rng);
        const double z = std::floor(6.0 * u(rng)) / 6.0 + 0.04 * u(rng);
        points.positions.emplace_back(u(rng), y + 0.2 * z, z);
        points.values.push_back(static_cast<float>(n % 7) - 2.5f);
    }
    for (SplatFilter f : kFilters) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.filter = f;
        s.radius = 0.07;
        std::optional<SplatResult> rows, whole;
        tbb::task_arena(1).execute([&] {
            rows = splat_points(points, cube_planes(41), s, "v");
            s.keep_weights = true;
            whole = splat_points(points, cube_planes(41), s, "v");
        });
        const auto& a = rows->grid.field("v").values;
        const auto& b = whole->grid.field("v").values;
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
        EXPECT_EQ(rows->grid.validity(), whole->grid.validity());
        std::size_t filled = 0;
        for (std::uint8_t v : rows->grid.validity()) filled += v;
        EXPECT_GT(filled, 1000u);
        EXPECT_LT(filled, a.size() / 2);  // sparse: most rows untouched
    }
}

// The planes handed out one by one are the grid's, bit for bit, each once;
// outside its rows a plane is empty; the count returned is the nodes filled.
TEST(SplatGrid, PlanesHandedToASinkAreTheGridsOwn) {
    const SplatPoints points = random_points(2000, 11, [](const glm::dvec3& q, std::size_t) {
        return static_cast<float>(q.x - 2.0 * q.y + q.z * q.z);
    });
    for (SplatFilter f : kFilters) {
        SCOPED_TRACE(std::string(splat_filter_name(f)));
        SplatSettings s;
        s.filter = f;
        s.radius = 0.06;
        const auto planes = std::array<std::vector<double>, 3>{constant_planes(0, 1, 17), constant_planes(0, 1, 13),
                                                               constant_planes(0, 1, 11)};
        const SplatResult whole = splat_points(points, planes, s, "v");
        const std::size_t nx = 17, plane_nodes = 17 * 13;
        std::vector<float> values(whole.grid.node_count(), 1.0F);
        std::vector<std::uint8_t> valid(whole.grid.node_count(), 9);
        std::vector<int> seen(11, 0);
        std::mutex mutex;
        const std::size_t filled = splat_points_to(points, planes, s, [&](const SplatPlane& plane) {
            const std::lock_guard<std::mutex> lock(mutex);
            ASSERT_EQ(plane.values.size(), plane_nodes);
            ASSERT_EQ(plane.valid.size(), plane_nodes);
            ASSERT_LE(plane.rows_begin, plane.rows_end);
            ASSERT_LE(plane.rows_end, 13U);
            ++seen[plane.k];
            for (std::size_t n = 0; n < plane_nodes; ++n) {
                const std::size_t row = n / nx;
                if (row < plane.rows_begin || row >= plane.rows_end) {
                    EXPECT_TRUE(std::isnan(plane.values[n]));
                    EXPECT_EQ(plane.valid[n], 0);
                }
                values[plane.k * plane_nodes + n] = plane.values[n];
                valid[plane.k * plane_nodes + n] = plane.valid[n];
            }
        });
        EXPECT_EQ(seen, std::vector<int>(11, 1));
        const auto& expected = whole.grid.field("v").values;
        EXPECT_EQ(std::memcmp(values.data(), expected.data(), values.size() * sizeof(float)), 0);
        EXPECT_EQ(valid, whole.grid.validity());
        std::size_t count = 0;
        for (std::uint8_t v : valid) count += v;
        EXPECT_EQ(filled, count);
        EXPECT_GT(count, 100U);
    }
}

}  // namespace
}  // namespace hexray
