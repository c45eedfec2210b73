#include "app/plot3d_layout_options.h"

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace hexray {
namespace {

std::optional<bool> yes_no(const std::optional<std::string>& value, const char* option) {
    if (!value) return std::nullopt;
    if (*value == "yes") return true;
    if (*value == "no") return false;
    throw InputError(std::string(option) + ": '" + *value + "' is not an answer (expected yes or no)");
}

}  // namespace

void add_plot3d_layout_options(CLI::App& command, Plot3dLayoutOptions& options) {
    command.add_option("--byte-order", options.byte_order, "PLOT3D layout override: little or big");
    command.add_option("--record-markers", options.record_markers, "PLOT3D layout override: yes or no");
    command.add_option("--precision", options.precision, "PLOT3D layout override: float32 or float64");
    command.add_option("--iblank", options.iblank, "PLOT3D layout override: yes or no");
    command.add_option("--multi-block", options.multi_block, "PLOT3D layout override: yes or no");
}

Plot3dOverrides plot3d_overrides(const Plot3dLayoutOptions& o) {
    Plot3dOverrides overrides;
    if (o.byte_order) {
        if (*o.byte_order != "little" && *o.byte_order != "big")
            throw InputError("--byte-order: '" + *o.byte_order +
                             "' is not a byte order (expected little or big)");
        overrides.byte_order = *o.byte_order == "big" ? ByteOrder::Big : ByteOrder::Little;
    }
    if (o.precision) {
        if (*o.precision != "float32" && *o.precision != "float64")
            throw InputError("--precision: '" + *o.precision +
                             "' is not a precision (expected float32 or float64)");
        overrides.precision = *o.precision == "float64" ? Plot3dPrecision::float64 : Plot3dPrecision::float32;
    }
    overrides.record_markers = yes_no(o.record_markers, "--record-markers");
    overrides.iblank = yes_no(o.iblank, "--iblank");
    overrides.multi_block = yes_no(o.multi_block, "--multi-block");
    return overrides;
}

}  // namespace hexray
