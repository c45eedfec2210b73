#include "app/resample_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>


#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "core/file_extension.h"
#include "app/page_faults.h"
#include "app/grid_output_options.h"
#include "app/plane_progress_bar.h"
#include "app/huge_page_heap.h"
#include "app/progress_bar.h"
#include "app/thread_limit.h"
#include "app/stats_json.h"
#include "core/error.h"
#include "grid/curvilinear_sampler.h"
#include "io/atomic_file.h"
#include "io/curvilinear_input.h"
#include "io/streamed_vtk_xml.h"
#include "io/volume/volume_arrays.h"
#include "io/volume_file.h"
#include "resample/block_choice.h"
#include "resample/resample_grid.h"

namespace hexray {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t at = text.find(separator); at != std::string_view::npos; at = text.find(separator, start)) {
        parts.push_back(text.substr(start, at - start));
        start = at + 1;
    }
    parts.push_back(text.substr(start));
    return parts;
}

template <class Number>
std::optional<Number> whole_number(std::string_view text) {
    Number value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
    return value;
}

std::string joined_extensions() {
    std::string list;
    for (const std::string& e : writable_volume_extensions()) list += (list.empty() ? "" : " ") + e;
    return list;
}

}  // namespace

GridDims parse_resample_dims(std::string_view text) {
    std::string lower(text);
    for (char& c : lower)
        if (c == 'X') c = 'x';
    const auto parts = split(lower, 'x');
    const std::string problem = "--dims '" + std::string(text) + "': ";
    if (parts.size() != 3) throw InputError(problem + "not three node counts (expected NXxNYxNZ, e.g. 80x64x64)");
    std::array<std::size_t, 3> n{};
    for (int a = 0; a < 3; ++a) {
        const auto value = whole_number<std::size_t>(parts[a]);
        if (!value || *value == 0)
            throw InputError(problem + "'" + std::string(parts[a]) + "' is not a node count (expected an integer >= 1)");
        n[a] = *value;
    }
    const double total = double(n[0]) * double(n[1]) * double(n[2]);
    if (total >= 4294967296.0)
        throw InputError(problem + "more than 2^32 nodes (expected a smaller grid)");
    return {n[0], n[1], n[2]};
}

std::array<double, 6> parse_resample_box(std::string_view text) {
    const auto parts = split(text, ',');
    const std::string problem = "--box '" + std::string(text) + "': ";
    if (parts.size() != 6) throw InputError(problem + "not six numbers (expected x0,x1,y0,y1,z0,z1)");
    std::array<double, 6> box{};
    for (std::size_t n = 0; n < 6; ++n) {
        const auto value = whole_number<double>(parts[n]);
        if (!value || !std::isfinite(*value))
            throw InputError(problem + "'" + std::string(parts[n]) + "' is not a finite number");
        box[n] = *value;
    }
    return box;
}

NodeRanges parse_carve(std::string_view text) {
    const auto parts = split(text, ',');
    const std::string problem = "--carve '" + std::string(text) + "': ";
    if (parts.size() != 3)
        throw InputError(problem + "not three ranges (expected i0:i1,j0:j1,k0:k1, node indices from 0)");
    NodeRanges ranges;
    for (int a = 0; a < 3; ++a) {
        if (parts[a].empty() || parts[a] == ":") continue;
        const auto ends = split(parts[a], ':');
        const auto lo = ends.size() == 2 ? whole_number<std::size_t>(ends[0]) : std::nullopt;
        const auto hi = ends.size() == 2 ? whole_number<std::size_t>(ends[1]) : std::nullopt;
        if (!lo || !hi)
            throw InputError(problem + "'" + std::string(parts[a]) + "' is not a range (expected FIRST:LAST, e.g. 0:20)");
        ranges.axes[a] = std::array<std::size_t, 2>{*lo, *hi};
    }
    return ranges;
}

std::filesystem::path resample_output_path(const std::filesystem::path& output) {
    if (!output.has_extension()) return std::filesystem::path(output).concat(".vti");
    const std::string ext = lower_extension(output);
    for (const std::string& known : writable_volume_extensions())
        if (ext == known) return output;
    throw InputError(SourceLocation(output), "cannot write a volume as '" + ext + "'", joined_extensions());
}

