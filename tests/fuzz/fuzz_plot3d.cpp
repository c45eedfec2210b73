// PLOT3D: the input is read as a grid (XYZ) file, a Q file and a function
// file, binary in any layout or ASCII, with the layout detected as hexray
// detects it for a user's file.

#include "fuzz_common.h"
#include "io/plot3d_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hexray;
    const auto path = fuzz::write_file("input.xyz", fuzz::as_text(data, size));
    fuzz::expect_input_error_only([&] { read_plot3d_grid(path); });
    fuzz::expect_input_error_only([&] { read_plot3d_solution(path, {}); });
    fuzz::expect_input_error_only([&] { read_plot3d_function(path, {}); });
    return 0;
}
