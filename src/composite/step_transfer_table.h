#pragma once
// The transfer function for samples a fixed step apart, tabulated once per
// step length: colour and the step-corrected opacity 1 − (1 − α)^(step/unit)
// (composite/transfer_function.h), in float, so a sample of a fixed-step ray
// marcher costs one table lookup instead of a pow (after VTK's fixed-point
// ray caster, which tabulates its scalar opacity per sample distance).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "composite/transfer_function.h"

namespace hexray {

class StepTransferTable {
public:
    struct Entry {  // laid out as Rgba's four lanes
        float r = 0.0f, g = 0.0f, b = 0.0f;
        float alpha = 0.0f;  // opacity of a sample standing for `step` of ray
    };

    /// Throws std::invalid_argument unless step > 0.
    StepTransferTable(const TransferFunction& transfer, double step);

    double step() const { return step_; }
    std::size_t size() const { return entries_.size(); }

    /// (r, g, b, alpha) in one SIMD register (GCC's and Clang's vector extension).
    using Rgba = float __attribute__((vector_size(16)));

    /// Colour and step-corrected opacity at `value`: linear between the table
    /// entries, constant beyond the domain.
    Entry at(float value) const {
        const Rgba v = at_rgba(value);
        return {v[0], v[1], v[2], v[3]};
    }
    /// at() as four lanes, each interpolated alike (the same values to the bit).
    Rgba at_rgba(float value) const {
        float p = (value - domain_min_) * scale_;
        // p > 0 ? min(p, last) : 0, as maxss then minss: written as selects
        // the compiler makes branches, which values either side of the
        // domain's low end mispredict. The same result for every p, NaN too.
#if defined(__SSE__)
        p = __builtin_ia32_minss(__builtin_ia32_maxss(Rgba{p, 0.0f, 0.0f, 0.0f}, Rgba{}),
                                 Rgba{last_, 0.0f, 0.0f, 0.0f})[0];
#else
        p = p > 0.0f ? p : 0.0f;
        p = p < last_ ? p : last_;
#endif
        // p lies in [0, last_], well inside int: a signed conversion needs
        // no test for values beyond int64's range, as one to size_t does.
        int i = static_cast<int>(p);
        i = i < last_pair_ ? i : last_pair_;
        const float f = p - static_cast<float>(i);
        Rgba a, b;
        std::memcpy(&a, &entries_[i], sizeof a);
        std::memcpy(&b, &entries_[i + 1], sizeof b);
        return a + f * (b - a);
    }

    /// The largest tabulated opacity at any value in [lo, hi]: zero means at()
    /// gives zero opacity for every value there (empty-space skipping).
    float max_alpha(float lo, float hi) const;
    /// max_alpha(lo, hi) ≤ 0 in constant time (classifying a volume's
    /// blocks once per step asks this of every block).
    bool transparent(float lo, float hi) const;

private:
    double step_;
    float domain_min_ = 0.0f, scale_ = 1.0f, last_ = 1.0f;
    int last_pair_ = 0;  // size() − 2: the last pair of entries at() interpolates between
    std::vector<Entry> entries_;
    std::vector<std::uint32_t> next_shown_;  // per entry: the first entry from it on with opacity, or size()
    // The entries at() interpolates between for values in [lo, hi].
    std::pair<std::size_t, std::size_t> entries_touching(float lo, float hi) const;
};

}  // namespace hexray
