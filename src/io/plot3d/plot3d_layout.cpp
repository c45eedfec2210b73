#include "io/plot3d/plot3d_layout.h"

#include "io/plot3d/saturating.h"

namespace hexray::plot3d {

std::string_view kind_name(FileKind kind) {
    switch (kind) {
        case FileKind::Grid:
            return "grid";
        case FileKind::Solution:
            return "Q";
        case FileKind::Function:
            return "function";
    }
    return "PLOT3D";
}

std::size_t header_ints_per_block(FileKind kind) { return kind == FileKind::Function ? 4 : 3; }

std::vector<RecordShape> block_records(FileKind kind, const BlockHeader& block, bool iblank) {
    const std::uint64_t n = block.nodes;
    switch (kind) {
        case FileKind::Grid:
            return {{saturating_multiply(3, n), iblank ? n : 0}};
        case FileKind::Solution:
            return {{4, 0}, {saturating_multiply(5, n), 0}};
        case FileKind::Function:
            return {{saturating_multiply(block.variables, n), 0}};
    }
    return {};
}

std::string dims_text(const GridDims& dims) {
    return std::to_string(dims.nx) + "x" + std::to_string(dims.ny) + "x" + std::to_string(dims.nz);
}

std::string describe_layout(const Plot3dFormat& format, FileKind kind) {
    std::string text;
    if (format.ascii) {
        text = "ASCII";
    } else {
        text = format.byte_order == ByteOrder::Big ? "big-endian" : "little-endian";
        text += format.record_markers ? ", record markers" : ", no record markers";
    }
    text += format.multi_block ? ", multi-block" : ", single block";
    if (!format.ascii) text += format.precision == Plot3dPrecision::float64 ? ", float64" : ", float32";
    if (kind == FileKind::Grid) text += format.iblank ? ", iblank" : ", no iblank";
    return text;
}

}  // namespace hexray::plot3d
