// NRRD and MetaImage, attached or detached: an input that starts with "NRRD"
// is read as input.nhdr, anything else as input.mhd. Beside it lie data.raw
// (4 KiB of varied bytes) and data.raw.gz (the same, gzipped), so headers
// that name a detached data file have one to read.

#include <zlib.h>

#include "fuzz_common.h"
#include "io/volume_file.h"

namespace {

std::string patterned_bytes() {
    std::string bytes(4096, '\0');
    std::uint32_t x = 12345;
    for (char& c : bytes) {
        x = x * 1103515245u + 12345u;
        c = static_cast<char>(x >> 24);
    }
    return bytes;
}

std::string gzipped(const std::string& bytes) {
    z_stream z{};
    if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) std::abort();
    std::string out(compressBound(static_cast<uLong>(bytes.size())) + 64, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END) std::abort();
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const std::string raw = patterned_bytes();
    hexray::fuzz::write_file("data.raw", raw);
    hexray::fuzz::write_file("data.raw.gz", gzipped(raw));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hexray;
    const std::string_view text = fuzz::as_text(data, size);
    const auto path = fuzz::write_file(text.starts_with("NRRD") ? "input.nhdr" : "input.mhd", text);
    fuzz::expect_input_error_only([&] { read_volume(path); });
    return 0;
}
