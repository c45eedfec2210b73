// PLOT3D grid (XYZ) files: every layout written and read back exactly, and
// the shared data sets read to the dimensions and values their raw bytes hold
// (expected values computed from the bytes with Python's struct module).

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

void expect_same_block(const testing::SampleBlock& expected, const CurvilinearGrid& grid, bool iblank) {
    ASSERT_EQ(grid.dims(), expected.dims);
    for (std::size_t n = 0; n < expected.nodes(); ++n) {
        EXPECT_EQ(grid.point(n), glm::dvec3(expected.x[n], expected.y[n], expected.z[n])) << "node " << n;
    }
    if (!iblank) {
        EXPECT_TRUE(grid.iblank().empty());
        return;
    }
    EXPECT_EQ(grid.iblank(), expected.iblank);
    for (std::size_t n = 0; n < expected.nodes(); ++n) {
        EXPECT_EQ(grid.is_valid(n), expected.iblank[n] != 0) << "only iblank 0 blanks, node " << n;
    }
}

TEST(Plot3dGrid, EveryLayoutReadsBackExactly) {
    for (const Plot3dFormat& layout : all_layouts(true)) {
        const std::size_t count = layout.multi_block ? 3 : 1;
        const auto blocks = sample_blocks(count);
        const auto path =
            testing::write_temp(layout_name(layout) + ".xyz", testing::grid_file_bytes(blocks, layout));
        SCOPED_TRACE(layout_name(layout));
        const Plot3dGridFile file = read_plot3d_grid(path);
        testing::expect_format(layout, count, file.format);
        ASSERT_EQ(file.blocks.size(), count);
        for (std::size_t b = 0; b < count; ++b) expect_same_block(blocks[b], file.blocks[b], layout.iblank);
    }
}

TEST(Plot3dGrid, MultiBlockFileWithOneBlock) {
    const Plot3dFormat layout{ByteOrder::Little, false, Plot3dPrecision::float32, false, false, 1, true};
    const auto blocks = sample_blocks(1);
    const auto path = testing::write_temp("multi_one.xyz", testing::grid_file_bytes(blocks, layout));
    const auto file = read_plot3d_grid(path);
    EXPECT_TRUE(file.format.multi_block);
    ASSERT_EQ(file.blocks.size(), 1u);
    expect_same_block(blocks[0], file.blocks[0], false);
}

TEST(Plot3dGrid, FortranDExponentsInAscii) {
    const auto path = testing::write_temp("fortran_d.xyz", "2 1 1\n1.5D+00 -2.0d-1\n0 0\n3.0E+00 4\n");
    const auto file = read_plot3d_grid(path);
    ASSERT_EQ(file.blocks.size(), 1u);
    EXPECT_EQ(file.blocks[0].point(0), glm::dvec3(1.5, 0.0, 3.0));
    EXPECT_EQ(file.blocks[0].point(1), glm::dvec3(-0.2, 0.0, 4.0));
}

TEST(Plot3dGrid, BluntFin) {
    const auto path = shared_data("bluntfin/bluntfinxyz.bin");
    HEXRAY_REQUIRE_SHARED(path);
    const auto file = read_plot3d_grid(path);
    EXPECT_EQ(file.format.byte_order, ByteOrder::Big);
    EXPECT_FALSE(file.format.record_markers);
    EXPECT_EQ(file.format.precision, Plot3dPrecision::float32);
    EXPECT_FALSE(file.format.iblank);
    EXPECT_FALSE(file.format.multi_block);
    ASSERT_EQ(file.blocks.size(), 1u);
    const CurvilinearGrid& g = file.blocks[0];
    EXPECT_EQ(g.dims(), (GridDims{40, 32, 32}));
    EXPECT_EQ(g.point(0), glm::dvec3(0.0));
    EXPECT_EQ(g.point(1234), glm::dvec3(3.9797635078430176, 6.820550918579102, 0.0));
    EXPECT_EQ(g.point(40959), glm::dvec3(14.362203598022461, 8.327558517456055, 5.7242512702941895));
    EXPECT_EQ(g.bounds_min(), glm::dvec3(-7.815747261047363, 0.0, 0.0));
    EXPECT_EQ(g.bounds_max(), glm::dvec3(14.362203598022461, 8.327558517456055, 5.7242512702941895));
}

TEST(Plot3dGrid, Combustor) {
    const auto path = shared_data("combustor/combxyz.bin");
    HEXRAY_REQUIRE_SHARED(path);
    const auto file = read_plot3d_grid(path);
    EXPECT_EQ(file.format.byte_order, ByteOrder::Big);
    EXPECT_FALSE(file.format.record_markers);
    ASSERT_EQ(file.blocks.size(), 1u);
    EXPECT_EQ(file.blocks[0].dims(), (GridDims{57, 33, 25}));
    EXPECT_EQ(file.blocks[0].point(777),
              glm::dvec3(11.464049339294434, -0.8609515428543091, 29.53285789489746));
}

