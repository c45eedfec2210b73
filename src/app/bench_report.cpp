#include "app/bench_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace hexray {
namespace {

std::string fixed(double v, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return buffer;
}

// Three significant digits, for errors spanning decades.
std::string sig3(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return buffer;
}

std::string mib(std::int64_t bytes) { return fixed(static_cast<double>(bytes) / (1024.0 * 1024.0), 1); }

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string q = "\"";
    for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string optional_number(const std::optional<double>& v, int digits = -1) {
    if (!v) return "";
    return digits < 0 ? sig3(*v) : fixed(*v, digits);
}

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

const BenchResult* find_row(const BenchReport& r, const std::string& dataset, const std::string& representation,
                            const std::string& method) {
    for (const BenchResult& row : r.rows)
        // The first such row: each representation's own integration (bench_rows.h).
        if (row.dataset == dataset && row.representation == representation && row.method == method &&
            !row.adaptive && row.renderer == "hexray")
            return &row;
    return nullptr;
}

std::string min_max(const BenchResult* row) {
    return row ? fixed(row->value_min, 2) + "/" + fixed(row->value_max, 2) : "–";
}

std::string seconds(const BenchResult* row, bool prepare) {
    return row ? fixed((prepare ? row->prepare_ms : row->frame_ms) / 1000.0, 3) : "–";
}

// R's Table 1 (blunt fin, density), quoted, and ours from the same rows.
void write_table1(std::ostringstream& out, const BenchReport& r) {
    const std::string fin = "bluntfin";
    const BenchResult* direct = find_row(r, fin, "direct-walk", "isoparametric");
    out << "### R's Table 1 (volume data characteristics) beside ours\n\n"
           "R's values are quoted from Wilhelms et al. 1990, Table 1 (blunt fin, density). Ours are the\n"
           "min/max over the valid nodes of each volume this run rendered.\n\n"
           "| blunt fin | R: original | R: Interpolate 1 | R: Interpolate 2 | ours: original | ours: Interpolate 1 | "
           "ours: Interpolate 2 |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    const auto dims_of = [&](const std::string& rep) {
        const BenchResult* row = find_row(r, fin, rep, "trilinear");
        return row ? row->dims : std::string("–");
    };
    out << "| resolution | 40x32x32 | 40x32x32 | 80x64x64 | " << (direct ? direct->dims : "–") << " | "
        << dims_of("interpolate-1") << " | " << dims_of("interpolate-2") << " |\n";
    out << "| original min/max | 0.19/4.98 | – | – | " << min_max(direct) << " | – | – |\n";
    const char* names[] = {"nearest", "inverse_distance", "trilinear"};
    const char* r_values[][2] = {{"0.38/3.48", "0.34/4.62"}, {"0.38/3.26", "0.36/4.36"}, {"0.40/3.26", "0.36/4.31"}};
    for (int m = 0; m < 3; ++m)
        out << "| " << names[m] << " min/max | – | " << r_values[m][0] << " | " << r_values[m][1] << " | – | "
            << min_max(find_row(r, fin, "interpolate-1", names[m])) << " | "
            << min_max(find_row(r, fin, "interpolate-2", names[m])) << " |\n";
    out << "\n";
}

// R's Table 2 (seconds), quoted, and ours (seconds, wall clock).
void write_table2(std::ostringstream& out, const BenchReport& r) {
    const std::string fin = "bluntfin";
    out << "### R's Table 2 (timing) beside ours\n\n"
           "R: user/system seconds on an SGI Iris 4D/50GT, 128×128 rays zoomed on the middle of the volume,\n"
           "quoted from Wilhelms et al. 1990, Table 2 (their trilinear coefficients took a further ~110 s to\n"
           "precalculate). Ours: wall-clock seconds on this machine (" << r.machine << ", " << r.threads
        << " threads), " << r.size << "×" << r.size << " rays; interpolation is the resample, rendering one frame.\n\n"
           "| blunt fin | R: nearest | R: inverse weights | R: trilinear | ours: nearest | ours: inverse distance | "
           "ours: trilinear |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    struct Line {
        const char* name;
        const char* rep;
        bool prepare;
        const char* r[3];
    };
    const Line lines[] = {{"interpolation time, Interpolate 1", "interpolate-1", true, {"114.7", "128.2", "230.4"}},
                          {"interpolation time, Interpolate 2", "interpolate-2", true, {"936.7", "1030.5", "1061.5"}},
                          {"rendering time, original data", "direct-walk", false, {"700.0", "796.2", "807.8"}},
                          {"rendering time, Interpolate 1", "interpolate-1", false, {"94.1", "189.7", "64.7"}},
                          {"rendering time, Interpolate 2", "interpolate-2", false, {"152.6", "306.4", "97.7"}}};
    const char* methods[] = {"nearest", "inverse_distance", "trilinear"};
    for (const Line& l : lines) {
        out << "| " << l.name << " | " << l.r[0] << " | " << l.r[1] << " | " << l.r[2];
        for (const char* m : methods) out << " | " << seconds(find_row(r, fin, l.rep, m), l.prepare);
        out << " |\n";
    }
    out << "\n";
}

