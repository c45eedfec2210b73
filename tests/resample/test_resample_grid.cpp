// resample/resample_grid: the loop, with fake point samplers (the real one,
// CurvilinearSampler, is tested through it in test_curvilinear_resample.cpp).

#include <gtest/gtest.h>

#include <atomic>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <tuple>

#include "resample/resample_grid.h"

namespace hexray {
namespace {

double linear(const glm::dvec3& p) { return 0.5 + p.x - 2.0 * p.y + 0.25 * p.z; }

TEST(ResampleGrid, ValuesWhereTheSamplerAnswersEmptyNodesElsewhere) {
    const OutputBox box = make_output_box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}, {9, 9, 9}, "test");
    // Inside the unit ball a linear field; outside, no cell.
    const PointSample sample = [](const glm::dvec3& p, LocatorHint&) -> std::optional<double> {
        if (glm::dot(p, p) > 1.0) return std::nullopt;
        return linear(p);
    };
    const RectilinearGrid grid = resample_grid(box, "f", sample);
    ASSERT_EQ(grid.dims(), (GridDims{9, 9, 9}));
    const NamedField& f = grid.field("f");
    std::size_t valid = 0;
    for (std::size_t k = 0; k < 9; ++k)
        for (std::size_t j = 0; j < 9; ++j)
            for (std::size_t i = 0; i < 9; ++i) {
                const std::size_t n = grid.node_index(i, j, k);
                const glm::dvec3 p = grid.node_position(i, j, k);
                EXPECT_EQ(p, box.node(i, j, k));
                if (glm::dot(p, p) > 1.0) {
                    EXPECT_FALSE(grid.is_valid(n));
                    EXPECT_TRUE(std::isnan(f.values[n]));
                } else {
                    ++valid;
                    EXPECT_TRUE(grid.is_valid(n));
                    EXPECT_EQ(f.values[n], static_cast<float>(linear(p)));
                }
            }
    // Nodes on a 0.25 lattice inside the unit ball: 257 of the 729.
    EXPECT_EQ(valid, 257u);
}

TEST(ResampleGrid, ANonFiniteSampleIsAnEmptyNode) {
    const OutputBox box = make_output_box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {2, 2, 2}, "test");
    const PointSample sample = [](const glm::dvec3& p, LocatorHint&) -> std::optional<double> {
        return p.x > 0.5 ? std::optional<double>(std::nan("")) : 1.0;
    };
    const RectilinearGrid grid = resample_grid(box, "f", sample);
    EXPECT_TRUE(grid.is_valid(grid.node_index(0, 1, 1)));
    EXPECT_FALSE(grid.is_valid(grid.node_index(1, 1, 1)));
}

TEST(ResampleGrid, EachSlabCarriesOneHintFromNeighbourToNeighbour) {
    const GridDims dims{7, 5, 40};
    const OutputBox box = make_output_box({0.0, 0.0, 0.0}, {6.0, 4.0, 39.0}, dims, "test");
    std::atomic<int> fresh_hints{0}, calls{0}, not_neighbours{0};
    // The fake keeps the previous point in the hint, as the real sampler
    // keeps its previous cell: a slab's every point but its first must find
    // the one before it one step away.
    const PointSample sample = [&](const glm::dvec3& p, LocatorHint& hint) -> std::optional<double> {
        ++calls;
        if (!hint.has_previous)
            ++fresh_hints;
        else if (std::abs(glm::length(p - hint.previous.local) - 1.0) > 1e-12)
            ++not_neighbours;
        hint.has_previous = true;
        hint.previous.local = p;
        return 1.0;
    };
    std::atomic<std::size_t> last_progress{0};
    std::atomic<int> progress_calls{0};
    const RectilinearGrid grid = resample_grid(box, "f", sample, [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 40u);
        ++progress_calls;
        std::size_t seen = last_progress.load();
        while (done > seen && !last_progress.compare_exchange_weak(seen, done)) {
        }
    });
    EXPECT_EQ(calls.load(), 7 * 5 * 40);
    EXPECT_EQ(not_neighbours.load(), 0);
    EXPECT_GE(fresh_hints.load(), 1);
    EXPECT_LE(fresh_hints.load(), 40);  // at most one per plane, one per slab in fact
    EXPECT_EQ(progress_calls.load(), 40);
    EXPECT_EQ(last_progress.load(), 40u);
    EXPECT_TRUE(grid.all_valid());
}

