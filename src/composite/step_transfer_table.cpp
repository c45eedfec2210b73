#include "composite/step_transfer_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hexray {
namespace {

// At least 8 entries between the two closest control points, so
// interpolating the table adds little to the transfer function's own table
// error; bounded so the table stays in cache.
constexpr double kEntriesPerResolution = 8.0;
constexpr std::size_t kMinEntries = 4096;
constexpr std::size_t kMaxEntries = 1u << 16;

}  // namespace

StepTransferTable::StepTransferTable(const TransferFunction& transfer, double step) : step_(step) {
    if (!(step > 0.0) || !std::isfinite(step)) throw std::invalid_argument("the step must be a positive length");
    const double lo = transfer.domain_min(), hi = transfer.domain_max();
    const double wanted = std::ceil(kEntriesPerResolution * (hi - lo) / transfer.value_resolution()) + 1.0;
    const std::size_t n = std::clamp(static_cast<std::size_t>(std::min(wanted, double(kMaxEntries))), kMinEntries, kMaxEntries);
    entries_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
        const glm::dvec3 c = transfer.color(v);
        entries_[i] = {static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z),
                       static_cast<float>(transfer.opacity_for_length(v, step))};
    }
    domain_min_ = static_cast<float>(lo);
    scale_ = static_cast<float>(static_cast<double>(n - 1) / (hi - lo));
    last_ = static_cast<float>(n - 1);
    last_pair_ = static_cast<int>(n - 2);
    next_shown_.resize(n);
    auto next = static_cast<std::uint32_t>(n);
    for (std::size_t i = n; i-- > 0;) {
        if (entries_[i].alpha > 0.0f) next = static_cast<std::uint32_t>(i);
        next_shown_[i] = next;
    }
}

// at() interpolates between the entries around each value: every entry
// touching [lo, hi] counts.
std::pair<std::size_t, std::size_t> StepTransferTable::entries_touching(float lo, float hi) const {
    const auto position = [&](float v) { return std::clamp((v - domain_min_) * scale_, 0.0f, last_); };
    const auto first = static_cast<std::size_t>(std::floor(position(lo)));
    const auto last = std::min(static_cast<std::size_t>(std::ceil(position(hi))), entries_.size() - 1);
    return {first, last};
}

float StepTransferTable::max_alpha(float lo, float hi) const {
    const auto [first, last] = entries_touching(lo, hi);
    float m = 0.0f;
    for (std::size_t i = first; i <= last; ++i) m = std::max(m, entries_[i].alpha);
    return m;
}

bool StepTransferTable::transparent(float lo, float hi) const {
    const auto [first, last] = entries_touching(lo, hi);
    return first > last || next_shown_[first] > last;
}

}  // namespace hexray
