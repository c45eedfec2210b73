// `hexray info` (app/info_command): the fixed JSON shape, the table, the
// override flags, and the blunt fin end to end, through the library and
// through the built command.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_files.h"
#include "app/info_command.h"
#include "core/error.h"
#include "io/volume_file.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path bluntfin_dir() { return fs::path(HEXRAY_SHARED_DATA) / "bluntfin"; }
bool have_bluntfin() {
    return fs::exists(bluntfin_dir() / "bluntfinxyz.bin") && fs::exists(bluntfin_dir() / "bluntfinq.bin");
}

BlockReport small_report() {
    std::vector<glm::dvec3> points;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) points.emplace_back(i, 0.5 * j, 0.25 * k);
    CurvilinearGrid grid({2, 2, 2}, points);
    grid.add_field("f", std::vector<float>(8, 0.1926f));
    const std::vector<std::string> fields{"f"};
    return make_block_report(grid, nullptr, fields);
}

TEST(InfoCommand, JsonKeepsTheFixedShape) {
    Plot3dFormat format;
    format.byte_order = ByteOrder::Big;
    const std::vector<BlockReport> blocks{small_report()};
    const nlohmann::json doc = nlohmann::json::parse(info_json(format, blocks));
    EXPECT_EQ(doc["format"]["byte_order"], "big");
    EXPECT_EQ(doc["format"]["record_markers"], false);
    EXPECT_EQ(doc["format"]["precision"], "float32");
    EXPECT_EQ(doc["format"]["iblank"], false);
    EXPECT_EQ(doc["format"]["ascii"], false);
    EXPECT_EQ(doc["format"]["blocks"], 1);
    ASSERT_EQ(doc["blocks"].size(), 1u);
    const nlohmann::json& b = doc["blocks"][0];
    EXPECT_EQ(b["dims"], nlohmann::json::array({2, 2, 2}));
    EXPECT_EQ(b["bounds"], nlohmann::json::array({0.0, 1.0, 0.0, 0.5, 0.0, 0.25}));
    EXPECT_EQ(b["edge_length"]["min"], 0.25);
    EXPECT_EQ(b["edge_length"]["min_nonzero"], 0.25);
    EXPECT_EQ(b["edge_length"]["max"], 1.0);
    EXPECT_EQ(b["edge_length"]["zero_count"], 0);
    for (const char* key : {"total", "degenerate", "inverted", "nonplanar_faces", "nonconvex"})
        EXPECT_TRUE(b["cells"].contains(key)) << key;
    EXPECT_EQ(b["cells"]["total"], 1);
    EXPECT_EQ(b["blanked_nodes"], 0);
    EXPECT_EQ(b["fields"]["f"]["min"], 0.1926);  // the float32's shortest digits
    EXPECT_EQ(b["fields"]["f"]["max"], 0.1926);
}

TEST(InfoCommand, TableSaysTheSameForPeople) {
    const std::vector<BlockReport> blocks{small_report()};
    const std::string table = info_table("grid.xyz", Plot3dFormat{}, blocks);
    EXPECT_THAT(table, HasSubstr("grid.xyz: PLOT3D grid, little-endian"));
    EXPECT_THAT(table, HasSubstr("dims              2 x 2 x 2"));
    EXPECT_THAT(table, HasSubstr("degenerate      0"));
    EXPECT_THAT(table, HasSubstr("field f"));
    EXPECT_THAT(table, HasSubstr("min 0.1926, max 0.1926"));
}

TEST(InfoCommand, OverridesAreParsedAndCheckedHere) {
    InfoOptions o;
    o.byte_order = "big";
    o.record_markers = "no";
    o.precision = "float64";
    o.iblank = "yes";
    o.multi_block = "no";
    const Plot3dOverrides p = plot3d_overrides(o);
    EXPECT_EQ(p.byte_order, ByteOrder::Big);
    EXPECT_EQ(p.record_markers, false);
    EXPECT_EQ(p.precision, Plot3dPrecision::float64);
    EXPECT_EQ(p.iblank, true);
    EXPECT_EQ(p.multi_block, false);
    EXPECT_FALSE(plot3d_overrides(InfoOptions{}).byte_order.has_value());
    o.iblank = "maybe";
    EXPECT_THROW(plot3d_overrides(o), InputError);
    o.iblank.reset();
    o.byte_order = "middle";
    EXPECT_THROW(plot3d_overrides(o), InputError);
}

