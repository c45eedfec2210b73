#pragma once
// The options every command that writes a rectangular grid from curvilinear
// or scattered data takes (`resample`, `splat`): the output file, worker
// threads, the gas constants for derived fields, --stats and --quiet.

#include <filesystem>
#include <optional>

#include "grid/derived_fields.h"

namespace CLI {
class App;
}

namespace hexray {

struct GridOutputOptions {
    std::filesystem::path output;
    std::optional<int> threads;
    GasConstants gas;
    bool stats = false;
    bool quiet = false;
};

/// Registers -o/--output (required), --threads, --gamma, --gas-constant,
/// --stats and -q/--quiet on `command`.
void add_grid_output_options(CLI::App& command, GridOutputOptions& options);

}  // namespace hexray
