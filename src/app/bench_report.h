#pragma once
// `hexray bench`'s outputs: bench.md (ours beside R's Tables 1 and 2),
// bench.csv and bench.json. Writers only: they compute nothing but format,
// so tests feed them rows by hand.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexray {

/// One measured row, hexray's or a peer's.
struct BenchResult {
    std::string dataset;
    std::string renderer = "hexray";  // or "vtk 9.1"
    std::string representation;       // "direct-walk", "interpolate-2", "vtk-unstructured", ...
    std::string method;               // "isoparametric", ...
    std::string integration;          // "preintegrated" or "sampled"
    bool adaptive = false;
    std::string label;  // short, for the plot
    std::string dims;   // the volume's node counts
    std::uint64_t nodes = 0;
    double prepare_ms = 0.0;
    double frame_ms = 0.0;
    std::int64_t peak_bytes = 0;  // hexray rows only (bench_measure.h says what it is); 0 for a peer
    double value_min = 0.0, value_max = 0.0;
    std::optional<double> value_rmse, value_max_error, value_coverage;  // none: no analytic field
    double image_rmse = 0.0, image_max = 0.0;
    std::string frame;  // the frame's file, relative to the report
};

struct BenchDatasetInfo {
    std::string name, description;
    double reference_ms = 0.0;  // the reference frame's time
    std::string reference_frame;
};

struct BenchReport {
    std::string date;     // UTC, ISO 8601
    std::string machine;  // CPU model, cores
    std::string command;  // the command line that made it
    int size = 128;
    int threads = 1;
    bool quick = false;
    std::vector<BenchDatasetInfo> datasets;
    std::vector<BenchResult> rows;
    std::vector<std::string> notes;  // datasets or peers left out, and why
};

std::string bench_csv(const BenchReport& report);
std::string bench_json(const BenchReport& report);
std::string bench_markdown(const BenchReport& report);
/// Only the trade-off table (the README's "Speed against error" quotes it).
std::string bench_markdown_table(const BenchReport& report);

}  // namespace hexray
