#include "app/splat_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>


#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include "core/file_extension.h"
#include "app/page_faults.h"
#include "app/grid_output_options.h"
#include "app/plane_progress_bar.h"
#include "app/huge_page_heap.h"
#include "app/progress_bar.h"
#include "app/thread_limit.h"
#include "app/resample_command.h"  // the --dims, --box and --carve parsers
#include "app/stats_json.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/curvilinear_input.h"
#include "io/point_cloud_file.h"
#include "io/streamed_vtk_xml.h"
#include "io/volume_file.h"
#include "io/volume/volume_arrays.h"
#include "io/volume/vtk_xml.h"
#include "resample/block_choice.h"
#include "resample/local_spacing.h"
#include "resample/output_box.h"
#include "resample/plane_spacing.h"
#include "resample/splat_grid.h"
#include "resample/splat_radius.h"
#include "resample/structured_points.h"

namespace hexray {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// Rectilinear volumes whose nodes become points (.vtk is read as a
// structured grid, as `hexray resample` reads it).
bool is_rectilinear_volume(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    const std::vector<std::string> readable = readable_volume_extensions();
    return ext != ".vtk" && std::find(readable.begin(), readable.end(), ext) != readable.end();
}

}  // namespace

std::filesystem::path splat_output_path(const std::filesystem::path& output, bool variable_spacing) {
    if (!output.has_extension()) return std::filesystem::path(output).concat(variable_spacing ? ".vtr" : ".vti");
    const std::filesystem::path checked = resample_output_path(output);
    if (variable_spacing && lower_extension(checked) == ".vti")
        throw InputError(SourceLocation(output), "a .vti holds evenly spaced planes only, and --spacing variable "
                                                 "spaces them unevenly",
                         ".vtr, .vtk or .viper (or .nrrd, which keeps the positions of the planes only where "
                         "they are even)");
    return checked;
}

void add_splat_command(CLI::App& app, SplatOptions& o) {
    CLI::App* cmd = app.add_subcommand("splat", "Splat points (a grid's nodes, or a CSV/PLY cloud) onto a rectilinear grid");
    cmd->add_option("input", o.input, "PLOT3D grid, VTK structured grid, rectilinear volume, .csv or .ply points")
        ->required();
    cmd->add_option("solution", o.solution, "PLOT3D solution (Q) file, for derived fields (mach, pressure, ...)");
    cmd->add_option("--field", o.field, "The value to splat: a field, column or vertex property")->required();
    cmd->add_option("--filter", o.filter, "gaussian, density (A-buffer) or zbuffer")->required();
    auto* dims = cmd->add_option("--dims", o.dims, "Output planes NXxNYxNZ, e.g. 80x64x64");
    auto* scale = cmd->add_option("--scale", o.scale, "Output planes: a structured input's own node counts times S");
    dims->excludes(scale);
    scale->excludes(dims);
    cmd->add_option("--radius-multiplier", o.radius_multiplier,
                    "M: r = M x mean(smallest, largest output cell dimension) (default 1)");
    cmd->add_option("--sigmas", o.sigmas, "Gaussian standard deviations in one radius, sigma = r/N (default 2)");
    cmd->add_flag("--adaptive-radius", o.adaptive_radius,
                  "Each point's radius M x its input spacing (edges at its node; 8th nearest neighbour in a cloud)");
    cmd->add_option("--spacing", o.spacing, "constant (default) or variable (M's data-driven planes; writes .vtr)");
    cmd->add_flag("-f,--force-range", o.force_range, "With --spacing variable: keep planes at the min and max");
    cmd->add_option("--box", o.box, "Output box x0,x1,y0,y1,z0,z1 (default: the points' bounds)");
    cmd->add_option("--carve", o.carve, "Structured input: only nodes i0:i1,j0:j1,k0:k1 (inclusive, from 0)");
    cmd->add_option("--block", o.block, "Structured input: only block N (from 0; default every block)");
    add_grid_output_options(*cmd, o);
    add_plot3d_layout_options(*cmd, o);
}

