#pragma once
// The PLOT3D layout overrides every command that reads PLOT3D files takes
// (--byte-order, --record-markers, --precision, --iblank, --multi-block), as
// typed, and their checking into the reader's Plot3dOverrides.

#include <optional>
#include <string>

#include "io/plot3d_file.h"

namespace CLI {
class App;
}

namespace hexray {

struct Plot3dLayoutOptions {
    std::optional<std::string> byte_order;      // little | big
    std::optional<std::string> record_markers;  // yes | no
    std::optional<std::string> precision;       // float32 | float64
    std::optional<std::string> iblank;          // yes | no
    std::optional<std::string> multi_block;     // yes | no
};

/// Registers the five options on `command`.
void add_plot3d_layout_options(CLI::App& command, Plot3dLayoutOptions& options);

/// The overrides the options name. A value outside its list is an InputError.
Plot3dOverrides plot3d_overrides(const Plot3dLayoutOptions& options);

}  // namespace hexray
