#pragma once
// Which blocks of a multi-block grid a resample draws on, carved how. All
// blocks go into one output by default; where they overlap, the first block
// in file order that holds a point answers (CurvilinearSampler's rule).

#include <optional>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/curvilinear_sampler.h"
#include "resample/carving.h"

namespace hexray {

/// The blocks of `grids` (which must outlive the result) that take part:
/// every one, or only block `only` (0-based, as the scene key `block`),
/// carved by `carve` when given. Carving names node indices of one block, so
/// it needs a single block: the file's only one or `only`. Throws InputError
/// for a block index out of range or a carve of several blocks.
std::vector<CurvilinearBlock> choose_blocks(const std::vector<CurvilinearGrid>& grids,
                                            std::optional<std::size_t> only,
                                            const std::optional<NodeRanges>& carve);

/// The node counts --scale multiplies: the one block's, carved. Throws
/// InputError for several blocks (their dims have no one product).
GridDims own_dims(const std::vector<CurvilinearBlock>& blocks);

}  // namespace hexray
