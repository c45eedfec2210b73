// `hexray resample` (app/resample_command) as a user runs it: outputs by
// extension, --stats, carving and --scale, and every mistake exiting 2 with
// one located line and no output left behind.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/resample_command.h"
#include "core/error.h"
#include "gmock/gmock.h"
#include "io/volume_file.h"
#include "support/run_hexray.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;
using test::CommandFolder;

// An O-grid and its flow, written by `hexray generate`: 65 × 33 × 5 nodes.
void generate_ogrid(const CommandFolder& folder) {
    const auto r = folder.hexray("generate o_grid_cylinder -o og.xyz --solution og.q");
    ASSERT_EQ(r.status, 0) << r.err;
}

TEST(ResampleCommand, ParsesDimsBoxAndCarve) {
    EXPECT_EQ(parse_resample_dims("80x64x64"), (GridDims{80, 64, 64}));
    EXPECT_EQ(parse_resample_dims("2X3X4"), (GridDims{2, 3, 4}));
    for (const char* bad : {"80x64", "0x2x2", "axbxc", "80x64x64x1", "70000x70000x70000", "-1x2x2", ""})
        EXPECT_THROW(parse_resample_dims(bad), InputError) << bad;
    EXPECT_EQ(parse_resample_box("0,1,-2,2.5,3e1,31"), (std::array<double, 6>{0, 1, -2, 2.5, 30, 31}));
    for (const char* bad : {"0,1,2,3,4", "0,1,2,3,4,x", "0,1,2,3,4,nan", "0,1,2,3,4,5,6"})
        EXPECT_THROW(parse_resample_box(bad), InputError) << bad;
    const NodeRanges r = parse_carve("2:30,,:");
    ASSERT_TRUE(r.axes[0]);
    EXPECT_EQ(*r.axes[0], (std::array<std::size_t, 2>{2, 30}));
    EXPECT_FALSE(r.axes[1]);
    EXPECT_FALSE(r.axes[2]);
    for (const char* bad : {"2:30", "2-30,,", "2:,,", "a:b,,", "1:2,3:4,5:6,7:8"})
        EXPECT_THROW(parse_carve(bad), InputError) << bad;
    EXPECT_EQ(resample_output_path("out"), "out.vti");
    EXPECT_EQ(resample_output_path("a/out.NRRD"), "a/out.NRRD");
    EXPECT_THROW(resample_output_path("out.png"), InputError);
}

TEST(ResampleCommand, WritesEachFormatAndPrintsStats) {
    CommandFolder folder;
    generate_ogrid(folder);
    const auto r = folder.hexray(
        "resample og.xyz og.q --field density --method trilinear --dims 21x21x3 -o out --stats --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(r.out);
    EXPECT_EQ(stats["points"], 21 * 21 * 3);
    EXPECT_EQ(stats["dims"], "21x21x3");
    for (const char* key : {"read_ms", "setup_ms", "sample_ms", "write_ms", "total_ms", "points_per_second_per_core",
                            "walk", "fallback", "outside", "valid_points", "threads"})
        EXPECT_TRUE(stats.contains(key)) << key;
    EXPECT_EQ(stats["walk"].get<long long>() + stats["fallback"].get<long long>() + stats["outside"].get<long long>(),
              21 * 21 * 3);
    const RectilinearGrid vti = read_volume(folder.work() / "out.vti");  // ".vti" added
    EXPECT_EQ(vti.dims(), (GridDims{21, 21, 3}));
    EXPECT_FALSE(vti.all_valid());  // the box's corners and the cylinder
    EXPECT_EQ(static_cast<long long>(std::count(vti.validity().begin(), vti.validity().end(), 1)),
              stats["valid_points"].get<long long>());
    // .vti and .vtr are written plane by plane as they are sampled, the
    // others from the whole grid: the same values and mask.
    for (const std::string ext : {".vtr", ".vtk", ".nrrd", ".viper"}) {
        const auto w = folder.hexray("resample og.xyz og.q --field density --method trilinear --dims 21x21x3 -o out" +
                                     ext + " --quiet");
        ASSERT_EQ(w.status, 0) << ext << ": " << w.err;
        const RectilinearGrid back = read_volume(folder.work() / ("out" + ext));
        EXPECT_EQ(back.validity(), vti.validity()) << ext;
        const auto& a = back.fields().front().values;
        const auto& b = vti.field("density").values;
        for (std::size_t n = 0; n < b.size(); ++n)
            if (vti.is_valid(n)) {
                ASSERT_EQ(a[n], b[n]) << ext << " node " << n;
            }
    }
}

TEST(ResampleCommand, ScaleMultipliesTheCarvedDims) {
    CommandFolder folder;
    generate_ogrid(folder);
    const auto r = folder.hexray(
        "resample og.xyz og.q --field pressure --method isoparametric --carve 0:32,0:8, --scale 0.5 -o c.vti --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["dims"], "17x5x3");  // 33 × 9 × 5 nodes, halved and rounded
}

TEST(ResampleCommand, MistakesExitTwoAndLeaveNoOutput) {
    CommandFolder folder;
    generate_ogrid(folder);
    const std::string ok = "resample og.xyz og.q --field density --method trilinear ";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {ok + "--dims 4x4x4 -o o.png", "cannot write a volume as '.png'"},
        {"resample og.xyz og.q --field density --method cubic --dims 4x4x4 -o o.vti", "--method 'cubic'"},
        {ok + "--dims 4x4 -o o.vti", "--dims '4x4'"},
        {ok + "-o o.vti", "expected --dims NXxNYxNZ or --scale S"},
        {ok + "--dims 4x4x4 --scale 2 -o o.vti", "excludes"},
        {"resample og.xyz og.q --field nonsense --method trilinear --dims 4x4x4 -o o.vti", "og.xyz: has no field 'nonsense'"},
        {"resample og.xyz --field density --method trilinear --dims 4x4x4 -o o.vti", "derived from a flow solution"},
        {ok + "--dims 4x4x4 --block 1 -o o.vti", "--block 1: the grid has 1 block"},
        {ok + "--dims 4x4x4 --carve 0:99,, -o o.vti", "--carve: i range 0:99 runs past"},
        {ok + "--dims 4x4x4 --box 0,1,0,1,1,0 -o o.vti", "--box: z range [1, 0]"},
        {ok + "--dims 4x4x4 -o missing/o.vti", "missing"},
        {"resample nothere.xyz --field density --method trilinear --dims 4x4x4 -o o.vti", "nothere.xyz"},
    };
    for (const auto& [args, fragment] : cases) {
        const auto r = folder.hexray(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_THAT(r.err, HasSubstr(fragment)) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"og.q", "og.xyz"}));
}

