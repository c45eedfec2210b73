// `hexray generate` (src/app/generate_command): the options map onto the
// PLOT3D writer's layouts, and the built binary writes files a PLOT3D reader
// can take, lists the generators, and exits 2 with a clear message for an
// unknown name, bad dims or a Q file asked of a generator without one.

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/generate_command.h"
#include "core/error.h"
#include "gmock/gmock.h"
#include "grid/curvilinear_generators.h"
#include "gtest/gtest.h"
#include "io/plot3d_file.h"
#include "io/plot3d_writer.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_dir() {
    const fs::path dir = hexray::test::fresh_test_dir();
    fs::create_directories(dir / "work");
    fs::create_directories(dir / "logs");
    return dir;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct Result {
    int status = -1;
    std::string out, err;
};

// Runs `hexray ARGS` in `dir`/work, its output captured in `dir`/logs.
Result hexray(const fs::path& dir, const std::string& args) {
    const fs::path out = dir / "logs" / "stdout.txt", err = dir / "logs" / "stderr.txt";
    const std::string command = "cd " + quoted((dir / "work").string()) + " && " +
                                quoted(std::string(HEXRAY_EXECUTABLE)) + " " + args + " >" +
                                quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
    const int raw = std::system(command.c_str());
    return {(raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
}

std::int32_t int32_at(const std::string& bytes, std::size_t offset) {
    std::int32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);  // little-endian, as the test machine
    return value;
}

TEST(GenerateCommand, ParsesDims) {
    EXPECT_EQ(parse_generate_dims("5,6,7"), (GridDims{5, 6, 7}));
    for (const char* bad : {"", "5,6", "5,6,7,8", "5,0,7", "-5,6,7", "5,6,x", "5;6;7", "5,6,7 "})
        EXPECT_THROW(parse_generate_dims(bad), InputError) << bad;
}

// What the command writes equals the writer's own output for the same layout.
TEST(GenerateCommand, OptionsChooseTheWritersLayout) {
    const fs::path dir = fresh_dir();
    const auto generated = make_curvilinear({"o_grid_cylinder", GridDims{9, 4, 2}});
    GenerateOptions options;
    options.name = "o_grid_cylinder";
    options.dims = "9,4,2";
    options.byte_order = "big";
    options.no_record_markers = true;
    options.float64 = true;
    options.output = dir / "cmd.xyz";
    options.solution = dir / "cmd.q";
    std::ostringstream messages;
    EXPECT_EQ(run_generate(options, messages), 0);
    EXPECT_THAT(messages.str(), HasSubstr("9 x 4 x 2 nodes"));

    const Plot3dWriteOptions layout{.byte_order = ByteOrder::Big, .record_markers = false, .float64 = true};
    write_plot3d_grid(dir / "direct.xyz", std::span(&generated.grid, 1), layout);
    write_plot3d_solution(dir / "direct.q", std::span(&*generated.solution, 1), layout);
    EXPECT_EQ(read_file(dir / "cmd.xyz"), read_file(dir / "direct.xyz"));
    EXPECT_EQ(read_file(dir / "cmd.q"), read_file(dir / "direct.q"));
}

TEST(GenerateCommand, MistakesAreInputErrorsBeforeAnythingIsWritten) {
    const fs::path dir = fresh_dir();
    std::ostringstream messages;
    GenerateOptions options;
    options.output = dir / "g.xyz";
    EXPECT_THROW(run_generate(options, messages), InputError);  // no name
    options.name = "warped_box";
    options.dims = "1,2,2";
    EXPECT_THROW(run_generate(options, messages), InputError);
    options.dims.clear();
    options.byte_order = "middle";
    EXPECT_THROW(run_generate(options, messages), InputError);
    options.byte_order = "little";
    options.solution = dir / "g.q";
    EXPECT_THROW(run_generate(options, messages), InputError);
    options.output.reset();
    options.solution.reset();
    EXPECT_THROW(run_generate(options, messages), InputError);  // no -o
    EXPECT_TRUE(fs::is_empty(dir / "work"));
    EXPECT_FALSE(fs::exists(dir / "g.xyz"));
}

TEST(GenerateCommand, ListPrintsTheGeneratorNames) {
    const fs::path dir = fresh_dir();
    const Result r = hexray(dir, "generate --list");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "spherical_shells\ncylindrical_shells\ntruncated_cones\no_grid_cylinder\nwarped_box\n");
}

TEST(GenerateCommand, WritesAGridFileByDefaultLittleFloat32WithMarkers) {
    const fs::path dir = fresh_dir();
    const Result r = hexray(dir, "generate spherical_shells -o shells.xyz --dims 5,6,3");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string bytes = read_file(dir / "work" / "shells.xyz");
    const std::size_t nodes = 5 * 6 * 3;
    ASSERT_EQ(bytes.size(), 4 + 12 + 4 + 4 + 3 * nodes * 4 + 4);
    EXPECT_EQ(int32_at(bytes, 0), 12);
    EXPECT_EQ(int32_at(bytes, 4), 5);
    EXPECT_EQ(int32_at(bytes, 8), 6);
    EXPECT_EQ(int32_at(bytes, 12), 3);
    EXPECT_EQ(int32_at(bytes, 20), static_cast<std::int32_t>(3 * nodes * 4));
    float last_z = 0.0f;  // the last node: the south pole of the outer shell
    std::memcpy(&last_z, bytes.data() + bytes.size() - 8, 4);
    EXPECT_EQ(last_z, -3.0f);
}

