// `hexray splat` (app/splat_command) as a user runs it: every input kind,
// the outputs by spacing and extension, --stats, and every mistake exiting 2
// with one located line and no output left behind.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "app/splat_command.h"
#include "core/error.h"
#include "gmock/gmock.h"
#include "io/volume_file.h"
#include "support/run_hexray.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;
using test::CommandFolder;

// 4³ points on [0, 3]³ with v = x + y + z, as CSV.
std::string lattice_csv() {
    std::string csv = "x,y,z,v\n";
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                csv += std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + "," +
                       std::to_string(i + j + k) + "\n";
    return csv;
}

TEST(SplatCommand, OutputPathFollowsTheSpacing) {
    EXPECT_EQ(splat_output_path("out", false), "out.vti");
    EXPECT_EQ(splat_output_path("out", true), "out.vtr");
    EXPECT_EQ(splat_output_path("out.viper", true), "out.viper");
    EXPECT_THROW(splat_output_path("out.vti", true), InputError);
    EXPECT_THROW(splat_output_path("out.png", false), InputError);
}

TEST(SplatCommand, CsvOntoItsOwnLatticeWithTheZBufferGivesTheValuesBack) {
    CommandFolder folder;
    folder.write("p.csv", lattice_csv());
    const auto r = folder.hexray("splat p.csv --field v --filter zbuffer --dims 4x4x4 -o out --stats --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(r.out);
    EXPECT_EQ(stats["points"], 64);
    EXPECT_EQ(stats["filled_nodes"], 64);
    EXPECT_DOUBLE_EQ(stats["radius"].get<double>(), 1.0);
    for (const char* key : {"read_ms", "setup_ms", "splat_ms", "write_ms", "total_ms", "points_per_second_per_core"})
        EXPECT_TRUE(stats.contains(key)) << key;
    // Every process faults pages in to start; the phases' counts add up to the whole.
    EXPECT_GT(stats["start_page_faults"].get<long long>(), 0);
    EXPECT_EQ(stats["page_faults"].get<long long>(),
              stats["start_page_faults"].get<long long>() + stats["read_page_faults"].get<long long>() +
                  stats["splat_page_faults"].get<long long>() + stats["write_page_faults"].get<long long>());
    const RectilinearGrid g = read_volume(folder.work() / "out.vti");
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t j = 0; j < 4; ++j)
            for (std::size_t i = 0; i < 4; ++i)
                EXPECT_EQ(g.field("v").values[g.node_index(i, j, k)], float(i + j + k));
}

// A .vti or .vtr is written plane by plane as the splat goes
// (io/streamed_vtk_xml.h), a .vtk from the whole grid: the same nodes.
TEST(SplatCommand, StreamedVtiAndVtrHoldWhatTheWholeGridHolds) {
    CommandFolder folder;
    std::string csv = "x,y,z,v\n";
    for (int n = 0; n < 300; ++n)
        csv += std::to_string((n * 37 % 101) / 10.0) + "," + std::to_string((n * 53 % 97) / 12.0) + "," +
               std::to_string((n * 19 % 89) / 9.0) + "," + std::to_string(n % 11) + "\n";
    folder.write("c.csv", csv);
    for (const char* filter : {"gaussian", "zbuffer"}) {
        SCOPED_TRACE(filter);
        const std::string splat = std::string("splat c.csv --field v --dims 9x7x6 -q --filter ") + filter;
        ASSERT_EQ(folder.hexray(splat + " -o a.vti").status, 0);
        ASSERT_EQ(folder.hexray(splat + " -o a.vtk").status, 0);
        ASSERT_EQ(folder.hexray(splat + " --spacing variable -f -o b.vtr").status, 0);
        ASSERT_EQ(folder.hexray(splat + " --spacing variable -f -o b.vtk").status, 0);
        for (const auto& [streamed, whole] : {std::pair{"a.vti", "a.vtk"}, std::pair{"b.vtr", "b.vtk"}}) {
            const RectilinearGrid s = read_volume(folder.work() / streamed);
            const RectilinearGrid w = read_volume(folder.work() / whole);
            ASSERT_EQ(s.node_count(), w.node_count());
            EXPECT_EQ(s.validity(), w.validity());
            std::size_t filled = 0;
            for (std::size_t n = 0; n < s.node_count(); ++n) {
                if (!w.is_valid(n)) continue;
                ++filled;
                EXPECT_EQ(s.field("v").values[n], w.field("v").values[n]) << streamed << " node " << n;
            }
            EXPECT_GT(filled, 20U);
            EXPECT_LT(filled, s.node_count());
        }
    }
}