TEST(ResampleGrid, PlanesToASinkAreTheGridsPlanesBitForBit) {
    const GridDims dims{11, 7, 23};
    const OutputBox box = make_output_box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}, dims, "test");
    // Inside the unit ball a linear field, NaN in one octant, nothing outside.
    const RowSample rows = [](const SampleRow& row, LocatorHint&, std::span<float> values, std::span<std::uint8_t> valid) {
        for (std::size_t i = 0; i < row.count; ++i) {
            const glm::dvec3 p(row.x0 + static_cast<double>(i) * row.dx, row.y, row.z);
            if (glm::dot(p, p) > 1.0 || (p.x > 0.0 && p.y > 0.0 && p.z > 0.0)) continue;
            values[i] = static_cast<float>(linear(p));
            valid[i] = 1;
        }
    };
    const RectilinearGrid grid = resample_grid(box, "f", rows);
    const std::size_t plane_nodes = dims.nx * dims.ny;
    std::vector<float> values(grid.node_count(), 0.0f);
    std::vector<std::uint8_t> valid(grid.node_count(), 7);
    std::mutex mutex;
    std::multiset<std::size_t> planes;
    std::atomic<int> progress_calls{0};
    const std::size_t valid_nodes = resample_planes_to(
        box, rows,
        [&](const ResampledPlane& plane) {
            const std::lock_guard<std::mutex> lock(mutex);
            planes.insert(plane.k);
            ASSERT_EQ(plane.values.size(), plane_nodes);
            ASSERT_EQ(plane.valid.size(), plane_nodes);
            std::copy(plane.values.begin(), plane.values.end(), values.begin() + static_cast<std::ptrdiff_t>(plane.k * plane_nodes));
            std::copy(plane.valid.begin(), plane.valid.end(), valid.begin() + static_cast<std::ptrdiff_t>(plane.k * plane_nodes));
        },
        [&](std::size_t, std::size_t total) {
            EXPECT_EQ(total, dims.nz);
            ++progress_calls;
        });
    EXPECT_EQ(planes.size(), dims.nz);
    for (std::size_t k = 0; k < dims.nz; ++k) EXPECT_EQ(planes.count(k), 1u) << k;
    EXPECT_EQ(progress_calls.load(), static_cast<int>(dims.nz));
    EXPECT_EQ(valid, grid.validity());
    EXPECT_EQ(valid_nodes, static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 1)));
    EXPECT_GT(valid_nodes, 200u);
    EXPECT_LT(valid_nodes, grid.node_count() / 2);
    // Bit for bit, the empty nodes' NaN too (a reused plane buffer starts afresh).
    const std::vector<float>& expected = grid.field("f").values;
    EXPECT_EQ(std::memcmp(values.data(), expected.data(), values.size() * sizeof(float)), 0);
}

TEST(ResampleGrid, SerpentineVisitsEveryNodeOnceEachANeighbourOfTheLast) {
    const GridDims dims{3, 4, 5};
    std::set<std::tuple<std::size_t, std::size_t, std::size_t>> seen;
    std::optional<glm::ivec3> last;
    int jumps = 0;
    // Planes one call at a time, as the loop calls it: the path must still join up.
    for (std::size_t k = 0; k < dims.nz; ++k)
        for_each_node_serpentine(dims, k, k + 1, [&](std::size_t i, std::size_t j, std::size_t kk) {
            EXPECT_TRUE(seen.emplace(i, j, kk).second) << i << " " << j << " " << kk;
            const glm::ivec3 now{int(i), int(j), int(kk)};
            if (last) {
                const glm::ivec3 d = glm::abs(now - *last);
                if (d.x + d.y + d.z != 1) ++jumps;
            }
            last = now;
        });
    EXPECT_EQ(seen.size(), 60u);
    EXPECT_EQ(jumps, 0);
}

}  // namespace
}  // namespace hexray
