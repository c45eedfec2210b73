// Grid report (grid/grid_report): R's Table 1 on grids built in memory, and
// on the blunt fin itself, read here by a few lines that know only its one
// layout (big-endian float32, no record markers), so these numbers do not
// depend on the PLOT3D reader they help to check.

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "gmock/gmock.h"
#include "grid/grid_report.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;

// 3 × 2 × 2 unit-spaced nodes, but node (1, 1, 0) sits on node (1, 0, 0):
// one zero-length j-edge, shared by both cells.
CurvilinearGrid grid_with_collapsed_edge() {
    std::vector<glm::dvec3> points;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i)
                points.emplace_back(0.5 * i, (k == 0 && j == 1 && i == 1) ? 0.0 : j, 2.0 * k);
    return CurvilinearGrid({3, 2, 2}, points);
}

TEST(GridReport, SizeBoundsAndEdgeLengths) {
    const CurvilinearGrid grid = grid_with_collapsed_edge();
    const BlockReport r = make_block_report(grid, nullptr, {});
    EXPECT_EQ(r.dims, (GridDims{3, 2, 2}));
    EXPECT_EQ(r.bounds_min, glm::dvec3(0.0, 0.0, 0.0));
    EXPECT_EQ(r.bounds_max, glm::dvec3(1.0, 1.0, 2.0));
    EXPECT_EQ(r.edges.count, 8u + 6u + 6u);  // i: 2·2·2, j: 3·1·2, k: 3·2·1
    EXPECT_EQ(r.edges.zero_count, 1u);
    EXPECT_DOUBLE_EQ(r.edges.min, 0.0);
    EXPECT_DOUBLE_EQ(r.edges.min_nonzero, 0.5);
    EXPECT_DOUBLE_EQ(r.edges.max, std::sqrt(5.0));  // the k-edge above the moved node
    EXPECT_DOUBLE_EQ(r.edges_by_axis[1].min, 0.0);
    EXPECT_DOUBLE_EQ(r.edges_by_axis[0].min, 0.5);
    EXPECT_DOUBLE_EQ(r.edges_by_axis[2].min, 2.0);
    EXPECT_EQ(r.cells.total, 2u);
    EXPECT_EQ(r.cells.degenerate, 2u);
    EXPECT_EQ(r.cells.inverted, 0u);
    EXPECT_EQ(r.blanked_nodes, 0u);
    EXPECT_EQ(r.non_finite_nodes, 0u);
}

TEST(GridReport, FieldRangesSkipBlankedNodes) {
    CurvilinearGrid grid = grid_with_collapsed_edge();
    std::vector<float> values(grid.node_count());
    for (std::size_t n = 0; n < values.size(); ++n) values[n] = static_cast<float>(n);
    grid.add_field("index", values);
    std::vector<std::int32_t> iblank(grid.node_count(), 1);
    iblank.back() = 0;  // the largest value is blanked
    iblank[4] = -1;     // a fringe point stays visible
    grid.set_iblank(iblank);
    const std::vector<std::string> fields{"index"};
    const BlockReport r = make_block_report(grid, nullptr, fields);
    ASSERT_EQ(r.fields.size(), 1u);
    EXPECT_EQ(r.fields[0].name, "index");
    EXPECT_DOUBLE_EQ(r.fields[0].min, 0.0);
    EXPECT_DOUBLE_EQ(r.fields[0].max, static_cast<double>(grid.node_count() - 2));
    EXPECT_EQ(r.fields[0].count, grid.node_count() - 1);
    EXPECT_EQ(r.blanked_nodes, 1u);
    EXPECT_EQ(r.cells.touches_invalid, 1u);
}

TEST(GridReport, DerivedFieldsComeFromTheSolution) {
    const CurvilinearGrid grid = grid_with_collapsed_edge();
    FlowSolution q;
    q.dims = grid.dims();
    for (std::size_t n = 0; n < grid.node_count(); ++n) {
        q.density.push_back(1.0f + static_cast<float>(n));
        q.momentum_x.push_back(0.0f);
        q.momentum_y.push_back(0.0f);
        q.momentum_z.push_back(0.0f);
        q.energy.push_back(2.5f);  // p = 0.4·2.5 = 1 everywhere
    }
    const std::vector<std::string> fields{"density", "pressure"};
    const BlockReport r = make_block_report(grid, &q, fields);
    ASSERT_EQ(r.fields.size(), 2u);
    EXPECT_DOUBLE_EQ(r.fields[0].min, 1.0);
    EXPECT_DOUBLE_EQ(r.fields[0].max, 12.0);
    EXPECT_FLOAT_EQ(static_cast<float>(r.fields[1].min), 1.0f);
    EXPECT_FLOAT_EQ(static_cast<float>(r.fields[1].max), 1.0f);
}

TEST(GridReport, FieldsThatCannotBeFoundAreInputErrors) {
    const CurvilinearGrid grid = grid_with_collapsed_edge();
    const std::vector<std::string> derived{"mach"};
    try {
        make_block_report(grid, nullptr, derived);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("no solution file"));
    }
    const std::vector<std::string> unknown{"nonsense"};
    EXPECT_THROW(make_block_report(grid, nullptr, unknown), InputError);
}