// main() leaves by _Exit once the command has returned (no static
// destructors, no oneTBB teardown): what stdio buffered must still come out,
// and the output must be whole, in place, with no temporary beside it, also
// when it replaces an older output (renamed over it) and with both threads.
TEST(ResampleCommand, ExitsWithItsOutputWholeAndItsLinesFlushed) {
    CommandFolder folder;
    generate_ogrid(folder);
    for (const char* threads : {"1", "2"}) {
        for (int round = 0; round < 2; ++round) {  // the second writes over the first's output
            const auto r = folder.hexray(
                std::string("resample og.xyz og.q --field density --method isoparametric --dims 33x17x5 -o out.vti "
                            "--stats --threads ") + threads);
            ASSERT_EQ(r.status, 0) << r.err;
            // stdout is a file here, fully buffered: the line exists only if it was flushed.
            ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
            const nlohmann::json stats = nlohmann::json::parse(r.out);
            EXPECT_EQ(stats["points"], 33 * 17 * 5);
            const RectilinearGrid back = read_volume(folder.work() / "out.vti");
            EXPECT_EQ(back.dims(), (GridDims{33, 17, 5}));
            EXPECT_EQ(static_cast<long long>(std::count(back.validity().begin(), back.validity().end(), 1)),
                      stats["valid_points"].get<long long>());
            EXPECT_EQ(folder.names(), (std::vector<std::string>{"og.q", "og.xyz", "out.vti"})) << threads;
        }
    }
    // Without --stats and --quiet: the one "wrote" line.
    const auto plain = folder.hexray("resample og.xyz og.q --field density --method isoparametric --dims 9x9x3 -o out.vti");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.out, "wrote out.vti\n");
}

TEST(ResampleCommand, BluntFinInterpolate2) {
    const auto data = std::filesystem::path(HEXRAY_SHARED_DATA) / "bluntfin";
    if (!std::filesystem::exists(data / "bluntfinxyz.bin")) GTEST_SKIP() << "blunt fin data absent (" << data << ")";
    CommandFolder folder;
    const auto r = folder.hexray("resample '" + (data / "bluntfinxyz.bin").string() + "' '" +
                                 (data / "bluntfinq.bin").string() +
                                 "' --field density --method isoparametric --scale 2 -o fin.vti --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(r.out);
    EXPECT_EQ(stats["dims"], "80x64x64");
    EXPECT_EQ(stats["points"], 327680);  // R's Table 1, Interpolate-2
    const RectilinearGrid fin = read_volume(folder.work() / "fin.vti");
    EXPECT_EQ(fin.dims(), (GridDims{80, 64, 64}));
    // R's Table 1, Interpolate-2 column, from `hexray info`: 327,680 samples,
    // node distances 0.09 and 0.28.
    const auto info = folder.hexray("info --json fin.vti");
    ASSERT_EQ(info.status, 0) << info.err;
    const nlohmann::json b = nlohmann::json::parse(info.out)["blocks"][0];
    EXPECT_EQ(b["samples"], 327680);
    EXPECT_NEAR(b["edge_length"]["min"].get<double>(), 0.09086104041337967, 1e-12);
    EXPECT_NEAR(b["edge_length"]["max"].get<double>(), 0.2807332744445438, 1e-12);
    EXPECT_EQ(b["empty_nodes"].get<long long>(), 327680 - stats["valid_points"].get<long long>());
}

}  // namespace
}  // namespace hexray