TEST(SplatCommand, EmptyNodesAreNanAndInvalidInVtiAndFlaggedInViper) {
    CommandFolder folder;
    folder.write("two.csv", "x,y,z,v\n0,0,0,1\n3,3,3,2\n");
    ASSERT_EQ(folder.hexray("splat two.csv --field v --filter gaussian --dims 4x4x4 -o a.vti -q").status, 0);
    const RectilinearGrid g = read_volume(folder.work() / "a.vti");
    EXPECT_TRUE(g.is_valid(0));
    EXPECT_FALSE(g.is_valid(g.node_index(1, 1, 1)));  // √3 from both, r = 1
    EXPECT_TRUE(std::isnan(g.field("v").values[g.node_index(1, 1, 1)]));
    ASSERT_EQ(folder.hexray("splat two.csv --field v --filter gaussian --dims 4x4x4 -o a.viper -q").status, 0);
    const std::string viper = folder.read("a.viper");
    EXPECT_EQ(viper.substr(0, 10), "4 4 4\n1\n4\n");  // mapped, flag twice the largest value (M §4.6)
    const RectilinearGrid back = read_volume(folder.work() / "a.viper");
    EXPECT_EQ(back.validity(), g.validity());
}

TEST(SplatCommand, VariableSpacingWritesAVtrWithMsPlanes) {
    CommandFolder folder;
    // x takes 0, 0.1, 0.2, 0.3, 0.35, 0.6, 1: test_plane_spacing's hand-checked case.
    std::string csv = "x,y,z,v\n";
    for (const char* x : {"0", "0.1", "0.2", "0.3", "0.35", "0.6", "1"}) csv += std::string(x) + ",0,0,1\n" + x + ",1,1,1\n";
    folder.write("p.csv", csv);
    ASSERT_EQ(folder.hexray("splat p.csv --field v --filter density --dims 4x2x2 --spacing variable -o var -q").status, 0);
    const RectilinearGrid g = read_volume(folder.work() / "var.vtr");
    ASSERT_EQ(g.planes(0).size(), 4u);
    EXPECT_NEAR(g.planes(0)[1], 1.0 / 6.0, 1e-12);
    EXPECT_EQ(g.planes(0)[3], 0.5);
    ASSERT_EQ(folder.hexray("splat p.csv --field v --filter density --dims 4x2x2 --spacing variable -f -o f.vtr -q").status,
              0);
    const RectilinearGrid f = read_volume(folder.work() / "f.vtr");
    EXPECT_EQ(f.planes(0).front(), 0.0);
    EXPECT_EQ(f.planes(0).back(), 1.0);
}