void add_resample_command(CLI::App& app, ResampleOptions& o) {
    CLI::App* cmd = app.add_subcommand("resample", "Resample a curvilinear grid onto a rectilinear one");
    cmd->add_option("grid", o.grid, "PLOT3D grid (XYZ) file, or a VTK structured grid (.vts, .vtk)")->required();
    cmd->add_option("solution", o.solution, "PLOT3D solution (Q) file, for derived fields");
    cmd->add_option("--field", o.field, "The field to resample, e.g. density")->required();
    cmd->add_option("--method", o.method, "nearest, inverse_distance, trilinear or isoparametric")->required();
    auto* dims = cmd->add_option("--dims", o.dims, "Output nodes NXxNYxNZ, e.g. 80x64x64");
    auto* scale = cmd->add_option("--scale", o.scale, "Output nodes: the grid's own times S (R's Interpolate-2: 2)");
    dims->excludes(scale);
    scale->excludes(dims);
    cmd->add_option("--box", o.box, "Output box x0,x1,y0,y1,z0,z1 (default: the grid's bounds, after carving)");
    cmd->add_option("--carve", o.carve, "Only the cells between node indices i0:i1,j0:j1,k0:k1 (inclusive, from 0)");
    cmd->add_option("--block", o.block, "Only block N (from 0; default: every block, the first in file order "
                                        "answering where they overlap)");
    add_grid_output_options(*cmd, o);
    add_plot3d_layout_options(*cmd, o);
}

