#include "resample/block_choice.h"

#include <string>

#include "core/error.h"

namespace hexray {

std::vector<CurvilinearBlock> choose_blocks(const std::vector<CurvilinearGrid>& grids,
                                            std::optional<std::size_t> only,
                                            const std::optional<NodeRanges>& carve) {
    if (only && *only >= grids.size())
        throw InputError("--block " + std::to_string(*only) + ": the grid has " + std::to_string(grids.size()) +
                         (grids.size() == 1 ? " block" : " blocks") + " (expected 0 to " +
                         std::to_string(grids.size() - 1) + ")");
    if (carve && !only && grids.size() > 1)
        throw InputError("--carve: the grid has " + std::to_string(grids.size()) +
                         " blocks and node ranges name one (expected --block N with --carve)");
    std::vector<CurvilinearBlock> blocks;
    for (std::size_t b = 0; b < grids.size(); ++b) {
        if (only && b != *only) continue;
        CurvilinearBlock block{&grids[b], std::nullopt};
        if (carve) block.carve = carve_cells(*carve, grids[b].dims());
        blocks.push_back(block);
    }
    return blocks;
}

GridDims own_dims(const std::vector<CurvilinearBlock>& blocks) {
    if (blocks.size() != 1)
        throw InputError("--scale: " + std::to_string(blocks.size()) +
                         " blocks take part and have no one node count to scale (expected --block N, or "
                         "--dims NXxNYxNZ)");
    const CurvilinearBlock& b = blocks.front();
    return b.carve ? carved_dims(*b.carve) : b.grid->dims();
}

}  // namespace hexray
