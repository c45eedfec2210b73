// OBJ and PLY through assimp: an input that starts with "ply" is read as
// input.ply, anything else as input.obj.

#include "fuzz_common.h"
#include "io/mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hexray;
    const std::string_view text = fuzz::as_text(data, size);
    const auto path = fuzz::write_file(text.starts_with("ply") ? "input.ply" : "input.obj", text);
    fuzz::expect_input_error_only([&] { read_mesh(path); });
    return 0;
}