namespace {

struct SplatInput {
    SplatPoints points;
    std::vector<double> spacing;     // per point, with --adaptive-radius
    std::optional<GridDims> own;     // a structured input's node counts, for --scale
};

SplatInput read_structured(const SplatOptions& o, const std::optional<NodeRanges>& carve) {
    CurvilinearInput input;
    if (is_rectilinear_volume(o.input)) {
        if (o.solution)
            throw InputError(SourceLocation(*o.solution), "a rectilinear volume takes no solution file",
                             "a PLOT3D grid before a solution");
        input.blocks.push_back(rectilinear_as_curvilinear(read_volume(o.input)));
        if (!input.blocks.front().has_field(o.field)) input.blocks.front().field(o.field);  // names the fields there are
    } else {
        input = read_curvilinear_input(o.input, o.solution, plot3d_overrides(o));
        provide_field(input, o.field, o.gas, o.input);
    }
    SplatInput in;
    const std::vector<CurvilinearBlock> blocks = choose_blocks(input.blocks, o.block, carve);
    if (o.scale) in.own = own_dims(blocks);
    for (const CurvilinearBlock& b : blocks)
        append_structured_points(*b.grid, o.field, b.carve.value_or(all_cells(b.grid->dims())), in.points,
                                 o.adaptive_radius ? &in.spacing : nullptr);
    return in;
}

SplatInput read_input(const SplatOptions& o, const std::optional<NodeRanges>& carve) {
    if (!is_point_cloud_file(o.input)) return read_structured(o, carve);
    if (o.solution)
        throw InputError(SourceLocation(*o.solution), "a point cloud takes no solution file",
                         "the value as a column or vertex property, named by --field");
    if (carve) throw InputError("--carve: " + o.input.string() + " is a point cloud, with no node indices to carve "
                                "(expected a structured grid)");
    if (o.block) throw InputError("--block: " + o.input.string() + " is a point cloud, with no blocks");
    if (o.scale) throw InputError("--scale: " + o.input.string() + " is a point cloud, with no node counts to scale "
                                  "(expected --dims NXxNYxNZ)");
    SplatInput in;
    in.points = read_point_cloud(o.input, o.field);
    if (o.adaptive_radius) in.spacing = cloud_point_spacing(in.points.positions);
    return in;
}

// The bounds of the points with a finite position and value, in parallel
// (a cloud's million points took 10 ms alone); min and max are exact, so
// the bounds are the same for any thread count. Empty: lo > hi.
std::pair<glm::dvec3, glm::dvec3> finite_point_bounds(const SplatPoints& points) {
    using Bounds = std::pair<glm::dvec3, glm::dvec3>;
    const Bounds none{glm::dvec3(std::numeric_limits<double>::infinity()),
                      glm::dvec3(-std::numeric_limits<double>::infinity())};
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, points.size(), std::size_t{1} << 14), none,
        [&](const tbb::blocked_range<std::size_t>& range, Bounds b) {
            for (std::size_t p = range.begin(); p < range.end(); ++p) {
                const glm::dvec3& q = points.positions[p];
                const double v = points.values[p];
                // x − x is 0 for a finite x, NaN otherwise: one test for all four.
                if (((q.x - q.x) + (q.y - q.y)) + ((q.z - q.z) + (v - v)) != 0.0) continue;
                b.first = glm::min(b.first, q);
                b.second = glm::max(b.second, q);
            }
            return b;
        },
        [](const Bounds& a, const Bounds& b) {
            return Bounds{glm::min(a.first, b.first), glm::max(a.second, b.second)};
        });
}

// The bounds of the points a splat uses (finite position and value).
OutputBox output_box(const SplatOptions& o, const SplatInput& in) {
    const GridDims dims = o.dims ? parse_resample_dims(*o.dims) : scaled_dims(*in.own, *o.scale);
    if (o.box) {
        const auto b = parse_resample_box(*o.box);
        return make_output_box({b[0], b[2], b[4]}, {b[1], b[3], b[5]}, dims, "--box");
    }
    const auto [lo, hi] = finite_point_bounds(in.points);
    if (!(lo.x <= hi.x))
        throw InputError(SourceLocation(o.input), "no point with a finite position and value of '" + o.field + "'",
                         "at least one point to splat");
    return make_output_box(lo, hi, dims, o.input.string() + ": the points' bounds");
}