// ---- the blunt fin -------------------------------------------------------

std::filesystem::path bluntfin_dir() { return std::filesystem::path(HEXRAY_SHARED_DATA) / "bluntfin"; }

std::vector<float> read_big_endian_floats(const std::filesystem::path& path, std::size_t offset,
                                          std::size_t count) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<float> out(count);
    for (std::size_t n = 0; n < count; ++n) {
        std::uint32_t word = 0;
        for (std::size_t b = 0; b < 4; ++b)
            word = (word << 8) | static_cast<unsigned char>(bytes.at(offset + 4 * n + b));
        out[n] = std::bit_cast<float>(word);
    }
    return out;
}

constexpr std::size_t kFinNodes = 40 * 32 * 32;

CurvilinearGrid read_bluntfin_grid() {
    const std::vector<float> xyz =
        read_big_endian_floats(bluntfin_dir() / "bluntfinxyz.bin", 12, 3 * kFinNodes);
    std::vector<glm::dvec3> points(kFinNodes);
    for (std::size_t n = 0; n < kFinNodes; ++n)
        points[n] = glm::dvec3(xyz[n], xyz[kFinNodes + n], xyz[2 * kFinNodes + n]);
    return CurvilinearGrid({40, 32, 32}, std::move(points));
}

FlowSolution read_bluntfin_solution() {
    const std::vector<float> q =
        read_big_endian_floats(bluntfin_dir() / "bluntfinq.bin", 12 + 16, 5 * kFinNodes);
    auto part = [&](std::size_t p) {
        return std::vector<float>(q.begin() + static_cast<std::ptrdiff_t>(p * kFinNodes),
                                  q.begin() + static_cast<std::ptrdiff_t>((p + 1) * kFinNodes));
    };
    return FlowSolution{{40, 32, 32}, {}, part(0), part(1), part(2), part(3), part(4)};
}

TEST(GridReport, BluntFinMatchesTableOneAndTheIssue) {
    if (!std::filesystem::exists(bluntfin_dir() / "bluntfinxyz.bin")) GTEST_SKIP() << "blunt fin data absent";
    const CurvilinearGrid grid = read_bluntfin_grid();
    const FlowSolution q = read_bluntfin_solution();
    const std::vector<std::string> fields{"density"};
    const BlockReport r = make_block_report(grid, &q, fields);

    EXPECT_EQ(r.dims, (GridDims{40, 32, 32}));
    EXPECT_NEAR(r.bounds_min.x, -7.81575, 1e-5);
    EXPECT_NEAR(r.bounds_max.x, 14.3622, 1e-4);
    EXPECT_NEAR(r.bounds_max.y, 8.32756, 1e-5);
    EXPECT_NEAR(r.bounds_max.z, 5.72425, 1e-5);
    EXPECT_EQ(r.edges.min, 0.0);
    EXPECT_NEAR(r.edges.min_nonzero, 0.000677, 5e-7);
    EXPECT_NEAR(r.edges.max, 3.32283, 1e-5);  // R's "greatest distance" 3.32
    EXPECT_EQ(r.edges.zero_count, 39u);
    EXPECT_NEAR(r.edges_by_axis[0].min, 0.0186987, 1e-7);  // R's "smallest distance" 0.019 is along i
    EXPECT_NEAR(r.edges_by_axis[2].min, 0.00137795, 1e-8);

    EXPECT_EQ(r.cells.total, 37479u);
    EXPECT_EQ(r.cells.degenerate, 39u);
    EXPECT_EQ(r.cells.inverted, 0u);
    EXPECT_EQ(r.cells.touches_invalid, 0u);
    EXPECT_EQ(r.cells.handedness, Handedness::right);
    // The issue expected 0 and 0 here; the exact predicates find 23 and 11,
    // and they are right about the stored numbers. Above k = 0 the grid is an
    // extrusion (x, y independent of k, z constant per k-plane), so every
    // face there is exactly planar; at k = 0 the fin's surface nodes move by
    // up to 0.0015, so the j− faces (on the fin) of the wedge cells along the
    // collapsed line twist, slightly, and 11 of them fold inwards along the
    // diagonal the 12-triangle split uses.
    EXPECT_EQ(r.cells.nonplanar_faces, 23u);
    EXPECT_EQ(r.cells.nonconvex, 11u);
    for (std::size_t c = 0; c < r.cells.total; ++c) {
        if (r.cells.has(c, CellFlag::nonplanar_face)) {
            EXPECT_LT(c, 39u) << "only the row j = 0, k = 0";
        }
    }
    EXPECT_EQ(r.blanked_nodes, 0u);
    ASSERT_EQ(r.fields.size(), 1u);
    EXPECT_NEAR(r.fields[0].min, 0.1926, 5e-5);  // R: 0.19
    EXPECT_NEAR(r.fields[0].max, 4.9775, 5e-5);  // R: 4.98
}

}  // namespace
}  // namespace hexray
