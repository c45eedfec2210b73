// PLOT3D writer (src/io/plot3d_writer): the exact bytes of a 2×2×2 grid and
// its Q file in every layout option, built here independently of the writer
// (a hand-written encoder with its own byte swapping), and its errors.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "grid/curvilinear_generators.h"
#include "gtest/gtest.h"
#include "io/plot3d_file.h"
#include "io/plot3d_writer.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
    return hexray::test::fresh_test_dir();
}

std::vector<unsigned char> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string read_text(const fs::path& path) {
    const auto bytes = read_bytes(path);
    return {bytes.begin(), bytes.end()};
}

// The expected file, value by value, in one byte order.
struct ExpectedBytes {
    bool big_endian = false;
    std::vector<unsigned char> data;

    template <typename T>
    void put(T value) {
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if (big_endian) std::reverse(std::begin(raw), std::end(raw));  // the test machine is little-endian
        data.insert(data.end(), std::begin(raw), std::end(raw));
    }
    void marker(std::size_t bytes, bool markers) {
        if (markers) put(static_cast<std::int32_t>(bytes));
    }
};

// x = i + 2j + 4k, y = 10 + x, z = -x/2: distinct and exact in float32.
CurvilinearGrid small_grid(double offset = 0.0) {
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 8; ++n) points.emplace_back(n + offset, 10.0 + n + offset, -0.5 * (n + offset));
    return CurvilinearGrid(GridDims{2, 2, 2}, std::move(points));
}

FlowSolution small_solution() {
    FlowSolution q;
    q.dims = {2, 2, 2};
    q.conditions = {0.5, 2.0, 1000.0, 0.25};
    for (int n = 0; n < 8; ++n) {
        q.density.push_back(1.0f + 0.125f * n);
        q.momentum_x.push_back(0.5f * n);
        q.momentum_y.push_back(-0.25f * n);
        q.momentum_z.push_back(0.0f);
        q.energy.push_back(2.5f + n);
    }
    return q;
}

template <typename Real>
ExpectedBytes expected_grid(const std::vector<CurvilinearGrid>& blocks, const Plot3dWriteOptions& o) {
    ExpectedBytes e{o.byte_order == ByteOrder::Big, {}};
    const bool m = o.record_markers;
    if (o.multi_block) {
        e.marker(4, m), e.put(std::int32_t(blocks.size())), e.marker(4, m);
    }
    e.marker(12 * blocks.size(), m);
    for (const auto& grid : blocks)
        for (std::size_t n : {grid.dims().nx, grid.dims().ny, grid.dims().nz}) e.put(std::int32_t(n));
    e.marker(12 * blocks.size(), m);
    for (const auto& grid : blocks) {
        const std::size_t bytes = grid.node_count() * (3 * sizeof(Real) + (o.iblank ? 4 : 0));
        e.marker(bytes, m);
        for (int axis = 0; axis < 3; ++axis)
            for (const auto& p : grid.points()) e.put(static_cast<Real>(p[axis]));
        if (o.iblank)
            for (std::size_t n = 0; n < grid.node_count(); ++n)
                e.put(grid.iblank().empty() ? std::int32_t{1} : grid.iblank()[n]);
        e.marker(bytes, m);
    }
    return e;
}

template <typename Real>
ExpectedBytes expected_solution(const FlowSolution& q, const Plot3dWriteOptions& o) {
    ExpectedBytes e{o.byte_order == ByteOrder::Big, {}};
    const bool m = o.record_markers;
    if (o.multi_block) e.marker(4, m), e.put(std::int32_t{1}), e.marker(4, m);
    e.marker(12, m), e.put(std::int32_t{2}), e.put(std::int32_t{2}), e.put(std::int32_t{2}), e.marker(12, m);
    e.marker(4 * sizeof(Real), m);
    for (double c : {q.conditions.mach, q.conditions.alpha, q.conditions.reynolds, q.conditions.time})
        e.put(static_cast<Real>(c));
    e.marker(4 * sizeof(Real), m);
    e.marker(40 * sizeof(Real), m);
    for (const auto* values : {&q.density, &q.momentum_x, &q.momentum_y, &q.momentum_z, &q.energy})
        for (float v : *values) e.put(static_cast<Real>(v));
    e.marker(40 * sizeof(Real), m);
    return e;
}

