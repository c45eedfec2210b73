#pragma once
// The pre-integrated segment (composite/segment_integral.h) for segments of
// one fixed length, tabulated once per length over the values at the
// segment's two ends (Engel, Kraus and Ertl 2001's pre-integration table;
// VTK's vtkUnstructuredGridPreIntegration): a fixed-step ray marcher then
// pays one bilinear lookup per segment instead of an integral. Every entry
// is integrate_segment's own value, so the table and the generic
// pre-integration agree at its nodes; between them it is bilinear.
//
// Entries hold the unlit premultiplied colour and the opacity; lighting that
// is affine in the albedo (AffineLight, one normal per segment) is applied
// after the lookup, exactly: ∫(c·s + o)τT = C·s + o·α.

#include <cstddef>
#include <cstring>
#include <functional>
#include <vector>

#include "composite/transfer_function.h"

namespace hexray {

/// Values a pre-integration table holds beyond the transfer function's
/// domain: the domain is widened to hold [lo, hi] (the field's range), so a
/// segment that leaves the domain keeps its true share of the constant there.
struct PreintegrationRange {
    double lo = 0.0, hi = 0.0;  // empty (lo ≥ hi): the domain alone
};

class PreintegrationTable {
public:
    struct Entry {  // four floats, read as one SIMD register
        float r = 0.0f, g = 0.0f, b = 0.0f;  // premultiplied, unlit
        float alpha = 0.0f;
    };

    using Range = PreintegrationRange;
    /// Runs build_row(r) for every r in [0, rows), in any order or at once
    /// (rows are independent): a caller with threads passes its parallel for;
    /// empty: one row after another.
    using ForEachRow = std::function<void(std::size_t rows, const std::function<void(std::size_t)>& build_row)>;

    /// Throws std::invalid_argument unless length > 0 and entries_per_axis ≥ 2.
    PreintegrationTable(const TransferFunction& transfer, double length, std::size_t entries_per_axis,
                        Range values = {}, const ForEachRow& for_each_row = {});
    /// The size the transfer function asks for: kEntriesPerResolution nodes
    /// between its two closest control points, within [kMinEntries, kMaxEntries].
    PreintegrationTable(const TransferFunction& transfer, double length, Range values = {},
                        const ForEachRow& for_each_row = {});

    static constexpr double kEntriesPerResolution = 12.0;
    static constexpr std::size_t kMinEntries = 64;
    static constexpr std::size_t kMaxEntries = 384;  // 2.4 MB: stays in a core's L2 on most machines

    double length() const { return length_; }
    std::size_t entries_per_axis() const { return n_; }

    /// The segment from value `front` to value `back`: bilinear between the
    /// table's nodes, values clamped onto the tabulated range.
    Entry at(float front, float back) const {
        const float pf = position(front), pb = position(back);
        const std::size_t i = cell(pf), k = cell(pb);
        const float fi = pf - static_cast<float>(i), fk = pb - static_cast<float>(k);
        const Entry* e = entries_.data() + i * n_ + k;  // row: front, column: back
        // The four channels at once, each lane mixed as the others.
        using Rgba = float __attribute__((vector_size(16)));
        Rgba a, b, c, d;
        std::memcpy(&a, &e[0], sizeof a);
        std::memcpy(&b, &e[1], sizeof b);
        std::memcpy(&c, &e[n_], sizeof c);
        std::memcpy(&d, &e[n_ + 1], sizeof d);
        const Rgba lo = a + fk * (b - a), hi = c + fk * (d - c);
        const Rgba m = lo + fi * (hi - lo);
        return {m[0], m[1], m[2], m[3]};
    }

private:
    float position(float v) const {
        const float p = (v - domain_min_) * scale_;
        return p > 0.0f ? (p < last_ ? p : last_) : 0.0f;
    }
    std::size_t cell(float p) const {
        const auto i = static_cast<std::size_t>(p);
        return i < n_ - 1 ? i : n_ - 2;
    }

    double length_;
    std::size_t n_;
    float domain_min_ = 0.0f, scale_ = 1.0f, last_ = 1.0f;
    std::vector<Entry> entries_;
};

}  // namespace hexray
