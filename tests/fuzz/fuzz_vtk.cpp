// VTK, legacy and XML: the input is read as a rectilinear volume
// (STRUCTURED_POINTS, RECTILINEAR_GRID, ImageData, RectilinearGrid) and as a
// structured grid (STRUCTURED_GRID, StructuredGrid). The file is named .vtk
// when it starts like a legacy file and .vti otherwise.

#include "fuzz_common.h"
#include "io/structured_grid_file.h"
#include "io/volume_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hexray;
    const std::string_view text = fuzz::as_text(data, size);
    const bool legacy = text.starts_with("#");
    const auto path = fuzz::write_file(legacy ? "input.vtk" : "input.vti", text);
    fuzz::expect_input_error_only([&] { read_volume(path); });
    fuzz::expect_input_error_only([&] { read_structured_grid(path); });
    return 0;
}
