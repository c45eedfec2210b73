#include "app/grid_output_options.h"

#include <CLI/CLI.hpp>

#include "core/file_extension.h"

namespace hexray {

void add_grid_output_options(CLI::App& command, GridOutputOptions& o) {
    command.add_option("-o,--output", o.output, "Output volume: .vti (default), .vtr, .vtk, .nrrd, .nhdr or .viper")
        ->required();
    command.add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
    command.add_option("--gamma", o.gas.gamma, "Ratio of specific heats (default 1.4)");
    command.add_option("--gas-constant", o.gas.gas_constant, "Gas constant R (default 1)");
    command.add_flag("--stats", o.stats, "Print timings and counts as one JSON line on stdout");
    command.add_flag("-q,--quiet", o.quiet, "No progress bar and no messages");
}

VolumeWriteOptions grid_write_options(const std::filesystem::path& output) {
    VolumeWriteOptions write;
    write.always_write_mask = true;
    if (streams_planes(output)) write.encoding = VolumeEncoding::Appended;
    return write;
}

bool streams_planes(const std::filesystem::path& output) {
    const std::string ext = lower_extension(output);
    return ext == ".vti" || ext == ".vtr";
}

}  // namespace hexray
