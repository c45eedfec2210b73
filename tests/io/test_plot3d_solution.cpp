// PLOT3D Q and function files: every layout written and read back exactly,
// the shared Q files read to the values their raw bytes hold, and Q
// dimensions checked against the grid's.

#include <gtest/gtest.h>

#include <algorithm>

#include "io/plot3d/plot3d_test_support.h"
#include "io/plot3d_file.h"

namespace hexray {
namespace {

using testing::all_layouts;
using testing::layout_name;
using testing::sample_blocks;
using testing::shared_data;

std::vector<float> as_floats(const std::vector<double>& values) { return {values.begin(), values.end()}; }

std::vector<GridDims> dims_of(const std::vector<testing::SampleBlock>& blocks) {
    std::vector<GridDims> dims;
    for (const auto& b : blocks) dims.push_back(b.dims);
    return dims;
}

void expect_same_solution(const testing::SampleBlock& expected, const FlowSolution& got) {
    EXPECT_EQ(got.dims, expected.dims);
    EXPECT_EQ(got.conditions.mach, expected.conditions[0]);
    EXPECT_EQ(got.conditions.alpha, expected.conditions[1]);
    EXPECT_EQ(got.conditions.reynolds, expected.conditions[2]);
    EXPECT_EQ(got.conditions.time, expected.conditions[3]);
    EXPECT_EQ(got.density, as_floats(expected.q[0]));
    EXPECT_EQ(got.momentum_x, as_floats(expected.q[1]));
    EXPECT_EQ(got.momentum_y, as_floats(expected.q[2]));
    EXPECT_EQ(got.momentum_z, as_floats(expected.q[3]));
    EXPECT_EQ(got.energy, as_floats(expected.q[4]));
}

TEST(Plot3dSolution, EveryLayoutReadsBackExactly) {
    for (const Plot3dFormat& layout : all_layouts(false)) {
        const std::size_t count = layout.multi_block ? 2 : 1;
        const auto blocks = sample_blocks(count);
        const auto path =
            testing::write_temp(layout_name(layout) + ".q", testing::q_file_bytes(blocks, layout));
        SCOPED_TRACE(layout_name(layout));
        const auto dims = dims_of(blocks);
        const Plot3dSolutionFile file = read_plot3d_solution(path, dims);
        testing::expect_format(layout, count, file.format);
        ASSERT_EQ(file.blocks.size(), count);
        for (std::size_t b = 0; b < count; ++b) expect_same_solution(blocks[b], file.blocks[b]);
    }
}

TEST(Plot3dFunction, EveryLayoutReadsBackExactly) {
    for (const Plot3dFormat& layout : all_layouts(false)) {
        const std::size_t count = layout.multi_block ? 3 : 1;
        const auto blocks = sample_blocks(count);
        const auto path =
            testing::write_temp(layout_name(layout) + ".f", testing::function_file_bytes(blocks, layout, 3));
        SCOPED_TRACE(layout_name(layout));
        const auto file = read_plot3d_function(path, dims_of(blocks));
        testing::expect_format(layout, count, file.format);
        ASSERT_EQ(file.blocks.size(), count);
        for (std::size_t b = 0; b < count; ++b) {
            ASSERT_EQ(file.blocks[b].size(), 3u);
            for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(file.blocks[b][v], as_floats(blocks[b].q[v]));
        }
    }
}

TEST(Plot3dSolution, GridDimsMismatchNamesBoth) {
    const Plot3dFormat layout{ByteOrder::Big, false, Plot3dPrecision::float32, false, false, 1, false};
    const auto blocks = sample_blocks(1);
    const auto path = testing::write_temp("mismatch.q", testing::q_file_bytes(blocks, layout));
    const std::vector<GridDims> grid{{3, 2, 5}};
    testing::expect_input_error([&] { read_plot3d_solution(path, grid); },
                                {path.string(), "block 0 of the Q file is 3x2x4", "grid's block 0 is 3x2x5"});
    const std::vector<GridDims> two{{3, 2, 4}, {3, 2, 4}};
    testing::expect_input_error(
        [&] {
            read_plot3d_function(
                testing::write_temp("mismatch.f", testing::function_file_bytes(blocks, layout, 1)), two);
        },
        {"the function file has 1 blocks but the grid has 2"});
}

TEST(Plot3dSolution, BluntFinWithZeroPadding) {
    const auto path = shared_data("bluntfin/bluntfinq.bin");
    HEXRAY_REQUIRE_SHARED(path);
    const std::vector<GridDims> grid{{40, 32, 32}};
    const auto file = read_plot3d_solution(path, grid);
    EXPECT_EQ(file.format.byte_order, ByteOrder::Big);
    EXPECT_FALSE(file.format.record_markers);
    EXPECT_EQ(file.format.precision, Plot3dPrecision::float32);
    ASSERT_EQ(file.blocks.size(), 1u);
    const FlowSolution& q = file.blocks[0];
    EXPECT_EQ(q.conditions.mach, double(2.95f));
    EXPECT_EQ(q.conditions.alpha, 0.0);
    EXPECT_EQ(q.conditions.reynolds, 2.1e6);
    EXPECT_EQ(q.conditions.time, double(1.3911f));
    ASSERT_EQ(q.density.size(), 40960u);
    EXPECT_EQ(q.density[0], 2.171f);
    EXPECT_EQ(q.density[1234], 0.52192f);
    EXPECT_EQ(q.energy[1234], 2.3083255290985107f);
    EXPECT_EQ(*std::min_element(q.density.begin(), q.density.end()), 0.1926f);
    EXPECT_EQ(*std::max_element(q.density.begin(), q.density.end()), 4.9775f);
}

TEST(Plot3dSolution, CombustorAndLoxPost) {
    const auto comb = shared_data("combustor/combq.bin");
    const auto post = shared_data("lox_post/postq.bin");
    HEXRAY_REQUIRE_SHARED(comb);
    HEXRAY_REQUIRE_SHARED(post);
    const std::vector<GridDims> comb_grid{{57, 33, 25}};
    const auto c = read_plot3d_solution(comb, comb_grid);
    EXPECT_EQ(c.format.byte_order, ByteOrder::Big);
    EXPECT_EQ(c.blocks.at(0).density[777], 0.29746028780937195f);
    EXPECT_TRUE(
        std::all_of(c.blocks[0].energy.begin(), c.blocks[0].energy.end(), [](float e) { return e == 0; }));
    const std::vector<GridDims> post_grid{{38, 76, 38}};
    const auto p = read_plot3d_solution(post, post_grid);
    const auto& conditions = p.blocks.at(0).conditions;
    EXPECT_EQ(conditions.mach, 1.0);
    EXPECT_EQ(conditions.alpha, 1.0);
    EXPECT_EQ(conditions.reynolds, 1000.0);
    EXPECT_EQ(conditions.time, 46.0);
    const auto& rho = p.blocks[0].density;
    EXPECT_TRUE(std::all_of(rho.begin(), rho.end(), [](float r) { return r == 1.0f; }));
}

TEST(Plot3dSolution, VtkMultiBlockVariantsAgree) {
    const auto markers = shared_data("vtk_multiblock_test/multi-bin.q");
    HEXRAY_REQUIRE_SHARED(markers);
    const std::vector<GridDims> grid{{8, 12, 12}, {8, 12, 12}};
    const auto with_markers = read_plot3d_solution(markers, grid);
    const auto stream = read_plot3d_solution(shared_data("vtk_multiblock_test/multi-bin-C.q"), grid);
    const auto ascii = read_plot3d_solution(shared_data("vtk_multiblock_test/multi-ascii.q"), grid);
    EXPECT_TRUE(with_markers.format.record_markers);
    EXPECT_EQ(with_markers.format.precision, Plot3dPrecision::float64);
    EXPECT_FALSE(stream.format.record_markers);
    EXPECT_TRUE(ascii.format.ascii);
    ASSERT_EQ(with_markers.blocks.size(), 2u);
    EXPECT_EQ(with_markers.blocks[0].density[500], float(1.034999966621399));
    EXPECT_EQ(with_markers.blocks[0].energy[500], float(5.767899990081787));
    EXPECT_EQ(with_markers.blocks[1].density[500], float(0.7430599927902222));
    for (std::size_t b = 0; b < 2; ++b) {
        EXPECT_EQ(with_markers.blocks[b].conditions.mach, 2.950000047683716);
        EXPECT_EQ(stream.blocks.at(b).density, with_markers.blocks[b].density);
        EXPECT_EQ(stream.blocks[b].energy, with_markers.blocks[b].energy);
        const auto& a = ascii.blocks.at(b).density;
        ASSERT_EQ(a.size(), with_markers.blocks[b].density.size());
        for (std::size_t n = 0; n < a.size(); ++n)
            EXPECT_NEAR(a[n], with_markers.blocks[b].density[n], 5.1e-7);
        EXPECT_NEAR(ascii.blocks[b].conditions.reynolds, 2.1e6, 1e-6);
    }
}

TEST(Plot3dFunction, VtkMultiBlockFunctionFile) {
    const auto path = shared_data("vtk_multiblock_test/multi-bin.f");
    HEXRAY_REQUIRE_SHARED(path);
    const std::vector<GridDims> grid{{8, 12, 12}, {8, 12, 12}};
    const auto file = read_plot3d_function(path, grid);
    EXPECT_TRUE(file.format.record_markers);
    EXPECT_TRUE(file.format.multi_block);
    ASSERT_EQ(file.blocks.size(), 2u);
    ASSERT_EQ(file.blocks[0].size(), 2u);
    EXPECT_EQ(file.blocks[0][0][0], float(2.1710000038146973));
    EXPECT_EQ(file.blocks[0][0][500], float(1.034999966621399));
    EXPECT_EQ(file.blocks[0][1][500], float(5.767899990081787));
    EXPECT_EQ(file.blocks[1][0][0], float(0.8611900210380554));
    EXPECT_EQ(file.blocks[1][1][500], float(4.147500038146973));
}

TEST(Plot3dSolution, MayaviTinySynthetic) {
    const auto path = shared_data("mayavi_tiny_synthetic/tiny.q");
    HEXRAY_REQUIRE_SHARED(path);
    const std::vector<GridDims> grid(5, GridDims{2, 2, 2});
    const auto file = read_plot3d_solution(path, grid);
    EXPECT_TRUE(file.format.record_markers);
    EXPECT_EQ(file.format.precision, Plot3dPrecision::float32);
    ASSERT_EQ(file.blocks.size(), 5u);
    for (const FlowSolution& q : file.blocks) {
        EXPECT_EQ(q.conditions.mach, 0.5);
        EXPECT_EQ(q.conditions.reynolds, 1e5);
        EXPECT_EQ(q.density, std::vector<float>(8, 0.9f));
        EXPECT_EQ(q.energy, std::vector<float>(8, 7.703f));
    }
}

}  // namespace
}  // namespace hexray
