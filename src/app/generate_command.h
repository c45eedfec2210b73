#pragma once
// `hexray generate`: writes one of hexray's own curvilinear grids
// (grid/curvilinear_generators.h) as a PLOT3D grid file and, for generators
// that carry a flow solution, a Q file.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "grid/rectilinear_grid.h"  // GridDims

namespace CLI {
class App;
}

namespace hexray {

struct GenerateOptions {
    std::string name;                               // a generator; empty with --list
    std::optional<std::filesystem::path> output;    // -o, the grid (XYZ) file
    std::optional<std::filesystem::path> solution;  // --solution, the Q file
    std::string dims;                               // "NI,NJ,NK"; empty: the generator's default
    std::string byte_order = "little";
    bool no_record_markers = false;
    bool float64 = false;
    bool ascii = false;
    bool list = false;
};

/// Registers the `generate` subcommand and its options on `app`.
void add_generate_command(CLI::App& app, GenerateOptions& options);

/// Parses "NI,NJ,NK" (three positive integers); InputError naming --dims otherwise.
GridDims parse_generate_dims(std::string_view text);

/// Lists the generators (--list) or writes the files; messages go to `out`.
/// User mistakes (an unknown name, bad dims, --solution for a generator
/// without one, an unwritable file) throw InputError before anything is
/// written where they can be found then. Returns the exit status otherwise.
int run_generate(const GenerateOptions& options, std::ostream& out);

}  // namespace hexray