TEST(GenerateCommand, WritesTheSolutionOfTheOGrid) {
    const fs::path dir = fresh_dir();
    const Result r = hexray(dir, "generate o_grid_cylinder -o c.xyz --solution c.q --dims 9,4,2 --ascii");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream q(read_file(dir / "work" / "c.q"));
    int ni = 0, nj = 0, nk = 0;
    double mach = 0, alpha = 0, reynolds = 0, time = -1, first_density = 0;
    q >> ni >> nj >> nk >> mach >> alpha >> reynolds >> time >> first_density;
    EXPECT_EQ(ni * nj * nk, 72);
    EXPECT_EQ(mach, 0.3);
    EXPECT_EQ(alpha, 5.0);
    EXPECT_EQ(reynolds, 1.0e5);
    EXPECT_EQ(time, 0.0);
    EXPECT_GT(first_density, 0.9);
    EXPECT_TRUE(fs::exists(dir / "work" / "c.xyz"));
}

TEST(GenerateCommand, UnknownNameExitsTwoAndNamesTheKnownOnes) {
    const fs::path dir = fresh_dir();
    const Result r = hexray(dir, "generate teapot -o t.xyz");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("teapot"));
    EXPECT_THAT(r.err, HasSubstr("spherical_shells"));
    EXPECT_TRUE(fs::is_empty(dir / "work"));
}

TEST(GenerateCommand, SolutionOfAGeneratorWithoutOneExitsTwo) {
    const fs::path dir = fresh_dir();
    const Result r = hexray(dir, "generate warped_box -o box.xyz --solution box.q");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("warped_box"));
    EXPECT_THAT(r.err, HasSubstr("o_grid_cylinder"));
    EXPECT_TRUE(fs::is_empty(dir / "work")) << "not even the grid is written";
}

TEST(GenerateCommand, BadDimsAndByteOrderExitTwo) {
    const fs::path dir = fresh_dir();
    EXPECT_EQ(hexray(dir, "generate warped_box -o b.xyz --dims 4,4").status, 2);
    EXPECT_EQ(hexray(dir, "generate spherical_shells -o b.xyz --dims 2,8,8").status, 2);
    EXPECT_EQ(hexray(dir, "generate warped_box -o b.xyz --byte-order middle").status, 2);
    EXPECT_EQ(hexray(dir, "generate warped_box").status, 2);
    EXPECT_TRUE(fs::is_empty(dir / "work"));
}

// Every generator's files, in a few layouts, read back through the PLOT3D
// reader with its layout detected from the bytes alone.
TEST(GenerateCommand, FilesReadBackThroughTheReader) {
    const fs::path dir = fresh_dir();
    const std::vector<std::string> layouts{"", "--byte-order big --no-record-markers", "--float64",
                                           "--ascii"};
    for (const auto& info : curvilinear_generators()) {
        const std::string name(info.name);
        const auto expected = make_curvilinear({name, GridDims{6, 5, 4}});
        for (std::size_t l = 0; l < layouts.size(); ++l) {
            SCOPED_TRACE(name + " " + layouts[l]);
            const std::string stem = name + std::to_string(l);
            const std::string solution = info.has_solution ? " --solution " + stem + ".q" : "";
            const Result r = hexray(
                dir, "generate " + name + " -o " + stem + ".xyz --dims 6,5,4 " + layouts[l] + solution);
            ASSERT_EQ(r.status, 0) << r.err;
            const Plot3dGridFile grid = read_plot3d_grid(dir / "work" / (stem + ".xyz"));
            ASSERT_EQ(grid.blocks.size(), 1u);
            ASSERT_EQ(grid.blocks[0].dims(), (GridDims{6, 5, 4}));
            EXPECT_EQ(grid.format.byte_order, l == 1 ? ByteOrder::Big : ByteOrder::Little);
            EXPECT_EQ(grid.format.ascii, l == 3);
            for (std::size_t n = 0; n < expected.grid.node_count(); ++n)
                for (int axis = 0; axis < 3; ++axis)
                    ASSERT_EQ(static_cast<float>(grid.blocks[0].point(n)[axis]),
                              static_cast<float>(expected.grid.point(n)[axis]))
                        << "node " << n;
            if (!info.has_solution) continue;
            const std::vector<GridDims> dims{grid.blocks[0].dims()};
            const Plot3dSolutionFile q = read_plot3d_solution(dir / "work" / (stem + ".q"), dims);
            ASSERT_EQ(q.blocks.size(), 1u);
            EXPECT_EQ(q.blocks[0].energy, expected.solution->energy);
            EXPECT_EQ(q.blocks[0].momentum_y, expected.solution->momentum_y);
            EXPECT_FLOAT_EQ(static_cast<float>(q.blocks[0].conditions.mach), 0.3f);
        }
    }
}

}  // namespace
}  // namespace hexray
