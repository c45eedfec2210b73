#include "io/plot3d/block_headers.h"

#include <string>

#include "io/plot3d/saturating.h"

namespace hexray::plot3d {

namespace {

std::uint64_t read_block_count(ValueReader& in) {
    in.open_record({0, 1});
    const SourceLocation where = in.here();
    const std::int32_t count = in.read_ints(1)[0];
    in.close_record();
    if (count < 1) {
        throw InputError(where, "block count " + std::to_string(count), "a block count >= 1");
    }
    return std::uint64_t(count);
}

BlockHeader to_block_header(const std::int32_t* values, std::size_t per_block, std::uint64_t block,
                            const SourceLocation& where) {
    static constexpr const char* kNames[] = {"ni", "nj", "nk", "nvars"};
    for (std::size_t v = 0; v < per_block; ++v) {
        if (values[v] < 1) {
            throw InputError(where,
                             "block " + std::to_string(block) + " has " + kNames[v] + " = " +
                                 std::to_string(values[v]),
                             std::string(kNames[v]) + " >= 1");
        }
    }
    BlockHeader header;
    header.dims = {std::size_t(values[0]), std::size_t(values[1]), std::size_t(values[2])};
    // Each factor is below 2^31, so the product of three fits in 64 bits only
    // with care: saturate rather than wrap.
    header.nodes = saturating_multiply(saturating_multiply(header.dims.nx, header.dims.ny), header.dims.nz);
    header.variables = per_block == 4 ? std::uint64_t(values[3]) : 0;
    return header;
}

}  // namespace

std::vector<BlockHeader> read_block_headers(ValueReader& in, FileKind kind, bool multi_block) {
    const std::uint64_t blocks = multi_block ? read_block_count(in) : 1;
    const std::size_t per_block = header_ints_per_block(kind);
    const RecordShape dims_record{0, saturating_multiply(blocks, per_block)};
    if (!in.can_hold(dims_record) && !multi_block) {
        throw InputError(in.here(), "the file is too short for its header",
                         std::to_string(per_block) + " integers of dimensions");
    }
    if (!in.can_hold(dims_record)) {
        throw InputError(in.here(),
                         "the header claims " + std::to_string(blocks) + " blocks, more than the file holds",
                         std::to_string(per_block) + " integers per block after the block count");
    }
    in.open_record(dims_record);
    const SourceLocation where = in.here();
    const std::vector<std::int32_t> values = in.read_ints(dims_record.ints);
    in.close_record();
    std::vector<BlockHeader> headers;
    headers.reserve(std::size_t(blocks));
    for (std::uint64_t b = 0; b < blocks; ++b) {
        headers.push_back(to_block_header(values.data() + b * per_block, per_block, b, where));
    }
    return headers;
}

}  // namespace hexray::plot3d
