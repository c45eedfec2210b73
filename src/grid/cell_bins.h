#pragma once
// The point locator that cannot fail (R §5 leaves it open; its Figure 1 is
// why it is needed): every usable cell of a block filed by its bounding box
// into a uniform grid of bins over the block's bounds, about one bin per
// cell. A point's bin lists every cell that can hold it, in ascending cell
// order, so testing them in turn finds the lowest-numbered cell that does.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "grid/block_cells.h"

namespace hexray {

class CellBins {
public:
    explicit CellBins(const BlockCells& cells);

    /// The usable cells whose bounding box, widened by far more than the
    /// containment tolerance, reaches p's bin; ascending. Empty where p is
    /// outside the block's bounds.
    std::span<const std::uint32_t> candidates(const glm::dvec3& p) const;

    /// Whether some usable cell's widened box (BlockCells::box_holds, no
    /// reach) holds p: false for most points outside every cell, cheaply,
    /// from the boxes kept here in floats rounded outwards (so never false
    /// where box_holds is true).
    bool some_box_holds(const glm::dvec3& p) const;

    std::size_t bin_count() const { return start_.empty() ? 0 : start_.size() - 1; }
    /// Cell entries over all bins (a cell is filed in every bin its box meets).
    std::size_t entry_count() const { return cells_.size(); }

private:
    struct BinRange;
    void choose_bins(std::size_t cells);
    std::array<std::size_t, 3> bin_of(const glm::dvec3& p) const;
    BinRange bins_of(const std::array<float, 6>& box) const;
    std::size_t rebin(const BlockCells& cells, std::vector<BinRange>& ranges) const;
    void file_cells(const BlockCells& cells, const std::vector<BinRange>& ranges);

    glm::dvec3 lo_{0.0}, hi_{0.0}, bins_per_unit_{0.0};
    std::array<std::size_t, 3> n_{0, 0, 0};
    std::vector<std::size_t> start_;  // CSR: bin b's cells are cells_[start_[b] .. start_[b + 1])
    std::vector<std::uint32_t> cells_;
    /// By cell id: the widened box, lo then hi, in floats rounded outwards.
    std::vector<std::array<float, 6>> boxes_;
};
}  // namespace hexray
