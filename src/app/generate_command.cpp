#include "app/generate_command.h"

#include <CLI/CLI.hpp>
#include <array>
#include <charconv>
#include <stdexcept>

#include "core/error.h"
#include "grid/curvilinear_generators.h"
#include "io/atomic_file.h"
#include "io/plot3d_writer.h"

namespace hexray {
namespace {

std::string dims_text(GridDims dims) {
    return std::to_string(dims.nx) + " x " + std::to_string(dims.ny) + " x " + std::to_string(dims.nz);
}

Plot3dWriteOptions write_options(const GenerateOptions& options) {
    Plot3dWriteOptions write;
    if (options.byte_order == "big")
        write.byte_order = ByteOrder::Big;
    else if (options.byte_order != "little")
        throw InputError("--byte-order '" + options.byte_order + "': expected little or big");
    write.record_markers = !options.no_record_markers;
    write.float64 = options.float64;
    write.ascii = options.ascii;
    return write;
}

// The generator's own std::invalid_argument (an unknown name, bad dims) is
// the user's mistake here.
const CurvilinearGeneratorInfo& find_generator_info(const std::string& name) {
    try {
        return curvilinear_generator(name);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("generate: ") + e.what());
    }
}

void check_request(const GenerateOptions& options, const CurvilinearGeneratorInfo& info) {
    if (!options.output) throw InputError("generate: no output file (expected -o FILE.xyz)");
    if (options.solution && !info.has_solution) {
        std::string with_solution;
        for (const auto& other : curvilinear_generators())
            if (other.has_solution)
                with_solution += (with_solution.empty() ? "" : ", ") + std::string(other.name);
        throw InputError("generate: --solution: \"" + options.name +
                         "\" carries no flow solution (generators with one: " + with_solution + ")");
    }
    if (options.solution &&
        std::filesystem::absolute(*options.solution) == std::filesystem::absolute(*options.output))
        throw InputError("generate: --solution names the grid file '" + options.output->string() +
                         "' (expected a separate Q file)");
}

GeneratedCurvilinear generate(const GenerateOptions& options) {
    CurvilinearRequest request{options.name, std::nullopt};
    if (!options.dims.empty()) request.dims = parse_generate_dims(options.dims);
    try {
        return make_curvilinear(request);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("generate: ") + e.what());
    }
}

}  // namespace

void add_generate_command(CLI::App& app, GenerateOptions& options) {
    CLI::App* generate =
        app.add_subcommand("generate", "Write one of hexray's own curvilinear grids as PLOT3D");
    generate->add_option("name", options.name, "Generator (see --list)");
    generate->add_option("-o,--output", options.output, "Grid (XYZ) file to write");
    generate->add_option("--solution", options.solution, "Q file to write (generators with a flow solution)");
    generate->add_option("--dims", options.dims, "Nodes NI,NJ,NK (default: the generator's own)");
    generate->add_option("--byte-order", options.byte_order, "little (default) or big")
        ->check(CLI::IsMember({"little", "big"}));
    generate->add_flag("--no-record-markers", options.no_record_markers, "No Fortran record markers");
    generate->add_flag("--float64", options.float64, "Write reals as float64 (default float32)");
    generate->add_flag("--ascii", options.ascii, "Write text instead of binary");
    generate->add_flag("--list", options.list, "Print the generator names and exit");
}

GridDims parse_generate_dims(std::string_view text) {
    std::array<std::size_t, 3> n{};
    const char* at = text.data();
    const char* const end = text.data() + text.size();
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const auto [next, error] = std::from_chars(at, end, n[axis]);
        const bool separator_ok = axis == 2 ? next == end : next != end && *next == ',';
        if (error != std::errc() || n[axis] == 0 || !separator_ok)
            throw InputError("--dims '" + std::string(text) + "': expected three positive integers NI,NJ,NK");
        at = next + 1;
    }
    return {n[0], n[1], n[2]};
}

int run_generate(const GenerateOptions& options, std::ostream& out) {
    if (options.list) {
        for (const auto& name : curvilinear_generator_names()) out << name << '\n';
        return 0;
    }
    if (options.name.empty()) throw InputError("generate: no generator named (expected NAME; see --list)");
    const CurvilinearGeneratorInfo& info = find_generator_info(options.name);
    check_request(options, info);
    const Plot3dWriteOptions write = write_options(options);

    // Both folders before either file, so a bad --solution leaves no grid behind.
    check_output_folder(*options.output);
    if (options.solution) check_output_folder(*options.solution);
    const GeneratedCurvilinear generated = generate(options);
    write_plot3d_grid(*options.output, std::span(&generated.grid, 1), write);
    out << "wrote " << options.output->string() << ": " << options.name << ", "
        << dims_text(generated.grid.dims()) << " nodes\n";
    if (options.solution) {
        write_plot3d_solution(*options.solution, std::span(&*generated.solution, 1), write);
        out << "wrote " << options.solution->string() << ": Q for " << options.name << '\n';
    }
    return 0;
}

}  // namespace hexray
