// The `hexray` command: subcommands only parse their options and delegate.
// Exit status: 0 success, 2 a mistake in the input or the command line,
// 3 an internal error.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string_view>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/bench_command.h"
#include "app/generate_command.h"
#include "app/info_command.h"
#include "app/render_command.h"
#include "app/resample_command.h"
#include "app/splat_command.h"
#include "core/error.h"

namespace {

constexpr int kExitInputError = 2;
constexpr int kExitInternalError = 3;

void add_render_command(CLI::App& app, hexray::RenderOptions& options) {
    CLI::App* render = app.add_subcommand("render", "Render a scene file to an image");
    render->add_option("scene", options.scene, "Scene file (TOML)");
    render->add_option("-o,--output", options.output,
                       "Output image (.png 8-bit, .tif 16-bit, .exr float); default out/<scene name>.png");
    render->add_option("--width", options.width,
                       "Image width in pixels (overrides [image] width; alone, keeps the scene's aspect ratio)")
        ->check(CLI::Range(1, 32768));
    render->add_option("--height", options.height,
                       "Image height in pixels (overrides [image] height; alone, keeps the scene's aspect ratio)")
        ->check(CLI::Range(1, 32768));
    render->add_option("--scale", options.scale, "Both image sides times S, e.g. 0.25 for a quick preview")
        ->check(CLI::Range(1.0 / 1024.0, 1024.0));
    render->add_flag("--list-presets", options.list_presets, "Print the built-in colour maps (transfer preset names)");
    render->add_option("--threads", options.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    render->add_flag("--stats", options.stats, "Print timings and counts as one JSON line on stdout");
    render->add_flag("-q,--quiet", options.quiet, "No progress bar and no messages");
    render->add_flag("--print-scene", options.print_scene,
                     "Print the scene as read, every default filled in, as TOML on stdout, and render nothing");
    render->add_option("--max-memory", options.max_memory,
                       "Refuse work estimated to need more memory: 512M, 2G or bytes (default: the memory available)");
    render->add_option("--set", options.overrides,
                       "Override a scene key, KEY=VALUE, e.g. object.0.grid=/data/bluntfinxyz.bin (repeatable)");
}

void add_info_command(CLI::App& app, hexray::InfoOptions& options) {
    CLI::App* info =
        app.add_subcommand("info", "Report a PLOT3D or VTK structured grid's or a rectilinear volume's size, "
                                   "spacing and field ranges");
    info->add_option("grid", options.grid,
                     "PLOT3D grid (XYZ) file, a VTK structured grid (.vts, .vtk), or a volume file "
                     "(.vti .vtr .vtk .nrrd .nhdr .mhd .mha .viper)")
        ->required();
    info->add_option("solution", options.solution, "PLOT3D solution (Q) file, for derived fields");
    info->add_flag("--json", options.json, "Print one JSON document instead of a table");
    info->add_option("--field", options.fields, "A field to give the range of, e.g. density (repeatable)")
        ->allow_extra_args(false);
    info->add_option("--gamma", options.gas.gamma, "Ratio of specific heats (default 1.4)");
    info->add_option("--gas-constant", options.gas.gas_constant, "Gas constant R (default 1)");
    hexray::add_plot3d_layout_options(*info, options);
    info->add_option("--max-memory", options.max_memory,
                     "Refuse work estimated to need more memory: 512M, 2G or bytes (default: the memory available)");
}

// CLI11's own report takes two lines; ours is the one line every other
// mistake gets, pointing at the help of the subcommand that was being read.
void report_command_line_error(const CLI::App& app, const CLI::ParseError& e) {
    std::string help = "hexray --help";
    for (const CLI::App* sub : app.get_subcommands())
        if (sub->parsed()) help = "hexray " + sub->get_name() + " --help";
    std::string what = e.what();
    for (char& c : what)
        if (c == '\n') c = ' ';
    std::fprintf(stderr, "hexray: %s (see %s)\n", what.c_str(), help.c_str());
}

constexpr std::string_view kCommands[] = {"render", "generate", "info", "resample", "splat", "bench"};

// Whether to build subcommand `name`'s options. Building all six (CLI11's
// strings, callbacks and validators, a few hundred heap objects) costs a
// process ~0.5 ms of fresh pages at start-up, more than many a splat's
// reading; a command line whose first word is a subcommand needs only that
// one, and `hexray --version` none. Anything else (--help, a mistake) gets
// them all, so help and messages still name every command.
bool builds(std::string_view name, int argc, char** argv) {
    if (argc < 2) return true;
    const std::string_view first = argv[1];
    if (argc == 2 && first == "--version") return false;
    const bool is_command = std::find(std::begin(kCommands), std::end(kCommands), first) != std::end(kCommands);
    return !is_command || first == name;
}

// Whether leave() must exit normally: LeakSanitizer checks for leaks in the
// exit handlers that _Exit skips.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kExitsNormally = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kExitsNormally = true;
#else
constexpr bool kExitsNormally = false;
#endif
#else
constexpr bool kExitsNormally = false;
#endif

// Ends the process once a command has returned: its output files are
// complete by then (written through io/atomic_file.h's write_file_atomically,
// closed and renamed into place before the command returns), so only what
// stdio still buffers is left to go out. Flushed, then _Exit: no static
// destructors and no oneTBB teardown, which wakes and joins every worker
// thread (~1.5 ms of a 35 ms resample, more than its writing).
[[noreturn]] void leave(int status) {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);  // every C stream: stdout's --stats line above all
    if (kExitsNormally) std::exit(status);
    std::_Exit(status);
}

int run(int argc, char** argv) {
    CLI::App app{"hexray: renders curvilinear and rectilinear CFD volumes and triangle meshes together"};
    app.set_version_flag("--version", std::string("hexray ") + HEXRAY_VERSION);
    app.require_subcommand(1);
    hexray::RenderOptions render_options;
    if (builds("render", argc, argv)) add_render_command(app, render_options);
    hexray::GenerateOptions generate_options;
    if (builds("generate", argc, argv)) hexray::add_generate_command(app, generate_options);
    hexray::InfoOptions info_options;
    if (builds("info", argc, argv)) add_info_command(app, info_options);
    hexray::ResampleOptions resample_options;
    if (builds("resample", argc, argv)) hexray::add_resample_command(app, resample_options);
    hexray::SplatOptions splat_options;
    if (builds("splat", argc, argv)) hexray::add_splat_command(app, splat_options);
    hexray::BenchOptions bench_options;
    if (builds("bench", argc, argv)) hexray::add_bench_command(app, bench_options);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        report_command_line_error(app, e);
        return kExitInputError;
    }

    try {
        // The parsed one (got_subcommand would throw for one not built).
        const std::string chosen = app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name();
        if (chosen == "render") return hexray::run_render(render_options);
        if (chosen == "generate") return hexray::run_generate(generate_options, std::cout);
        if (chosen == "info") return hexray::run_info(info_options);
        if (chosen == "resample") return hexray::run_resample(resample_options);
        if (chosen == "splat") return hexray::run_splat(splat_options);
        if (chosen == "bench") return hexray::run_bench(bench_options);
    } catch (const hexray::InputError& e) {
        std::fprintf(stderr, "hexray: %s\n", e.what());
        return kExitInputError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hexray: internal error: %s\n", e.what());
        return kExitInternalError;
    }
    return kExitInternalError;
}

}  // namespace

int main(int argc, char** argv) { leave(run(argc, argv)); }