std::array<std::vector<double>, 3> output_planes(const OutputBox& box, const SplatOptions& o, const SplatPoints& pts) {
    std::array<std::vector<double>, 3> planes;
    const std::array<std::size_t, 3> n{box.dims.nx, box.dims.ny, box.dims.nz};
    for (int a = 0; a < 3; ++a) {
        if (o.spacing == "constant") {
            planes[a] = box.planes(a);
            continue;
        }
        std::vector<double> coords(pts.size());
        for (std::size_t p = 0; p < pts.size(); ++p) coords[p] = pts.positions[p][a];
        planes[a] = variable_planes(coords, box.min[a], box.max[a], n[a], o.force_range);
    }
    return planes;
}

}  // namespace

namespace {


// The phases' ends, and the page faults counted at each.
struct SplatTimes {
    Clock::time_point start, read, setup, splatted, end;
    long long start_faults = 0, read_faults = 0, splat_faults = 0, end_faults = 0;

    void mark_start() {
        start = Clock::now();
        start_faults = page_faults_so_far();
    }
    void mark_read() {
        read = Clock::now();
        read_faults = page_faults_so_far();
    }
    void mark_splatted() {
        splatted = Clock::now();
        splat_faults = page_faults_so_far();
    }
    void mark_end() {
        end = Clock::now();
        end_faults = page_faults_so_far();
    }
};

struct SplatRun {
    std::filesystem::path out;
    SplatSettings settings;
    std::size_t points = 0;
    GridDims dims;
    long long filled = 0;  // nodes some point reached
};

void print_stats(const SplatOptions& o, const SplatRun& run, const SplatTimes& t) {
    const long long cores = std::min<long long>(
        tbb::this_task_arena::max_concurrency(),
        static_cast<long long>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
    const double splat_s = ms_between(t.setup, t.splatted) / 1000.0;
    const GridDims d = run.dims;
    StatsJson json;
    json.add("input", o.input.string());
    json.add("output", run.out.string());
    json.add("filter", o.filter);
    json.add("spacing", o.spacing);
    json.add("dims", std::to_string(d.nx) + "x" + std::to_string(d.ny) + "x" + std::to_string(d.nz));
    json.add("points", static_cast<long long>(run.points));
    json.add("nodes", static_cast<long long>(d.nx * d.ny * d.nz));
    json.add("filled_nodes", run.filled);
    json.add("radius", run.settings.radius);
    json.add("adaptive_radius", o.adaptive_radius ? 1 : 0);
    json.add("sigmas", run.settings.sigmas);
    json.add("threads", cores);
    json.add("read_ms", ms_between(t.start, t.read));
    json.add("setup_ms", ms_between(t.read, t.setup));
    json.add("splat_ms", ms_between(t.setup, t.splatted));
    json.add("write_ms", ms_between(t.splatted, t.end));
    json.add("total_ms", ms_between(t.start, t.end));
    json.add("points_per_second_per_core",
             splat_s > 0.0 ? static_cast<double>(run.points) / splat_s / static_cast<double>(cores) : 0.0);
    json.add("page_faults", t.end_faults);  // the whole process's, start-up included
    json.add("start_page_faults", t.start_faults);
    json.add("read_page_faults", t.read_faults - t.start_faults);
    json.add("splat_page_faults", t.splat_faults - t.read_faults);
    json.add("write_page_faults", t.end_faults - t.splat_faults);
    std::printf("%s\n", json.str().c_str());
}

void splat_streamed(const SplatPoints& points, const std::array<std::vector<double>, 3>& planes,
                    const std::string& field, bool quiet, SplatRun& run, SplatTimes& t) {
    const std::size_t nx = planes[0].size(), plane_nodes = nx * planes[1].size();
    const std::uint64_t nodes = plane_nodes * planes[2].size();
    const VtkXmlKind kind = lower_extension(run.out) == ".vti" ? VtkXmlKind::ImageData : VtkXmlKind::RectilinearGrid;
    const std::array<VtkXmlArraySpec, 2> arrays{{{field, ValueType::Float32, nodes * sizeof(float)},
                                                 {std::string(kValidityArrayName), ValueType::UInt8, nodes}}};
    const VtkXmlRawLayout layout = vtk_xml_raw_layout(run.out, RectilinearGrid(planes[0], planes[1], planes[2]), kind, arrays,
                                                      grid_write_options(run.out));
    PlaneProgressBar bar("splatting", quiet);
    write_file_atomically(run.out, [&](const std::filesystem::path& tmp) {
        StreamedVtkXmlFile file(tmp, run.out, layout);
        const auto to_file = [&](const SplatPlane& plane) {
            file.write(0, plane.k * plane_nodes * sizeof(float), std::as_bytes(plane.values));
            // The validity's empty rows stay unwritten: zeros, read back from a hole.
            const std::size_t from = plane.rows_begin * nx, to = plane.rows_end * nx;
            if (from < to) file.write(1, plane.k * plane_nodes + from, std::as_bytes(plane.valid.subspan(from, to - from)));
        };
        run.filled = static_cast<long long>(splat_points_to(points, planes, run.settings, to_file, bar.callback()));
        t.mark_splatted();
        file.close();
    });
}

void splat_in_memory(const SplatPoints& points, std::array<std::vector<double>, 3> planes, const std::string& field,
                     bool quiet, SplatRun& run, SplatTimes& t) {
    SplatResult result = [&] {
        PlaneProgressBar bar("splatting", quiet);
        return splat_points(points, std::move(planes), run.settings, field, bar.callback());
    }();
    t.mark_splatted();
    for (std::uint8_t v : result.grid.validity()) run.filled += v;
    write_volume(run.out, result.grid, grid_write_options(run.out));
}

// Everything the command line alone can get wrong, before any reading.
SplatSettings checked_settings(const SplatOptions& o) {
    const auto filter = parse_splat_filter(o.filter);
    if (!filter) throw InputError("--filter '" + o.filter + "': not a filter (expected gaussian, density or zbuffer)");
    if (o.spacing != "constant" && o.spacing != "variable")
        throw InputError("--spacing '" + o.spacing + "': not a spacing (expected constant or variable)");
    if (!(o.sigmas > 0.0) || !std::isfinite(o.sigmas))
        throw InputError("--sigmas " + std::to_string(o.sigmas) + ": not a positive number (expected e.g. 2)");
    if (!(o.radius_multiplier > 0.0) || !std::isfinite(o.radius_multiplier))
        throw InputError("--radius-multiplier " + std::to_string(o.radius_multiplier) +
                         ": not a positive number (expected e.g. 1, M's default)");
    if (!o.dims && !o.scale) throw InputError("splat: no output size (expected --dims NXxNYxNZ or --scale S)");
    if (o.dims) parse_resample_dims(*o.dims);
    if (o.scale && !(*o.scale > 0.0)) scaled_dims({1, 1, 1}, *o.scale);  // its message
    if (o.box) parse_resample_box(*o.box);
    SplatSettings s;
    s.filter = *filter;
    s.sigmas = o.sigmas;
    return s;
}

}  // namespace

int run_splat(const SplatOptions& o) {
    SplatTimes t;
    t.mark_start();
    prepare_heap_for_large_arrays(kLargeArrayHeapReserve);
    const auto thread_limit = limit_threads(o.threads);
    SplatRun run;
    run.settings = checked_settings(o);
    run.out = splat_output_path(o.output, o.spacing == "variable");
    check_output_folder(run.out);
    const std::optional<NodeRanges> carve = o.carve ? std::optional(parse_carve(*o.carve)) : std::nullopt;

    SplatInput in = read_input(o, carve);
    t.mark_read();
    const OutputBox box = output_box(o, in);
    std::array<std::vector<double>, 3> planes = output_planes(box, o, in.points);
    run.settings.radius = grid_filter_radius(planes, o.radius_multiplier, "--dims");
    if (o.adaptive_radius) in.points.radii = adaptive_radii(in.spacing, o.radius_multiplier, run.settings.radius);
    run.points = in.points.size();
    run.dims = GridDims{planes[0].size(), planes[1].size(), planes[2].size()};
    t.setup = Clock::now();
    if (streams_planes(run.out))
        splat_streamed(in.points, planes, o.field, o.quiet, run, t);
    else
        splat_in_memory(in.points, std::move(planes), o.field, o.quiet, run, t);
    t.mark_end();

    if (run.filled == 0 && !o.quiet)
        std::fprintf(stderr, "hexray: warning: no point reached an output node: %s is all empty\n",
                     run.out.string().c_str());
    if (!o.quiet && !o.stats) std::printf("wrote %s\n", run.out.string().c_str());
    if (o.stats) print_stats(o, run, t);
    return 0;
}

}  // namespace hexray