struct LayoutCase {
    const char* name;
    Plot3dWriteOptions options;
};

const std::vector<LayoutCase>& binary_layouts() {
    static const std::vector<LayoutCase> layouts{
        {"default", {}},
        {"big_endian", {.byte_order = ByteOrder::Big}},
        {"no_markers", {.record_markers = false}},
        {"float64", {.float64 = true}},
        {"iblank", {.iblank = true}},
        {"multi_block", {.multi_block = true}},
        {"big_float64_iblank_multi", {ByteOrder::Big, true, true, true, true, false}},
    };
    return layouts;
}

TEST(Plot3dWriter, GridBytesInEveryBinaryLayout) {
    const fs::path dir = fresh_dir();
    for (const auto& layout : binary_layouts())
        for (const bool has_iblank : {false, true}) {
            std::vector<CurvilinearGrid> blocks{small_grid()};
            if (has_iblank) blocks[0].set_iblank({1, 0, 1, -1, 1, 1, 2, 1});
            const fs::path path = dir / (std::string(layout.name) + ".xyz");
            write_plot3d_grid(path, blocks, layout.options);
            const ExpectedBytes expected = layout.options.float64
                                               ? expected_grid<double>(blocks, layout.options)
                                               : expected_grid<float>(blocks, layout.options);
            EXPECT_EQ(read_bytes(path), expected.data) << layout.name << (has_iblank ? " with iblank" : "");
        }
}

TEST(Plot3dWriter, SolutionBytesInEveryBinaryLayout) {
    const fs::path dir = fresh_dir();
    const std::vector<FlowSolution> blocks{small_solution()};
    for (const auto& layout : binary_layouts()) {
        const fs::path path = dir / (std::string(layout.name) + ".q");
        write_plot3d_solution(path, blocks, layout.options);
        const ExpectedBytes expected = layout.options.float64
                                           ? expected_solution<double>(blocks[0], layout.options)
                                           : expected_solution<float>(blocks[0], layout.options);
        EXPECT_EQ(read_bytes(path), expected.data) << layout.name;
    }
}

TEST(Plot3dWriter, TwoBlocksShareOneDimsRecord) {
    const fs::path dir = fresh_dir();
    std::vector<CurvilinearGrid> blocks{small_grid(), small_grid(0.5)};
    std::vector<glm::dvec3> wider(12, glm::dvec3(1.0, 2.0, 3.0));
    blocks.emplace_back(GridDims{3, 2, 2}, wider);
    const Plot3dWriteOptions options{.multi_block = true};
    write_plot3d_grid(dir / "three.xyz", blocks, options);
    EXPECT_EQ(read_bytes(dir / "three.xyz"), expected_grid<float>(blocks, options).data);
}

