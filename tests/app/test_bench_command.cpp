// `hexray bench --quick` as CI runs it: every row of the matrix for each
// generated dataset is in its JSON with finite numbers, the files it names
// are written, and bad options fail with one located line, exit 2 and
// nothing written.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "app/bench_rows.h"
#include "support/run_hexray.h"

namespace hexray {
namespace {

void expect_finite_numbers(const nlohmann::json& row) {
    for (const auto& [key, value] : row.items()) {
        if (value.is_null()) {
            // Only the value error may be absent (no analytic field), and
            // every generated dataset has one.
            ADD_FAILURE() << row.at("label") << ": " << key << " is null";
            continue;
        }
        if (value.is_number()) {
            EXPECT_TRUE(std::isfinite(value.get<double>())) << row.at("label") << ": " << key;
        }
    }
}

TEST(BenchCommand, QuickRunHasEveryRowWithFiniteNumbers) {
    const test::CommandFolder folder;
    const test::CommandResult r = folder.hexray("bench --quick --quiet --out report");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // --quiet
    const nlohmann::json doc = nlohmann::json::parse(folder.read("report/bench.json"));
    EXPECT_TRUE(doc.at("quick").get<bool>());
    std::set<std::string> expected, found;
    for (const std::string dataset : {"o_grid", "spheres"})
        for (const BenchRow& row : bench_rows_for(dataset)) expected.insert(dataset + ": " + row.label());
    for (const nlohmann::json& row : doc.at("rows")) {
        found.insert(row.at("dataset").get<std::string>() + ": " + row.at("label").get<std::string>());
        expect_finite_numbers(row);
        EXPECT_GT(row.at("frame_ms").get<double>(), 0.0);
        EXPECT_GE(row.at("image_rmse").get<double>(), 0.0);
        EXPECT_LE(row.at("image_max").get<double>(), 1.0);
        // Every probe lies in a usable cell, so the direct rows answer all of
        // them; a resample or splat loses some at the rim (R §5's first issue).
        const double coverage = row.at("value_coverage").get<double>();
        EXPECT_GT(coverage, 0.0) << row.at("label");
        EXPECT_LE(coverage, 1.0) << row.at("label");
        if (row.at("representation").get<std::string>().rfind("direct", 0) == 0) {
            EXPECT_EQ(coverage, 1.0) << row.at("label");
        }
        EXPECT_TRUE(std::filesystem::is_regular_file(folder.work() / "report" / row.at("frame").get<std::string>()));
    }
    EXPECT_EQ(found, expected);
    EXPECT_EQ(doc.at("datasets").size(), 2u);  // no blunt fin in --quick
    for (const char* name : {"bench.md", "bench.csv", "tradeoff.png"})
        EXPECT_TRUE(std::filesystem::is_regular_file(folder.work() / "report" / name)) << name;
    // The O-grid's direct isoparametric row differs from its reference only
    // by the step and one ray per pixel: close to it, but not equal. (At
    // 32² the shells' thin rims alias: 0.065 there.)
    for (const nlohmann::json& row : doc.at("rows"))
        if (row.at("dataset") == "o_grid" && row.at("label") == "direct-walk isoparametric pre") {
            EXPECT_LT(row.at("image_rmse").get<double>(), 0.01);
            EXPECT_GT(row.at("image_rmse").get<double>(), 0.0);
        }
}

TEST(BenchCommand, ProgressGoesToStderr) {
    const test::CommandFolder folder;
    const test::CommandResult r = folder.hexray("bench --quick --out report");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("bench: o_grid [1/"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(BenchCommand, BadOptionsFailWithOneLineAndWriteNothing) {
    const test::CommandFolder folder;
    folder.write("not_a_folder", "x");
    const struct {
        std::string args, message;
    } cases[] = {
        {"bench --quick --peer paraview --out r", "--peer 'paraview': not a peer (expected vtk)"},
        {"bench --data nowhere --out r", "nowhere: is not a folder"},
        {"bench --quick --out not_a_folder", "not_a_folder: --out names a file"},
        {"bench --quick --out missing/r", "missing: --out's parent folder does not exist"},
        {"bench --quick --size 2 --out r", "--size"},
    };
    for (const auto& c : cases) {
        const test::CommandResult r = folder.hexray(c.args);
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
        EXPECT_EQ(folder.names(), std::vector<std::string>{"not_a_folder"}) << c.args;
    }
}

}  // namespace
}  // namespace hexray
