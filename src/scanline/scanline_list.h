#pragma once
// R §3.3's scanline list and active list, for the elements of one renderable.
//
// The scanline list files every element under the first scanline its
// footprint touches. Walking the scanlines downwards, the active list gains
// the elements filed under the new scanline and drops those whose footprint
// ended above it. PixelCandidates then sorts the active elements of one
// scanline by column, so a ray tests only elements whose footprint covers its
// pixel.

#include <cstdint>
#include <span>
#include <vector>

#include "primitives/intersection_list.h"  // ElementId
#include "primitives/screen_footprint.h"

namespace hexray {

class ScanlineList {
public:
    ScanlineList() = default;
    ScanlineList(std::vector<ScreenFootprint> footprints, int height);

    std::span<const ElementId> starting_at(int row) const;
    const ScreenFootprint& footprint(ElementId e) const { return footprints_[e]; }
    std::size_t element_count() const { return footprints_.size(); }

private:
    std::vector<ScreenFootprint> footprints_;
    std::vector<std::uint32_t> row_begin_;  // CSR offsets into elements_, height + 1
    std::vector<ElementId> elements_;
};

class ActiveList {
public:
    /// The active list of `row`, built from scratch (a band's first scanline).
    void start(const ScanlineList& list, int row);
    /// Moves on to the next scanline.
    void advance(const ScanlineList& list);

    std::span<const ElementId> elements() const { return active_; }
    int row() const { return row_; }

private:
    std::vector<ElementId> active_;
    int row_ = 0;
};

class PixelCandidates {
public:
    void build(const ActiveList& active, const ScanlineList& list, int width);
    std::span<const ElementId> at(int column) const;

private:
    std::vector<std::uint32_t> column_begin_;  // width + 1
    std::vector<ElementId> elements_;
};

}  // namespace hexray