TEST(Plot3dWriter, AsciiGridAndSolutionText) {
    const fs::path dir = fresh_dir();
    CurvilinearGrid grid = small_grid(0.1);
    grid.set_iblank({1, 0, 1, -1, 1, 1, 2, 1});
    write_plot3d_grid(dir / "g.xyz", std::span(&grid, 1),
                      {.iblank = true, .multi_block = true, .ascii = true});
    // float32 text: the shortest decimal that reads back to the same float.
    EXPECT_EQ(read_text(dir / "g.xyz"),
              "1\n"
              "2 2 2\n"
              "0.1 1.1 2.1 3.1 4.1 5.1\n6.1 7.1\n"
              "10.1 11.1 12.1 13.1 14.1 15.1\n16.1 17.1\n"
              "-0.05 -0.55 -1.05 -1.55 -2.05 -2.55\n-3.05 -3.55\n"
              "1 0 1 -1 1 1\n2 1\n");
    // float64 text reads back to the very doubles.
    write_plot3d_grid(dir / "g64.xyz", std::span(&grid, 1), {.float64 = true, .ascii = true});
    std::istringstream text(read_text(dir / "g64.xyz"));
    std::size_t ni = 0, nj = 0, nk = 0;
    text >> ni >> nj >> nk;
    EXPECT_EQ((GridDims{ni, nj, nk}), grid.dims());
    for (int axis = 0; axis < 3; ++axis)
        for (const auto& p : grid.points()) {
            std::string token;
            text >> token;
            EXPECT_EQ(std::stod(token), p[axis]) << token;
        }
    EXPECT_TRUE(text >> std::ws && text.eof());

    const FlowSolution q = small_solution();
    write_plot3d_solution(dir / "s.q", std::span(&q, 1), {.ascii = true});
    EXPECT_EQ(read_text(dir / "s.q"),
              "2 2 2\n"
              "0.5 2 1000 0.25\n"
              "1 1.125 1.25 1.375 1.5 1.625\n1.75 1.875\n"
              "0 0.5 1 1.5 2 2.5\n3 3.5\n"
              "-0 -0.25 -0.5 -0.75 -1 -1.25\n-1.5 -1.75\n"
              "0 0 0 0 0 0\n0 0\n"
              "2.5 3.5 4.5 5.5 6.5 7.5\n8.5 9.5\n");
}

TEST(Plot3dWriter, RefusesWhatPlot3dCannotHold) {
    const fs::path dir = fresh_dir();
    const std::vector<CurvilinearGrid> two{small_grid(), small_grid()};
    EXPECT_THROW(write_plot3d_grid(dir / "two.xyz", two, {}), std::invalid_argument);  // needs multi_block
    EXPECT_THROW(write_plot3d_grid(dir / "none.xyz", std::span<const CurvilinearGrid>(), {}),
                 std::invalid_argument);
    FlowSolution short_q = small_solution();
    short_q.energy.pop_back();
    EXPECT_THROW(write_plot3d_solution(dir / "short.q", std::span(&short_q, 1), {}), std::invalid_argument);
    EXPECT_TRUE(fs::is_empty(dir)) << "nothing is left behind";
    try {
        write_plot3d_grid(dir / "missing" / "g.xyz", std::span(two.data(), 1), {});
        FAIL() << "a missing folder was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
    }
}

// --- Round trips through the PLOT3D reader (src/io/plot3d_file.h) -------------

// Two generated blocks of different shapes; the first carries every kind of iblank.
std::vector<GeneratedCurvilinear> round_trip_blocks() {
    std::vector<GeneratedCurvilinear> blocks;
    blocks.push_back(make_curvilinear({"o_grid_cylinder", GridDims{7, 4, 3}}));
    blocks.push_back(make_curvilinear({"o_grid_cylinder", GridDims{5, 3, 2}}));
    std::vector<std::int32_t> iblank(blocks[0].grid.node_count(), 1);
    for (std::size_t n = 0; n < iblank.size(); n += 5) iblank[n] = n % 2 == 0 ? 0 : -1;
    blocks[0].grid.set_iblank(iblank);
    return blocks;
}

// What a reader gets back: float32 rounds, float64 and ASCII float64 are exact,
// and ASCII float32 text is the shortest decimal of the float.
double as_stored(double value, const Plot3dWriteOptions& o) {
    return o.float64 ? value : static_cast<double>(static_cast<float>(value));
}
double as_read(double value, const Plot3dWriteOptions& o) {
    return o.ascii && !o.float64 ? static_cast<double>(static_cast<float>(value)) : value;
}

