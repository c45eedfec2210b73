// The bench's report writers format what they are given: every row in the
// CSV and JSON with its numbers, a missing value error as an empty field or
// null, R's tables quoted with ours filled in from the blunt fin's rows.

#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "app/bench_report.h"

namespace hexray {
namespace {

BenchResult fin_row(const std::string& representation, const std::string& method, double lo, double hi, double prep,
                    double frame) {
    BenchResult r;
    r.dataset = "bluntfin";
    r.representation = representation;
    r.method = method;
    r.integration = "preintegrated";
    r.label = representation + " " + method + " pre";
    r.dims = representation == "interpolate-2" ? "80x64x64" : "40x32x32";
    r.value_min = lo, r.value_max = hi;
    r.prepare_ms = prep, r.frame_ms = frame;
    r.image_rmse = 0.0123, r.image_max = 0.25;
    r.frame = "frames/" + r.label + ".png";
    return r;
}

BenchReport sample_report() {
    BenchReport report;
    report.date = "2026-12-16 21:00 UTC";
    report.machine = "Test CPU, 2 cores";
    report.command = "hexray bench";
    report.threads = 2;
    report.datasets.push_back({"bluntfin", "the blunt fin", 1234.0, "frames/bluntfin-reference.png"});
    report.datasets.push_back({"o_grid", "the O-grid", 12.0, "frames/o_grid-reference.png"});
    report.rows.push_back(fin_row("direct-walk", "trilinear", 0.19, 4.98, 10.0, 800.0));
    report.rows.push_back(fin_row("interpolate-1", "nearest", 0.38, 3.48, 1500.0, 90.0));
    BenchResult o = fin_row("direct-walk", "isoparametric", 0.0, 0.6, 1.0, 2.0);
    o.dataset = "o_grid";
    o.label = "with, comma";
    o.dims = "29100 leaves, depth 11";
    o.value_rmse = 0.001, o.value_max_error = 0.01, o.value_coverage = 0.95;
    report.rows.push_back(o);
    report.notes.push_back("octree: left out");
    return report;
}

TEST(BenchReport, CsvHasAHeaderAndOneLinePerRow) {
    const std::string csv = bench_csv(sample_report());
    std::istringstream in(csv);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].rfind("dataset,renderer,representation,method,", 0), 0u) << lines[0];
    // No analytic field: the value error's three fields are empty.
    EXPECT_NE(lines[1].find("800.000,0,0.19,4.98,,,,0.0123,0.25,"), std::string::npos) << lines[1];
    EXPECT_NE(lines[3].find("\"with, comma\""), std::string::npos);  // quoted
    EXPECT_NE(lines[3].find(",\"29100 leaves, depth 11\","), std::string::npos) << lines[3];
    EXPECT_NE(lines[3].find(",0.001,0.01,0.9500,"), std::string::npos) << lines[3];
}

TEST(BenchReport, JsonHasEveryRowAndNullForNoValueError) {
    const nlohmann::json doc = nlohmann::json::parse(bench_json(sample_report()));
    ASSERT_EQ(doc.at("rows").size(), 3u);
    EXPECT_TRUE(doc["rows"][0]["value_rmse"].is_null());
    EXPECT_DOUBLE_EQ(doc["rows"][2]["value_rmse"].get<double>(), 0.001);
    EXPECT_DOUBLE_EQ(doc["rows"][1]["prepare_ms"].get<double>(), 1500.0);
    EXPECT_EQ(doc["datasets"][0]["name"], "bluntfin");
    EXPECT_EQ(doc["notes"][0], "octree: left out");
}

TEST(BenchReport, MarkdownQuotesRsTablesBesideOurs) {
    const std::string md = bench_markdown(sample_report());
    // Table 1: R's original 0.19/4.98 beside ours (the direct row), R's
    // nearest Interpolate-1 beside ours.
    EXPECT_NE(md.find("| original min/max | 0.19/4.98 | – | – | –"), std::string::npos)
        << "ours needs the isoparametric direct row, absent here";
    EXPECT_NE(md.find("| nearest min/max | – | 0.38/3.48 | 0.34/4.62 | – | 0.38/3.48 | – |"), std::string::npos) << md;
    // Table 2: R's seconds and ours (ms / 1000).
    EXPECT_NE(md.find("| interpolation time, Interpolate 1 | 114.7 | 128.2 | 230.4 | 1.500 | – | – |"),
              std::string::npos) << md;
    EXPECT_NE(md.find("| rendering time, original data | 700.0 | 796.2 | 807.8 | – | – | 0.800 |"), std::string::npos)
        << md;
    EXPECT_NE(md.find("SGI Iris 4D/50GT"), std::string::npos);
    EXPECT_NE(md.find("> octree: left out"), std::string::npos);
    EXPECT_NE(md.find("0.001 / 0.01 (95%)"), std::string::npos) << md;
    EXPECT_NE(md.find("reference frame 1234 ms"), std::string::npos);
}

}  // namespace
}  // namespace hexray