TEST(SplatCommand, StructuredGridsCarveAndDeriveMachFromTheSolution) {
    CommandFolder folder;
    ASSERT_EQ(folder.hexray("generate o_grid_cylinder -o og.xyz --solution og.q").status, 0);
    const auto all = folder.hexray("splat og.xyz og.q --field mach --filter gaussian --dims 20x20x3 -o a.vti --stats -q");
    ASSERT_EQ(all.status, 0) << all.err;
    EXPECT_EQ(nlohmann::json::parse(all.out)["points"], 65 * 33 * 5);
    const auto carved =
        folder.hexray("splat og.xyz og.q --field pressure --filter density --scale 1 --carve 0:10,0:4,: -o c.vti --stats -q");
    ASSERT_EQ(carved.status, 0) << carved.err;
    const nlohmann::json s = nlohmann::json::parse(carved.out);
    EXPECT_EQ(s["points"], 11 * 5 * 5);
    EXPECT_EQ(s["dims"], "11x5x5");
    // A rectilinear volume's nodes splat back onto its own lattice: each
    // filled node keeps its value (its own point wins at distance 0); the
    // Z-buffer also fills empty corners of cells that hold a point.
    const RectilinearGrid a = read_volume(folder.work() / "a.vti");
    char box[256];
    std::snprintf(box, sizeof box, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", a.bounds_min().x, a.bounds_max().x,
                  a.bounds_min().y, a.bounds_max().y, a.bounds_min().z, a.bounds_max().z);
    const auto again =
        folder.hexray(std::string("splat a.vti --field mach --filter zbuffer --dims 20x20x3 -q -o back.vti --box ") + box);
    ASSERT_EQ(again.status, 0) << again.err;
    const RectilinearGrid back = read_volume(folder.work() / "back.vti");
    EXPECT_EQ(back.field("mach").values.size(), a.field("mach").values.size());
    for (std::size_t n = 0; n < a.node_count(); ++n)
        if (a.is_valid(n)) {
            EXPECT_TRUE(back.is_valid(n)) << n;
            EXPECT_EQ(back.field("mach").values[n], a.field("mach").values[n]) << n;
        }
}

TEST(SplatCommand, OneAndTwoThreadsWriteTheSameFile) {
    CommandFolder folder;
    ASSERT_EQ(folder.hexray("generate o_grid_cylinder -o og.xyz --solution og.q").status, 0);
    for (const char* filter : {"gaussian", "density", "zbuffer"}) {
        const std::string base = std::string("splat og.xyz og.q --field mach --filter ") + filter +
                                 " --dims 30x30x6 --adaptive-radius -q --threads ";
        ASSERT_EQ(folder.hexray(base + "1 -o one.vti").status, 0);
        ASSERT_EQ(folder.hexray(base + "2 -o two.vti").status, 0);
        EXPECT_EQ(folder.read("one.vti"), folder.read("two.vti")) << filter;
    }
}

TEST(SplatCommand, MistakesExitTwoWithOneLocatedLineAndNoOutput) {
    CommandFolder folder;
    folder.write("p.csv", lattice_csv());
    folder.write("bad.csv", "x,y,z,v\n1,2,3,4\n1,2,x,4\n");
    const std::pair<const char*, const char*> cases[] = {
        {"splat bad.csv --field v --filter gaussian --dims 4x4x4 -o o.vti", "bad.csv:3:5"},
        {"splat p.csv --field w --filter gaussian --dims 4x4x4 -o o.vti", "p.csv:1"},
        {"splat p.csv --field v --filter abuffer --dims 4x4x4 -o o.vti", "--filter 'abuffer'"},
        {"splat p.csv --field v --filter gaussian --dims 4x4 -o o.vti", "--dims '4x4'"},
        {"splat p.csv --field v --filter gaussian -o o.vti", "no output size"},
        {"splat p.csv --field v --filter gaussian --scale 2 -o o.vti", "--scale"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 --carve 0:1,, -o o.vti", "--carve"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 --spacing variable -o o.vti", "o.vti"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 --spacing even -o o.vti", "--spacing 'even'"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 --sigmas 0 -o o.vti", "--sigmas"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 --radius-multiplier -1 -o o.vti", "--radius-multiplier"},
        {"splat p.csv --field v --filter gaussian --dims 1x1x1 -o o.vti", "--dims"},
        {"splat missing.ply --field v --filter gaussian --dims 4x4x4 -o o.vti", "missing.ply"},
        {"splat p.csv --field v --filter gaussian --dims 4x4x4 -o nowhere/o.vti", "nowhere"},
    };
    for (const auto& [args, where] : cases) {
        const auto r = folder.hexray(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_THAT(r.err, HasSubstr(where)) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_EQ(folder.names(), (std::vector<std::string>{"bad.csv", "p.csv"})) << args;
    }
}

}  // namespace
}  // namespace hexray
