#include "composite/preintegration_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "composite/segment_integral.h"

namespace hexray {
namespace {

PreintegrationTable::Range tabulated(const TransferFunction& transfer, PreintegrationTable::Range values) {
    PreintegrationTable::Range r{transfer.domain_min(), transfer.domain_max()};
    if (values.lo < values.hi && std::isfinite(values.lo) && std::isfinite(values.hi))
        r = {std::min(r.lo, values.lo), std::max(r.hi, values.hi)};
    if (!(r.hi > r.lo)) r.hi = r.lo + 1.0;  // one control value
    return r;
}

std::size_t wanted_entries(const TransferFunction& transfer, PreintegrationTable::Range values) {
    const PreintegrationTable::Range r = tabulated(transfer, values);
    const double wanted =
        std::ceil(PreintegrationTable::kEntriesPerResolution * (r.hi - r.lo) / transfer.value_resolution()) + 1.0;
    return std::clamp(static_cast<std::size_t>(std::min(wanted, double(PreintegrationTable::kMaxEntries))),
                      PreintegrationTable::kMinEntries, PreintegrationTable::kMaxEntries);
}

}  // namespace

PreintegrationTable::PreintegrationTable(const TransferFunction& transfer, double length, Range values,
                                         const ForEachRow& for_each_row)
    : PreintegrationTable(transfer, length, wanted_entries(transfer, values), values, for_each_row) {}

PreintegrationTable::PreintegrationTable(const TransferFunction& transfer, double length, std::size_t entries_per_axis,
                                         Range values, const ForEachRow& for_each_row)
    : length_(length), n_(entries_per_axis) {
    if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("the length must be positive");
    if (n_ < 2) throw std::invalid_argument("a pre-integration table needs two entries per axis");
    const Range r = tabulated(transfer, values);
    const auto value = [&](std::size_t i) { return r.lo + (r.hi - r.lo) * static_cast<double>(i) / static_cast<double>(n_ - 1); };
    entries_.resize(n_ * n_);
    const auto build_row = [&](std::size_t i) {  // front value i, every back value
        for (std::size_t k = 0; k < n_; ++k) {
            const SegmentColor s = integrate_segment(transfer, value(i), value(k), length);
            entries_[i * n_ + k] = {static_cast<float>(s.premultiplied.x), static_cast<float>(s.premultiplied.y),
                                    static_cast<float>(s.premultiplied.z), static_cast<float>(s.alpha)};
        }
    };
    if (for_each_row) for_each_row(n_, build_row);
    else for (std::size_t i = 0; i < n_; ++i) build_row(i);
    domain_min_ = static_cast<float>(r.lo);
    scale_ = static_cast<float>(static_cast<double>(n_ - 1) / (r.hi - r.lo));
    last_ = static_cast<float>(n_ - 1);
}

}  // namespace hexray