TEST(InfoCommand, BluntFinNumbersAsTheIssueGivesThem) {
    if (!have_bluntfin()) GTEST_SKIP() << "blunt fin data absent";
    InfoOptions o;
    o.grid = bluntfin_dir() / "bluntfinxyz.bin";
    o.solution = bluntfin_dir() / "bluntfinq.bin";
    o.fields = {"density"};
    o.json = true;
    const nlohmann::json doc = nlohmann::json::parse(info_report(o));
    EXPECT_EQ(doc["format"]["byte_order"], "big");
    EXPECT_EQ(doc["format"]["record_markers"], false);
    EXPECT_EQ(doc["format"]["precision"], "float32");
    EXPECT_EQ(doc["format"]["iblank"], false);
    EXPECT_EQ(doc["format"]["ascii"], false);
    EXPECT_EQ(doc["format"]["blocks"], 1);
    const nlohmann::json& b = doc["blocks"].at(0);
    EXPECT_EQ(b["dims"], nlohmann::json::array({40, 32, 32}));
    EXPECT_EQ(b["edge_length"]["min"], 0.0);
    EXPECT_NEAR(b["edge_length"]["min_nonzero"].get<double>(), 0.000677, 5e-7);
    EXPECT_NEAR(b["edge_length"]["max"].get<double>(), 3.3228, 5e-5);
    EXPECT_EQ(b["edge_length"]["zero_count"], 39);
    EXPECT_EQ(b["cells"]["total"], 37479);
    EXPECT_EQ(b["cells"]["degenerate"], 39);
    EXPECT_EQ(b["cells"]["inverted"], 0);
    // The issue said 0 and 0; see GridReport.BluntFinMatchesTableOneAndTheIssue.
    EXPECT_EQ(b["cells"]["nonplanar_faces"], 23);
    EXPECT_EQ(b["cells"]["nonconvex"], 11);
    EXPECT_EQ(b["blanked_nodes"], 0);
    EXPECT_EQ(b["fields"]["density"]["min"], 0.1926);
    EXPECT_EQ(b["fields"]["density"]["max"], 4.9775);
}

TEST(InfoCommand, DerivedFieldWithoutSolutionIsAnInputError) {
    if (!have_bluntfin()) GTEST_SKIP() << "blunt fin data absent";
    InfoOptions o;
    o.grid = bluntfin_dir() / "bluntfinxyz.bin";
    o.fields = {"mach"};
    EXPECT_THROW(info_report(o), InputError);
}

// ---- rectilinear volumes: R's Interpolate-1 and -2 columns -----------------

// Planes 0, 0.5, 2 along x (node distances 0.5 and 1.5), 3 along y, 2 along
// z: 18 samples, node (0,0,0) empty.
fs::path write_small_vtr() {
    RectilinearGrid grid({0.0, 0.5, 2.0}, {1.0, 1.25, 1.5}, {-1.0, 2.0});
    std::vector<float> v(18);
    for (std::size_t n = 0; n < v.size(); ++n) v[n] = 0.25f * static_cast<float>(n) - 1.0f;
    grid.add_field("density", v);
    grid.set_valid(0, false);  // so -1 is not the minimum: -0.75 is
    const fs::path path = test::test_folder("hexray_info_rectilinear") / "small.vtr";
    write_volume(path, grid);
    return path;
}

TEST(InfoCommand, RectilinearJsonHasTableOnesColumns) {
    InfoOptions o;
    o.grid = write_small_vtr();
    o.json = true;
    const nlohmann::json doc = nlohmann::json::parse(info_report(o));
    EXPECT_EQ(doc["format"]["kind"], "rectilinear");
    EXPECT_EQ(doc["format"]["extension"], ".vtr");
    const nlohmann::json& b = doc["blocks"].at(0);
    EXPECT_EQ(b["dims"], nlohmann::json::array({3, 3, 2}));
    EXPECT_EQ(b["samples"], 18);
    EXPECT_EQ(b["empty_nodes"], 1);
    EXPECT_EQ(b["bounds"], nlohmann::json::array({0.0, 2.0, 1.0, 1.5, -1.0, 2.0}));
    EXPECT_EQ(b["edge_length"]["min"], 0.25);  // along y
    EXPECT_EQ(b["edge_length"]["max"], 3.0);   // along z
    EXPECT_EQ(b["edge_length_by_axis"]["i"]["min"], 0.5);
    EXPECT_EQ(b["edge_length_by_axis"]["i"]["max"], 1.5);
    EXPECT_FALSE(b["edge_length_by_axis"]["i"].contains("count"));  // the PLOT3D keys, no more
    EXPECT_EQ(b["edge_length_by_axis"]["i"]["zero_count"], 0);
    EXPECT_EQ(b["fields"]["density"]["min"], -0.75);
    EXPECT_EQ(b["fields"]["density"]["max"], 3.25);
}

TEST(InfoCommand, RectilinearTableAndItsMistakes) {
    InfoOptions o;
    o.grid = write_small_vtr();
    const std::string table = info_report(o);
    EXPECT_THAT(table, HasSubstr("small.vtr: rectilinear volume (.vtr), 1 block"));
    EXPECT_THAT(table, HasSubstr("dims              3 x 3 x 2"));
    EXPECT_THAT(table, HasSubstr("samples           18 (1 empty)"));
    EXPECT_THAT(table, HasSubstr("node distance     min 0.25, max 3"));
    EXPECT_THAT(table, HasSubstr("along x         min 0.5, max 1.5"));
    EXPECT_THAT(table, HasSubstr("field density     min -0.75, max 3.25"));
    o.fields = {"pressure"};
    EXPECT_THROW(info_report(o), InputError);
    o.fields.clear();
    o.solution = o.grid;
    EXPECT_THROW(info_report(o), InputError);
}

