#pragma once
// `hexray bench`: speed against error, as a command (issue 15). Builds every
// row of the matrix (app/bench_rows.h) on each dataset (app/bench_datasets.h)
// through the scene and render pipeline in this process, measures it
// (app/bench_measure.h) and writes bench.md, bench.csv, bench.json, the
// frames and tradeoff.png (app/bench_report.h, app/bench_plot.h) into --out.
// With --peer vtk, VTK 9.1's rows measured by bench/vtk_bench_peer.py in the
// same run (app/bench_peer.h).

#include <filesystem>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace hexray {

struct BenchOptions {
    std::optional<std::filesystem::path> data;  // the blunt fin's folder; default ../shared/data/bluntfin
    int size = 128;
    std::filesystem::path out = "out/bench";
    bool out_given = false;
    bool quick = false;
    std::optional<std::string> peer;  // "vtk"
    bool quiet = false;
};

void add_bench_command(CLI::App& app, BenchOptions& options);

/// The folder the blunt fin is looked for in when --data is not given.
std::filesystem::path default_bench_data();

/// Runs the bench. Mistakes in the options throw InputError before anything
/// is measured or written; returns the exit status otherwise.
int run_bench(const BenchOptions& options);

}  // namespace hexray
