// The `hexray` command: subcommands only parse their options and delegate.
// Exit status: 0 success, 2 a mistake in the input or the command line,
// 3 an internal error.

#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/generate_command.h"
#include "app/render_command.h"
#include "core/error.h"

namespace {

constexpr int kExitInputError = 2;
constexpr int kExitInternalError = 3;

void add_render_command(CLI::App& app, hexray::RenderOptions& options) {
    CLI::App* render = app.add_subcommand("render", "Render a scene file to an image");
    render->add_option("scene", options.scene, "Scene file (TOML)")->required();
    render->add_option("-o,--output", options.output,
                       "Output image (.png 8-bit, .tif 16-bit, .exr float); default out/<scene name>.png");
    render->add_option("--width", options.width, "Image width in pixels (overrides [image] width)")
        ->check(CLI::Range(1, 32768));
    render->add_option("--height", options.height, "Image height in pixels (overrides [image] height)")
        ->check(CLI::Range(1, 32768));
    render->add_option("--threads", options.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    render->add_flag("--stats", options.stats, "Print timings and counts as one JSON line on stdout");
    render->add_flag("-q,--quiet", options.quiet, "No progress bar and no messages");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"hexray: renders curvilinear and rectilinear CFD volumes and triangle meshes together"};
    app.set_version_flag("--version", std::string("hexray ") + HEXRAY_VERSION);
    app.require_subcommand(1);
    hexray::RenderOptions render_options;
    add_render_command(app, render_options);
    hexray::GenerateOptions generate_options;
    hexray::add_generate_command(app, generate_options);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitInputError;
    }

    try {
        if (app.got_subcommand("render")) return hexray::run_render(render_options);
        if (app.got_subcommand("generate")) return hexray::run_generate(generate_options, std::cout);
    } catch (const hexray::InputError& e) {
        std::fprintf(stderr, "hexray: %s\n", e.what());
        return kExitInputError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hexray: internal error: %s\n", e.what());
        return kExitInternalError;
    }
    return kExitInternalError;
}
