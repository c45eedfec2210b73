// The bench's row matrix: every representation with its meaningful methods,
// integration and refinement varied once each, labels unique (they key the
// report and the frames' file names).

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "app/bench_rows.h"

namespace hexray {
namespace {

TEST(BenchRows, EveryRepresentationWithItsMethods) {
    const std::vector<BenchRow> rows = bench_rows_for("o_grid");
    std::map<std::string, std::set<std::string>> methods;
    for (const BenchRow& r : rows) methods[r.representation_name()].insert(std::string(to_string(r.method)));
    const std::set<std::string> all{"nearest", "inverse_distance", "trilinear", "isoparametric"};
    EXPECT_EQ(methods["direct-walk"], all);
    EXPECT_EQ(methods["interpolate-1"], all);
    EXPECT_EQ(methods["interpolate-2"], all);
    EXPECT_EQ(methods["direct-scanline"], std::set<std::string>{"isoparametric"});
    EXPECT_EQ(methods["splatted"], std::set<std::string>{"trilinear"});
    EXPECT_EQ(methods["splatted-adaptive-radius"], std::set<std::string>{"trilinear"});
    EXPECT_EQ(methods["octree"], (std::set<std::string>{"trilinear", "isoparametric"}));
    EXPECT_EQ(methods["octree-empty-boundary"], std::set<std::string>{"trilinear"});
    EXPECT_EQ(rows.size(), 22u);
    EXPECT_EQ(rows.back().representation, BenchRepresentation::octree);
}

TEST(BenchRows, SampledAndAdaptiveRowsExist) {
    int sampled = 0, adaptive = 0;
    for (const BenchRow& r : bench_rows_for("x")) {
        sampled += r.integration == Integration::sampled;
        adaptive += r.adaptive;
    }
    EXPECT_EQ(sampled, 1 + 8 + 1 + 2);  // direct's one; Interpolate-1/-2 and the splats but one
    EXPECT_EQ(adaptive, 2);
}

TEST(BenchRows, LabelsAndFileStemsAreUnique) {
    std::set<std::string> labels, stems;
    const std::vector<BenchRow> rows = bench_rows_for("spheres");
    for (const BenchRow& r : rows) {
        labels.insert(r.label());
        stems.insert(r.file_stem());
        EXPECT_EQ(r.file_stem().find(' '), std::string::npos);
        EXPECT_EQ(r.file_stem().rfind("spheres-", 0), 0u);
    }
    EXPECT_EQ(labels.size(), rows.size());
    EXPECT_EQ(stems.size(), rows.size());
    EXPECT_EQ(rows.front().label(), "direct-walk nearest pre");
}

}  // namespace
}  // namespace hexray
