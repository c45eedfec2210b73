#include "app/bench_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#include <tbb/info.h>

#include "app/bench_datasets.h"
#include "app/bench_measure.h"
#include "app/bench_peer.h"
#include "app/bench_plot.h"
#include "app/bench_report.h"
#include "app/bench_rows.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_file.h"

namespace hexray {
namespace fs = std::filesystem;

void add_bench_command(CLI::App& app, BenchOptions& o) {
    CLI::App* cmd = app.add_subcommand("bench", "Speed against error: every representation and method, R's Tables 1-2 "
                                                "beside ours, a trade-off plot");
    cmd->add_option("--data", o.data, "Folder with the blunt fin's bluntfinxyz.bin and bluntfinq.bin "
                                      "(default ../shared/data/bluntfin; left out where absent)");
    cmd->add_option("--size", o.size, "Frame side in pixels (default 128, R's)")->check(CLI::Range(8, 4096));
    cmd->add_option("--out", o.out, "Output folder (default out/bench)")->each([&o](const std::string&) {
        o.out_given = true;
    });
    cmd->add_flag("--quick", o.quick, "Tiny generated grids only, one frame each: seconds (CI)");
    cmd->add_option("--peer", o.peer, "Add a peer renderer's rows: vtk (needs /usr/bin/python3 with VTK 9)");
    cmd->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

fs::path default_bench_data() { return fs::path("..") / "shared" / "data" / "bluntfin"; }

namespace {

// Every mistake the options alone can show, before any work.
void check_options(const BenchOptions& o) {
    if (o.peer && *o.peer != "vtk") throw InputError("--peer '" + *o.peer + "': not a peer (expected vtk)");
    if (o.data && o.quick) throw InputError("--data: --quick measures generated grids only (expected one of the two)");
    if (o.data) {
        std::error_code ec;
        if (!fs::is_directory(*o.data, ec))
            throw InputError(SourceLocation(*o.data), "is not a folder", "a folder with bluntfinxyz.bin and bluntfinq.bin");
        for (const char* name : {"bluntfinxyz.bin", "bluntfinq.bin"})
            if (!fs::is_regular_file(*o.data / name, ec))
                throw InputError(SourceLocation(*o.data), std::string("has no ") + name,
                                 "a folder with bluntfinxyz.bin and bluntfinq.bin");
    }
    std::error_code ec;
    if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec))
        throw InputError(SourceLocation(o.out), "--out names a file", "a folder to write the report into");
    const fs::path parent = o.out.has_parent_path() ? o.out.parent_path() : fs::path(".");
    if (o.out_given && !fs::exists(o.out, ec) && !fs::is_directory(parent, ec))
        throw InputError(SourceLocation(parent), "--out's parent folder does not exist", "an existing folder");
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", &tm);
    return buffer;
}

std::string machine_description() {
    std::ifstream in("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

std::string command_line(const BenchOptions& o) {
    std::string c = "hexray bench";
    if (o.quick) c += " --quick";
    if (o.data) c += " --data " + o.data->string();
    if (o.size != 128) c += " --size " + std::to_string(o.size);
    if (o.out_given) c += " --out " + o.out.string();
    if (o.peer) c += " --peer " + *o.peer;
    return c;
}

std::string integration_text(Integration i) { return i == Integration::preintegrated ? "preintegrated" : "sampled"; }

BenchResult result_of(const BenchRow& row, const BenchMeasurement& m) {
    BenchResult r;
    r.dataset = row.dataset;
    r.representation = row.representation_name();
    r.method = std::string(to_string(row.method));
    r.integration = integration_text(row.integration);
    r.adaptive = row.adaptive;
    r.label = row.label();
    r.dims = m.dims;
    r.nodes = m.nodes;
    r.prepare_ms = m.prepare_ms;
    r.frame_ms = m.frame_ms;
    r.peak_bytes = m.peak_bytes;
    r.value_min = m.value_min, r.value_max = m.value_max;
    if (m.value_error) {
        r.value_rmse = m.value_error->rmse;
        r.value_max_error = m.value_error->max;
        r.value_coverage = m.value_error->coverage;
    }
    r.image_rmse = m.image_rmse, r.image_max = m.image_max;
    r.frame = "frames/" + row.file_stem() + ".png";
    return r;
}

struct Frames {
    std::vector<std::pair<std::string, Image>> files;  // relative path, image
};

void progress(const BenchOptions& o, const char* format, const std::string& a, const std::string& b = "") {
    if (!o.quiet) std::fprintf(stderr, format, a.c_str(), b.c_str());
}

void measure_dataset(const BenchOptions& o, const BenchDataset& d, BenchReport& report, Frames& frames) {
    BenchFrameSettings settings;
    settings.size = o.quick ? std::min(o.size, 32) : o.size;
    settings.timed_frames = o.quick ? 1 : 3;
    progress(o, "bench: %s: the reference frame%s\n", d.name);
    const BenchReference reference = render_reference(d, settings);
    const ValueProbes probes = make_value_probes(d);
    BenchDatasetInfo info{d.name, d.description, reference.frame_ms, "frames/" + d.name + "-reference.png"};
    frames.files.emplace_back(info.reference_frame, reference.frame);
    report.datasets.push_back(info);
    const std::vector<BenchRow> rows = bench_rows_for(d.name);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BenchMeasurement m = measure_row(d, rows[i], settings, probes, reference.frame);
        BenchResult r = result_of(rows[i], m);
        if (!o.quiet)
            std::fprintf(stderr, "bench: %s [%zu/%zu] %s: prepare %.1f ms, frame %.1f ms, image RMSE %.3g\n",
                         d.name.c_str(), i + 1, rows.size(), r.label.c_str(), r.prepare_ms, r.frame_ms, r.image_rmse);
        frames.files.emplace_back(r.frame, m.frame);
        report.rows.push_back(std::move(r));
    }
    if (o.peer) {
        std::vector<BenchResult> peer = vtk_peer_rows(d, settings, reference.frame, report.notes, frames.files);
        for (BenchResult& r : peer) report.rows.push_back(std::move(r));
    }
}

std::string bench_plot_label(const BenchResult& r) {
    std::string label = r.method == "nearest"            ? "nn"
                        : r.method == "inverse_distance" ? "idw"
                        : r.method == "trilinear"        ? "tri"
                        : r.method == "isoparametric"    ? "iso"
                                                         : r.method;
    // Only where it is not the representation's own (bench_rows.h): curvilinear
    // cells pre-integrate, rectilinear grids and peers sample.
    const bool rectilinear = r.representation.rfind("interpolate", 0) == 0 || r.representation.rfind("splatted", 0) == 0;
    const std::string usual = rectilinear || r.renderer != "hexray" ? "sampled" : "preintegrated";
    if (r.integration != usual) label += r.integration == "sampled" ? " smp" : " pre";
    if (r.adaptive) label += " adpt";
    return label;
}

// The representations in the plot's legend order; a row's colour is its index.
std::vector<std::string> plot_series(const BenchReport& report) {
    std::vector<std::string> series;
    for (const BenchResult& r : report.rows) {
        const std::string name = r.renderer == "hexray" ? r.representation : r.renderer + " " + r.representation;
        if (std::find(series.begin(), series.end(), name) == series.end()) series.push_back(name);
    }
    return series;
}

Image plot_report(const BenchReport& report) {
    const std::vector<std::string> series = plot_series(report);
    std::vector<PlotPanel> panels;
    for (const BenchDatasetInfo& d : report.datasets) {
        PlotPanel panel{d.name, {}};
        for (const BenchResult& r : report.rows) {
            if (r.dataset != d.name) continue;
            const std::string name = r.renderer == "hexray" ? r.representation : r.renderer + " " + r.representation;
            const int s = static_cast<int>(std::find(series.begin(), series.end(), name) - series.begin());
            panel.points.push_back({r.frame_ms, r.image_rmse, bench_plot_label(r), s});
        }
        panels.push_back(std::move(panel));
    }
    return tradeoff_plot(panels, series, "frame time, ms (log)", "image RMSE vs reference (log)");
}

void write_text(const fs::path& path, const std::string& text) {
    write_file_atomically(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw InputError(SourceLocation(path), "cannot be written");
    });
}

void write_outputs(const BenchOptions& o, const BenchReport& report, const Frames& frames) {
    std::error_code ec;
    fs::create_directories(o.out / "frames", ec);
    if (ec) throw InputError(SourceLocation(o.out), "cannot create the output folder: " + ec.message());
    for (const auto& [name, image] : frames.files) write_image(o.out / name, image);
    write_image(o.out / "tradeoff.png", plot_report(report));
    write_text(o.out / "bench.csv", bench_csv(report));
    write_text(o.out / "bench.json", bench_json(report));
    write_text(o.out / "bench.md", bench_markdown(report));
}

}  // namespace

int run_bench(const BenchOptions& o) {
    check_options(o);
    const auto start = std::chrono::steady_clock::now();
    BenchReport report;
    report.date = utc_now();
    report.machine = machine_description();
    report.command = command_line(o);
    report.size = o.quick ? std::min(o.size, 32) : o.size;
    report.threads = tbb::info::default_concurrency();
    report.quick = o.quick;
    if (o.peer && !vtk_peer_available(report.notes)) progress(o, "bench: %s%s\n", report.notes.back());
    const std::vector<BenchDataset> datasets =
        load_bench_datasets({o.data.value_or(default_bench_data()), o.quick}, report.notes);
    Frames frames;
    for (const BenchDataset& d : datasets) measure_dataset(o, d, report, frames);
    write_outputs(o, report, frames);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet)
        std::fprintf(stderr, "bench: %zu rows in %.1f s; wrote %s\n", report.rows.size(), s,
                     (o.out / "bench.md").string().c_str());
    return 0;
}

}  // namespace hexray