TEST(InfoCommand, SharedRectilinearVolumes) {
    const fs::path head = fs::path(HEXRAY_SHARED_DATA) / "rectilinear" / "HeadMRVolume.mhd";
    if (!fs::exists(head)) GTEST_SKIP() << "shared rectilinear data absent";
    InfoOptions o;
    o.grid = head;
    o.json = true;
    const nlohmann::json doc = nlohmann::json::parse(info_report(o));
    const nlohmann::json& b = doc["blocks"].at(0);
    EXPECT_EQ(b["dims"], nlohmann::json::array({48, 62, 42}));
    EXPECT_EQ(b["samples"], 124992);  // the .raw file's size, one byte a sample
    EXPECT_EQ(b["edge_length"]["min"], 4.0);
    EXPECT_EQ(b["edge_length"]["max"], 4.0);
    EXPECT_EQ(b["fields"]["scalars"]["min"], 0.0);
    EXPECT_EQ(b["fields"]["scalars"]["max"], 255.0);
}

// ---- through the built command ---------------------------------------------

struct RunResult {
    int status = -1;
    std::string out, err;
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

RunResult run_hexray(const std::string& args) {
    const fs::path dir = test::test_folder("hexray_info_command");
    const std::string command = std::string("'") + HEXRAY_EXECUTABLE + "' " + args + " >'" +
                                (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
    const int raw = std::system(command.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    return r;
}

TEST(InfoCommand, VtkStructuredGridsWithTheirVectorFields) {
    const fs::path vts = fs::path(HEXRAY_SHARED_DATA) / "vtk_structured" / "multicomb_0.vts";
    if (!fs::exists(vts)) GTEST_SKIP() << "skipped: " << vts << " is absent";
    InfoOptions options;
    options.grid = vts;
    const std::string table = info_report(options);
    EXPECT_THAT(table, HasSubstr("multicomb_0.vts: VTK structured grid (.vts), 1 block\nblock 0 of 1\n"));
    EXPECT_THAT(table, HasSubstr("dims              6 x 12 x 9"));
    EXPECT_THAT(table, HasSubstr("field Density     min 0.203009, max 0.710419"));
    EXPECT_THAT(table, HasSubstr("field Momentum_magnitude min 0, max 382.347"));
    EXPECT_THAT(table, HasSubstr("field Momentum_x  min -222.544, max 249.902"));
    options.json = true;
    options.fields = {"Momentum_z"};
    const nlohmann::json doc = nlohmann::json::parse(info_report(options));
    EXPECT_EQ(doc["format"]["kind"], "structured_grid");
    EXPECT_EQ(doc["blocks"][0]["fields"].size(), 1u);
    EXPECT_EQ(doc["blocks"][0]["fields"]["Momentum_z"]["max"], 184.16995);
    options.solution = vts;
    EXPECT_THROW(info_report(options), InputError);
}

TEST(InfoCommand, CommandPrintsJsonAndTable) {
    if (!have_bluntfin()) GTEST_SKIP() << "blunt fin data absent";
    const std::string grid = "'" + (bluntfin_dir() / "bluntfinxyz.bin").string() + "'";
    const std::string q = "'" + (bluntfin_dir() / "bluntfinq.bin").string() + "'";
    const RunResult json = run_hexray("info --json " + grid + " " + q + " --field density --field mach");
    ASSERT_EQ(json.status, 0) << json.err;
    const nlohmann::json doc = nlohmann::json::parse(json.out);
    EXPECT_EQ(doc["blocks"][0]["cells"]["degenerate"], 39);
    EXPECT_TRUE(doc["blocks"][0]["fields"].contains("mach"));
    const RunResult table = run_hexray("info " + grid + " --byte-order big --record-markers no");
    ASSERT_EQ(table.status, 0) << table.err;
    EXPECT_THAT(table.out, HasSubstr("40 x 32 x 32"));
}

TEST(InfoCommand, CommandMistakesExitWithTwo) {
    EXPECT_EQ(run_hexray("info /nonexistent/grid.xyz").status, 2);
    if (!have_bluntfin()) GTEST_SKIP() << "blunt fin data absent";
    const std::string grid = "'" + (bluntfin_dir() / "bluntfinxyz.bin").string() + "'";
    const RunResult r = run_hexray("info " + grid + " --field nonsense");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("nonsense"));
    EXPECT_EQ(run_hexray("info " + grid + " --byte-order middle").status, 2);
}

}  // namespace
}  // namespace hexray
