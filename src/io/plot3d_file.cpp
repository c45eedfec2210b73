#include "io/plot3d_file.h"

#include <memory>
#include <string>

#include "io/mapped_file.h"
#include "io/plot3d/ascii_reader.h"
#include "io/plot3d/binary_reader.h"
#include "io/plot3d/block_assembly.h"
#include "io/plot3d/block_headers.h"
#include "io/plot3d/layout_detection.h"

namespace hexray {

namespace {

using plot3d::BlockHeader;
using plot3d::FileKind;

std::unique_ptr<plot3d::ValueReader> make_reader(std::string_view bytes, const Plot3dFormat& format,
                                                 const std::filesystem::path& path) {
    if (format.ascii) return std::make_unique<plot3d::AsciiReader>(bytes, path);
    return std::make_unique<plot3d::BinaryReader>(bytes, format, path);
}

void check_against_grid(const std::vector<BlockHeader>& headers, std::span<const GridDims> grid_dims,
                        const std::filesystem::path& path, FileKind kind) {
    if (grid_dims.empty()) return;
    const std::string what = std::string(plot3d::kind_name(kind)) + " file";
    if (headers.size() != grid_dims.size()) {
        throw InputError(SourceLocation(path),
                         "the " + what + " has " + std::to_string(headers.size()) +
                             " blocks but the grid has " + std::to_string(grid_dims.size()),
                         "as many blocks as the grid file");
    }
    for (std::size_t b = 0; b < headers.size(); ++b) {
        if (headers[b].dims != grid_dims[b]) {
            throw InputError(SourceLocation(path),
                             "block " + std::to_string(b) + " of the " + what + " is " +
                                 plot3d::dims_text(headers[b].dims) + " but the grid's block " +
                                 std::to_string(b) + " is " + plot3d::dims_text(grid_dims[b]),
                             "the grid file's dimensions");
        }
    }
}

// Detects the layout, then reads every block with `read_block`; the file's
// bytes stay mapped only while this runs.
template <typename Block, typename ReadBlock>
std::pair<Plot3dFormat, std::vector<Block>> read_blocks(const std::filesystem::path& path, FileKind kind,
                                                        const Plot3dOverrides& overrides,
                                                        std::span<const GridDims> grid_dims,
                                                        ReadBlock read_block) {
    const MappedFile file(path);
    const std::string_view bytes = file.bytes();
    const Plot3dFormat format = plot3d::detect_layout(bytes, path, kind, overrides);
    const auto reader = make_reader(bytes, format, path);
    const std::vector<BlockHeader> headers = plot3d::read_block_headers(*reader, kind, format.multi_block);
    check_against_grid(headers, grid_dims, path, kind);
    std::vector<Block> blocks;
    blocks.reserve(headers.size());
    for (const BlockHeader& header : headers) blocks.push_back(read_block(*reader, header, format));
    return {format, std::move(blocks)};
}

}  // namespace

Plot3dGridFile read_plot3d_grid(const std::filesystem::path& path, const Plot3dOverrides& overrides) {
    auto [format, blocks] = read_blocks<CurvilinearGrid>(
        path, FileKind::Grid, overrides, {}, [](auto& in, const BlockHeader& header, const Plot3dFormat& f) {
            return plot3d::read_grid_block(in, header, f.iblank);
        });
    return {format, std::move(blocks)};
}

Plot3dSolutionFile read_plot3d_solution(const std::filesystem::path& path,
                                        std::span<const GridDims> grid_dims,
                                        const Plot3dOverrides& overrides) {
    auto [format, blocks] =
        read_blocks<FlowSolution>(path, FileKind::Solution, overrides, grid_dims,
                                  [](auto& in, const BlockHeader& header, const Plot3dFormat&) {
                                      return plot3d::read_solution_block(in, header);
                                  });
    return {format, std::move(blocks)};
}

Plot3dFunctionFile read_plot3d_function(const std::filesystem::path& path,
                                        std::span<const GridDims> grid_dims,
                                        const Plot3dOverrides& overrides) {
    auto [format, blocks] = read_blocks<std::vector<std::vector<float>>>(
        path, FileKind::Function, overrides, grid_dims,
        [](auto& in, const BlockHeader& header, const Plot3dFormat&) {
            return plot3d::read_function_block(in, header);
        });
    return {format, std::move(blocks)};
}

}  // namespace hexray
