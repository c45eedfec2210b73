#include "scanline/scanline_list.h"

#include <algorithm>

namespace hexray {

ScanlineList::ScanlineList(std::vector<ScreenFootprint> footprints, int height)
    : footprints_(std::move(footprints)), row_begin_(static_cast<std::size_t>(height) + 1, 0) {
    // Counting sort by first row: element order within a row stays the input order.
    for (const ScreenFootprint& f : footprints_)
        if (!f.empty()) ++row_begin_[static_cast<std::size_t>(f.row_min) + 1];
    for (std::size_t r = 1; r < row_begin_.size(); ++r) row_begin_[r] += row_begin_[r - 1];
    elements_.resize(row_begin_.back());
    std::vector<std::uint32_t> next(row_begin_.begin(), row_begin_.end() - 1);
    for (std::size_t e = 0; e < footprints_.size(); ++e)
        if (!footprints_[e].empty())
            elements_[next[static_cast<std::size_t>(footprints_[e].row_min)]++] = static_cast<ElementId>(e);
}

std::span<const ElementId> ScanlineList::starting_at(int row) const {
    if (row < 0 || static_cast<std::size_t>(row) + 1 >= row_begin_.size()) return {};
    const auto r = static_cast<std::size_t>(row);
    return std::span<const ElementId>(elements_).subspan(row_begin_[r], row_begin_[r + 1] - row_begin_[r]);
}

void ActiveList::start(const ScanlineList& list, int row) {
    active_.clear();
    row_ = row;
    for (int r = 0; r <= row; ++r)
        for (ElementId e : list.starting_at(r))
            if (list.footprint(e).row_max >= row) active_.push_back(e);
}

void ActiveList::advance(const ScanlineList& list) {
    ++row_;
    std::erase_if(active_, [&](ElementId e) { return list.footprint(e).row_max < row_; });
    const auto starting = list.starting_at(row_);
    active_.insert(active_.end(), starting.begin(), starting.end());
}

void PixelCandidates::build(const ActiveList& active, const ScanlineList& list, int width) {
    column_begin_.assign(static_cast<std::size_t>(width) + 1, 0);
    for (ElementId e : active.elements()) {
        const ScreenFootprint& f = list.footprint(e);
        for (int c = f.column_min; c <= f.column_max; ++c) ++column_begin_[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 1; c < column_begin_.size(); ++c) column_begin_[c] += column_begin_[c - 1];
    elements_.resize(column_begin_.back());
    std::vector<std::uint32_t> next(column_begin_.begin(), column_begin_.end() - 1);
    for (ElementId e : active.elements()) {
        const ScreenFootprint& f = list.footprint(e);
        for (int c = f.column_min; c <= f.column_max; ++c) elements_[next[static_cast<std::size_t>(c)]++] = e;
    }
}

std::span<const ElementId> PixelCandidates::at(int column) const {
    const auto c = static_cast<std::size_t>(column);
    if (column < 0 || c + 1 >= column_begin_.size()) return {};
    return std::span<const ElementId>(elements_).subspan(column_begin_[c], column_begin_[c + 1] - column_begin_[c]);
}

}  // namespace hexray