TEST(Plot3dGrid, LoxPostIblankMarksFringeNotBlanked) {
    const auto path = shared_data("lox_post/postxyz.bin");
    HEXRAY_REQUIRE_SHARED(path);
    const auto file = read_plot3d_grid(path);
    EXPECT_TRUE(file.format.iblank);
    EXPECT_EQ(file.format.byte_order, ByteOrder::Big);
    ASSERT_EQ(file.blocks.size(), 1u);
    const CurvilinearGrid& g = file.blocks[0];
    EXPECT_EQ(g.dims(), (GridDims{38, 76, 38}));
    const auto& iblank = g.iblank();
    EXPECT_EQ(std::count(iblank.begin(), iblank.end(), 1), 105412);
    EXPECT_EQ(std::count(iblank.begin(), iblank.end(), -1), 4332);
    EXPECT_EQ(g.blanked_node_count(), 0u);
    EXPECT_EQ(iblank[0], -1);
    EXPECT_TRUE(g.is_valid(0)) << "a fringe point (-1) stays visible";
    EXPECT_EQ(g.point(5000).x, -0.10251984000205994);
}

TEST(Plot3dGrid, VtkMultiBlockVariantsAgree) {
    const auto markers = shared_data("vtk_multiblock_test/multi-bin.xyz");
    HEXRAY_REQUIRE_SHARED(markers);
    const auto with_markers = read_plot3d_grid(markers);
    const auto stream = read_plot3d_grid(shared_data("vtk_multiblock_test/multi-bin-C.xyz"));
    const auto ascii = read_plot3d_grid(shared_data("vtk_multiblock_test/multi-ascii.xyz"));
    EXPECT_TRUE(with_markers.format.record_markers);
    EXPECT_FALSE(stream.format.record_markers);
    EXPECT_TRUE(ascii.format.ascii);
    for (const auto* f : {&with_markers, &stream, &ascii}) {
        EXPECT_TRUE(f->format.multi_block);
        EXPECT_EQ(f->format.blocks, 2u);
        ASSERT_EQ(f->blocks.size(), 2u);
    }
    EXPECT_EQ(with_markers.format.precision, Plot3dPrecision::float64);
    EXPECT_EQ(with_markers.format.byte_order, ByteOrder::Little);
    EXPECT_EQ(with_markers.blocks[0].point(500),
              glm::dvec3(0.15707087516784668, 0.39848819375038147, 0.21730707585811615));
    EXPECT_EQ(with_markers.blocks[1].point(500),
              glm::dvec3(2.471968412399292, 0.5261023044586182, 0.21730707585811615));
    EXPECT_EQ(with_markers.blocks[1].bounds_min().x, -1.0022833347320557);
    for (std::size_t b = 0; b < 2; ++b) {
        ASSERT_EQ(with_markers.blocks[b].dims(), (GridDims{8, 12, 12}));
        EXPECT_EQ(stream.blocks[b].points(), with_markers.blocks[b].points()) << "block " << b;
        ASSERT_EQ(ascii.blocks[b].dims(), (GridDims{8, 12, 12}));
        for (std::size_t n = 0; n < ascii.blocks[b].node_count(); ++n) {
            // The ASCII copy has 6 decimals.
            const glm::dvec3 d = glm::abs(ascii.blocks[b].point(n) - with_markers.blocks[b].point(n));
            EXPECT_LE(std::max({d.x, d.y, d.z}), 5.1e-7) << "block " << b << " node " << n;
        }
    }
}

TEST(Plot3dGrid, MayaviTinySyntheticFiveBlocks) {
    const auto path = shared_data("mayavi_tiny_synthetic/tiny.xyz");
    HEXRAY_REQUIRE_SHARED(path);
    const auto file = read_plot3d_grid(path);
    EXPECT_TRUE(file.format.record_markers);
    EXPECT_TRUE(file.format.multi_block);
    EXPECT_EQ(file.format.byte_order, ByteOrder::Little);
    EXPECT_EQ(file.format.precision, Plot3dPrecision::float32);
    ASSERT_EQ(file.blocks.size(), 5u);
    for (std::size_t b = 0; b < 5; ++b) {
        EXPECT_EQ(file.blocks[b].dims(), (GridDims{2, 2, 2}));
        EXPECT_EQ(file.blocks[b].bounds_min(), glm::dvec3(double(b) + 1.0, 1.0, 1.0)) << "block " << b;
        EXPECT_EQ(file.blocks[b].bounds_max(), glm::dvec3(double(b) + 2.0, 2.0, 2.0)) << "block " << b;
    }
    EXPECT_EQ(file.blocks[0].point(1), glm::dvec3(2.0, 1.0, 1.0));
}

}  // namespace
}  // namespace hexray