void write_row_table(std::ostringstream& out, const BenchReport& r, const std::string& dataset) {
    out << "| row | dims | prepare ms | frame ms | peak MiB | min/max | value RMSE / max (coverage) | "
           "image RMSE / max | frame |\n| --- | --- | ---: | ---: | ---: | --- | --- | --- | --- |\n";
    for (const BenchResult& row : r.rows) {
        if (row.dataset != dataset) continue;
        out << "| " << (row.renderer == "hexray" ? "" : row.renderer + ": ") << row.label << " | " << row.dims << " | "
            << fixed(row.prepare_ms, 1) << " | " << fixed(row.frame_ms, 1) << " | "
            << (row.renderer == "hexray" ? mib(row.peak_bytes) : std::string("–")) << " | "
            << fixed(row.value_min, 3) << "/" << fixed(row.value_max, 3) << " | ";
        if (row.value_rmse)
            out << sig3(*row.value_rmse) << " / " << sig3(*row.value_max_error) << " ("
                << fixed(100.0 * row.value_coverage.value_or(0.0), 0) << "%)";
        else out << "–";
        out << " | " << sig3(row.image_rmse) << " / " << sig3(row.image_max) << " | [png](" << row.frame << ") |\n";
    }
    out << "\n";
}

}  // namespace

std::string bench_csv(const BenchReport& report) {
    std::ostringstream out;
    out << "dataset,renderer,representation,method,integration,adaptive,label,dims,nodes,prepare_ms,frame_ms,"
           "peak_bytes,value_min,value_max,value_rmse,value_max_error,value_coverage,image_rmse,image_max,frame\n";
    for (const BenchResult& r : report.rows)
        out << csv_field(r.dataset) << ',' << csv_field(r.renderer) << ',' << csv_field(r.representation) << ','
            << csv_field(r.method) << ',' << csv_field(r.integration) << ',' << (r.adaptive ? 1 : 0) << ','
            << csv_field(r.label) << ',' << csv_field(r.dims) << ',' << r.nodes << ',' << fixed(r.prepare_ms, 3) << ',' << fixed(r.frame_ms, 3) << ',' << r.peak_bytes << ','
            << sig3(r.value_min) << ',' << sig3(r.value_max) << ',' << optional_number(r.value_rmse) << ','
            << optional_number(r.value_max_error) << ',' << optional_number(r.value_coverage, 4) << ','
            << sig3(r.image_rmse) << ',' << sig3(r.image_max) << ',' << csv_field(r.frame) << '\n';
    return out.str();
}

std::string bench_json(const BenchReport& report) {
    nlohmann::ordered_json doc;
    doc["date"] = report.date;
    doc["machine"] = report.machine;
    doc["command"] = report.command;
    doc["size"] = report.size;
    doc["threads"] = report.threads;
    doc["quick"] = report.quick;
    doc["datasets"] = nlohmann::ordered_json::array();
    for (const BenchDatasetInfo& d : report.datasets)
        doc["datasets"].push_back({{"name", d.name}, {"description", d.description}, {"reference_ms", d.reference_ms},
                                   {"reference_frame", d.reference_frame}});
    doc["rows"] = nlohmann::ordered_json::array();
    for (const BenchResult& r : report.rows)
        doc["rows"].push_back({{"dataset", r.dataset}, {"renderer", r.renderer}, {"representation", r.representation},
                               {"method", r.method}, {"integration", r.integration}, {"adaptive", r.adaptive},
                               {"label", r.label}, {"dims", r.dims}, {"nodes", r.nodes}, {"prepare_ms", r.prepare_ms},
                               {"frame_ms", r.frame_ms}, {"peak_bytes", r.peak_bytes}, {"value_min", r.value_min},
                               {"value_max", r.value_max}, {"value_rmse", optional_json(r.value_rmse)},
                               {"value_max_error", optional_json(r.value_max_error)},
                               {"value_coverage", optional_json(r.value_coverage)}, {"image_rmse", r.image_rmse},
                               {"image_max", r.image_max}, {"frame", r.frame}});
    doc["notes"] = report.notes;
    return doc.dump(2) + "\n";
}

std::string bench_markdown_table(const BenchReport& report) {
    std::ostringstream out;
    for (const BenchDatasetInfo& d : report.datasets) {
        out << "**" << d.name << "**: " << d.description << "; reference frame " << fixed(d.reference_ms, 0)
            << " ms.\n\n";
        write_row_table(out, report, d.name);
    }
    return out.str();
}

std::string bench_markdown(const BenchReport& report) {
    std::ostringstream out;
    out << "# hexray bench: speed against error\n\n"
        << "Generated by `" << report.command << "` on " << report.date << ", " << report.machine << ", "
        << report.threads << " threads; frames " << report.size << "×" << report.size << ".\n\n"
        << "- **prepare**: what a representation costs before its first frame, loading excluded: the resample "
           "(Interpolate-1/-2), the splat, the cell tables of a direct volume, the octree build.\n"
        << "- **frame**: the median wall time of the frames timed (the per-frame projection included).\n"
        << "- **peak MiB**: the resident-set high-water mark during prepare and frames minus the resident set "
           "before (Linux VmHWM reset per row, after malloc_trim has returned what earlier rows freed): memory "
           "the row touched, not what it reserved; a lower bound where the allocator still reuses pages it kept.\n"
        << "- **min/max**: the volume's own nodes (R's Table 1).\n"
        << "- **value error**: against the analytic field at the cell centres of the Interpolate-2 lattice that lie "
           "in the grid; coverage is the share of those points the representation has a value at.\n"
        << "- **image error**: RMSE and largest difference over RGBA (full scale 1, linear, black background) "
           "against the dataset's reference frame: direct isoparametric, 1/16 of the default step, 4 samples "
           "per pixel, every pixel traced.\n\n";
    for (const std::string& note : report.notes) out << "> " << note << "\n\n";
    out << "## Rows\n\n" << bench_markdown_table(report);
    out << "![frame time against image error](tradeoff.png)\n\n";
    out << "## R's tables\n\n";
    write_table1(out, report);
    write_table2(out, report);
    return out.str();
}

}  // namespace hexray