namespace {

struct ResampleTimes {
    Clock::time_point start, read, setup, sampled, end;
};

OutputBox output_box(const ResampleOptions& o, const std::vector<CurvilinearBlock>& blocks,
                     const CurvilinearSampler& sampler) {
    const GridDims dims = o.dims ? parse_resample_dims(*o.dims) : scaled_dims(own_dims(blocks), *o.scale);
    if (!o.box) return sampled_bounds_box(sampler.bounds_min(), sampler.bounds_max(), dims, o.grid.string() + ": its bounds");
    const auto b = parse_resample_box(*o.box);
    return make_output_box({b[0], b[2], b[4]}, {b[1], b[3], b[5]}, dims, "--box");
}

// What the --stats line and the empty-output warning need of the output.
struct ResampledNodes {
    GridDims dims;
    long long valid = 0;
    long long count() const { return static_cast<long long>(dims.nx * dims.ny * dims.nz); }
};

void print_stats(const ResampleOptions& o, const std::filesystem::path& out, const ResampledNodes& nodes,
                 const LocationCounts& counts, const ResampleTimes& t) {
    // The threads the loop could use: the arena's, capped by --threads.
    const long long cores = std::min<long long>(
        tbb::this_task_arena::max_concurrency(),
        static_cast<long long>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
    const double sample_s = ms_between(t.setup, t.sampled) / 1000.0;
    StatsJson json;
    json.add("grid", o.grid.string());
    json.add("output", out.string());
    json.add("method", o.method);
    json.add("dims", std::to_string(nodes.dims.nx) + "x" + std::to_string(nodes.dims.ny) + "x" +
                         std::to_string(nodes.dims.nz));
    json.add("points", nodes.count());
    json.add("valid_points", nodes.valid);
    json.add("threads", cores);
    json.add("read_ms", ms_between(t.start, t.read));
    json.add("setup_ms", ms_between(t.read, t.setup));
    json.add("sample_ms", ms_between(t.setup, t.sampled));
    json.add("write_ms", ms_between(t.sampled, t.end));
    json.add("total_ms", ms_between(t.start, t.end));
    json.add("points_per_second_per_core",
             sample_s > 0.0 ? static_cast<double>(nodes.count()) / sample_s / static_cast<double>(cores) : 0.0);
    json.add("page_faults", page_faults_so_far());  // they cost more than the sampling on some machines
    json.add("walk", static_cast<long long>(counts.walk));
    json.add("fallback", static_cast<long long>(counts.fallback));
    json.add("outside", static_cast<long long>(counts.outside));
    std::printf("%s\n", json.str().c_str());
}

RowSample rows_of(const CurvilinearSampler& sampler) {
    return [&sampler](const SampleRow& row, LocatorHint& hint, std::span<float> values, std::span<std::uint8_t> valid) {
        sampler.sample_row(row, hint, values, valid);
    };
}

ResampledNodes resample_streamed(const OutputBox& box, const std::string& field, const CurvilinearSampler& sampler,
                                 const std::filesystem::path& out, bool quiet, ResampleTimes& t) {
    const GridDims dims = box.dims;
    const std::size_t plane_nodes = dims.nx * dims.ny;
    const std::uint64_t nodes = box.node_count();
    const VtkXmlKind kind = lower_extension(out) == ".vti" ? VtkXmlKind::ImageData : VtkXmlKind::RectilinearGrid;
    const std::array<VtkXmlArraySpec, 2> arrays{{{field, ValueType::Float32, nodes * sizeof(float)},
                                                 {std::string(kValidityArrayName), ValueType::UInt8, nodes}}};
    const VtkXmlRawLayout layout = vtk_xml_raw_layout(out, RectilinearGrid(box.planes(0), box.planes(1), box.planes(2)),
                                                      kind, arrays, grid_write_options(out));
    ResampledNodes result{dims, 0};
    PlaneProgressBar bar("resampling", quiet);
    write_file_atomically(out, [&](const std::filesystem::path& tmp) {
        StreamedVtkXmlFile file(tmp, out, layout);
        const auto to_file = [&](const ResampledPlane& plane) {
            file.write(0, plane.k * plane_nodes * sizeof(float), std::as_bytes(plane.values));
            file.write(1, plane.k * plane_nodes, std::as_bytes(plane.valid));
        };
        result.valid = static_cast<long long>(resample_planes_to(box, rows_of(sampler), to_file, bar.callback()));
        t.sampled = Clock::now();
        file.close();
    });
    return result;
}

ResampledNodes resample_in_memory(const OutputBox& box, const std::string& field, const CurvilinearSampler& sampler,
                                  const std::filesystem::path& out, bool quiet, ResampleTimes& t) {
    const RectilinearGrid grid = [&] {
        PlaneProgressBar bar("resampling", quiet);
        return resample_grid(box, field, rows_of(sampler), bar.callback());
    }();
    t.sampled = Clock::now();
    ResampledNodes result{grid.dims(), 0};
    for (std::uint8_t v : grid.validity()) result.valid += v;
    write_volume(out, grid, grid_write_options(out));
    return result;
}

}  // namespace

int run_resample(const ResampleOptions& o) {
    ResampleTimes t;
    t.start = Clock::now();
    prepare_heap_for_large_arrays(kLargeArrayHeapReserve);
    const auto thread_limit = limit_threads(o.threads);
    const auto method = parse_interpolation(o.method);
    if (!method)
        throw InputError("--method '" + o.method +
                         "': not an interpolation (expected nearest, inverse_distance, trilinear or isoparametric)");
    // Everything the command line alone can get wrong fails before any reading.
    const std::filesystem::path out = resample_output_path(o.output);
    check_output_folder(out);
    if (!o.dims && !o.scale) throw InputError("resample: no output size (expected --dims NXxNYxNZ or --scale S)");
    if (o.dims) parse_resample_dims(*o.dims);
    if (o.box) parse_resample_box(*o.box);
    const std::optional<NodeRanges> carve = o.carve ? std::optional(parse_carve(*o.carve)) : std::nullopt;

    CurvilinearInput input = read_curvilinear_input(o.grid, o.solution, plot3d_overrides(o));
    provide_field(input, o.field, o.gas, o.grid);
    t.read = Clock::now();
    const std::vector<CurvilinearBlock> blocks = choose_blocks(input.blocks, o.block, carve);
    const CurvilinearSampler sampler(blocks, o.field, *method);
    sampler.prepare_location();  // outside the slab loop, so its passes run on every thread
    const OutputBox box = output_box(o, blocks, sampler);
    t.setup = Clock::now();
    const ResampledNodes nodes = streams_planes(out) ? resample_streamed(box, o.field, sampler, out, o.quiet, t)
                                                     : resample_in_memory(box, o.field, sampler, out, o.quiet, t);
    t.end = Clock::now();

    if (nodes.valid == 0 && !o.quiet)
        std::fprintf(stderr, "hexray: warning: no output node lies in a cell of the grid: %s is all empty\n",
                     out.string().c_str());
    if (!o.quiet && !o.stats) std::printf("wrote %s\n", out.string().c_str());
    if (o.stats) print_stats(o, out, nodes, sampler.location_counts(), t);
    return 0;
}

}  // namespace hexray