void expect_format(const Plot3dWriteOptions& o, std::size_t blocks, const Plot3dFormat& format) {
    EXPECT_EQ(format.ascii, o.ascii);
    EXPECT_EQ(format.blocks, blocks);
    EXPECT_EQ(format.multi_block, o.multi_block);
    if (o.ascii) return;
    EXPECT_EQ(format.byte_order, o.byte_order);
    EXPECT_EQ(format.record_markers, o.record_markers);
    EXPECT_EQ(format.precision, o.float64 ? Plot3dPrecision::float64 : Plot3dPrecision::float32);
}

std::vector<LayoutCase> round_trip_layouts() {
    std::vector<LayoutCase> layouts = binary_layouts();
    layouts.push_back({"ascii", {.ascii = true}});
    layouts.push_back({"ascii_float64_iblank_multi",
                       {.float64 = true, .iblank = true, .multi_block = true, .ascii = true}});
    return layouts;
}

TEST(Plot3dWriter, GridsReadBackThroughTheReaderInEveryLayout) {
    const fs::path dir = fresh_dir();
    const auto generated = round_trip_blocks();
    for (const auto& layout : round_trip_layouts()) {
        SCOPED_TRACE(layout.name);
        const Plot3dWriteOptions& o = layout.options;
        std::vector<CurvilinearGrid> blocks{generated[0].grid};
        if (o.multi_block) blocks.push_back(generated[1].grid);
        const fs::path path = dir / (std::string(layout.name) + ".xyz");
        write_plot3d_grid(path, blocks, o);
        const Plot3dGridFile file = read_plot3d_grid(path);
        expect_format(o, blocks.size(), file.format);
        EXPECT_EQ(file.format.iblank, o.iblank);
        ASSERT_EQ(file.blocks.size(), blocks.size());
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            ASSERT_EQ(file.blocks[b].dims(), blocks[b].dims());
            for (std::size_t n = 0; n < blocks[b].node_count(); ++n)
                for (int axis = 0; axis < 3; ++axis)
                    ASSERT_EQ(as_read(file.blocks[b].point(n)[axis], o),
                              as_stored(blocks[b].point(n)[axis], o))
                        << "block " << b << " node " << n << " axis " << axis;
            if (o.iblank && b == 0) {
                EXPECT_EQ(file.blocks[b].iblank(), blocks[b].iblank());
            }
        }
    }
}

TEST(Plot3dWriter, SolutionsReadBackThroughTheReaderInEveryLayout) {
    const fs::path dir = fresh_dir();
    const auto generated = round_trip_blocks();
    for (const auto& layout : round_trip_layouts()) {
        SCOPED_TRACE(layout.name);
        const Plot3dWriteOptions& o = layout.options;
        std::vector<FlowSolution> blocks{*generated[0].solution};
        if (o.multi_block) blocks.push_back(*generated[1].solution);
        std::vector<GridDims> dims;
        for (const auto& q : blocks) dims.push_back(q.dims);
        const fs::path path = dir / (std::string(layout.name) + ".q");
        write_plot3d_solution(path, blocks, o);
        const Plot3dSolutionFile file = read_plot3d_solution(path, dims);
        expect_format(o, blocks.size(), file.format);
        ASSERT_EQ(file.blocks.size(), blocks.size());
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            const FlowSolution &wrote = blocks[b], &read = file.blocks[b];
            EXPECT_EQ(read.dims, wrote.dims);
            EXPECT_EQ(as_read(read.conditions.mach, o), as_stored(wrote.conditions.mach, o));
            EXPECT_EQ(read.conditions.alpha, wrote.conditions.alpha);
            EXPECT_EQ(read.conditions.reynolds, wrote.conditions.reynolds);
            EXPECT_EQ(read.conditions.time, wrote.conditions.time);
            EXPECT_EQ(read.density, wrote.density);  // floats: exact in every layout
            EXPECT_EQ(read.momentum_x, wrote.momentum_x);
            EXPECT_EQ(read.momentum_y, wrote.momentum_y);
            EXPECT_EQ(read.momentum_z, wrote.momentum_z);
            EXPECT_EQ(read.energy, wrote.energy);
        }
    }
}

}  // namespace
}  // namespace hexray
