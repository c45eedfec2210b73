#include "composite/segment_integral.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hexray {
namespace {

// Gauss–Legendre nodes and weights on [-1, 1], 8 points: exact for
// polynomials of degree 15; T(s) over a part of optical depth ≤ 1 is close
// enough to one that the rule's error is below 1e-12.
constexpr double kNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066515731737, 0.3626837833783620,
                                0.3626837833783620, 0.3137066515731737, 0.2223810344533745, 0.1012285362903763};
constexpr int kMaxParts = 256;
// Past this optical depth the rest of the piece adds below 1e-17 to ∫T.
constexpr double kNegligibleDepth = 40.0;

// The optical depth from the piece's front to s: ∫₀ˢ −ln(1 − α(x)) dx / unit,
// for 1 − α(x) = u0 + du·x: (g(u0 + du·s) − g(u0)) / (−du·unit) with
// g(u) = u ln u − u, a logarithm per point. Where u moves by at most
// kSeriesChange of u0 across the piece (every thin piece of a fine grid),
// the same depth is s·(−ln u0 − ψ(x)) / unit with x = du·s / u0 and
// ψ(x) = Σₙ₌₁ (−1)ⁿ⁺¹ xⁿ / (n(n + 1)) (the mean of −ln u over [0, s], from
// (1 + x) ln(1 + x) − x's series): one logarithm for the piece, and no
// difference of two nearly equal g's. Ten terms: the rest is below
// |x|¹¹/132 ≤ 3e-16, under 1e-14 of the depth (the mean extinction is at
// least about |x|/2 where u0 is near 1, at least −ln u0 elsewhere).
class OpticalDepth {
public:
    OpticalDepth(double u0, double u1, double length, double unit) : u0_(u0) {
        // Nearly constant: −ln of the mean, exact to O((Δu/u)²) ≈ 1e-14.
        constant_ = std::abs(u1 - u0) <= 1e-7 * std::max(u0, u1);
        du_ = (u1 - u0) / length;
        series_ = !constant_ && std::abs(u1 - u0) <= kSeriesChange * u0;
        if (constant_) {
            scale_ = -std::log(0.5 * (u0 + u1)) / unit;
        } else if (series_) {
            minus_log_u0_ = -std::log(u0);
            x_per_s_ = du_ / u0;
            scale_ = 1.0 / unit;
        } else {
            g0_ = g(u0);
            // One division here, none per point: depth is asked at every node.
            scale_ = -1.0 / (du_ * unit);
        }
    }
    double operator()(double s) const {
        if (constant_) return scale_ * s;
        if (series_) return s * (minus_log_u0_ - mean_log_excess(x_per_s_ * s)) * scale_;
        return (g(u0_ + du_ * s) - g0_) * scale_;
    }

private:
    static constexpr double kSeriesChange = 1.0 / 16.0;
    static double g(double u) { return u > 0.0 ? u * std::log(u) - u : 0.0; }  // ∫ ln u du
    // ψ(x) = (1/x)∫₀ˣ ln(1 + y) dy, in Estrin's order (a short dependency chain).
    static double mean_log_excess(double x) {
        constexpr double c[10] = {1.0 / 2,  -1.0 / 6,  1.0 / 12, -1.0 / 20, 1.0 / 30,
                                  -1.0 / 42, 1.0 / 56, -1.0 / 72, 1.0 / 90, -1.0 / 110};
        const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
        const double p = ((c[0] + c[1] * x) + x2 * (c[2] + c[3] * x)) +
                         x4 * ((c[4] + c[5] * x) + x2 * (c[6] + c[7] * x)) + x8 * (c[8] + c[9] * x);
        return x * p;
    }
    double u0_, du_ = 0.0, g0_ = 0.0, scale_ = 0.0, minus_log_u0_ = 0.0, x_per_s_ = 0.0;
    bool constant_ = false, series_ = false;
};

// The 4-point rule, for thin pieces: over optical depth d its error is of
// order d⁸/8! (below 1e-12 for d ≤ 1/4).
constexpr double kNodes4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kWeights4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
constexpr double kThinDepth = 0.25;

// The 2-point rule, for the thinnest pieces whose extinction also changes
// little: the thin cells of a fine grid. Its error grows with the depth and the
// extinction's change across the piece; within the bounds below it stays
// under 3e-7 of the colour (measured against a quadrature-free reference,
// tests/composite/test_segment_integral.cpp), inside this file's 1e-6, for
// half the 4-point rule's logarithms and exponentials at the nodes.
constexpr double kNodes2[2] = {-0.5773502691896258, 0.5773502691896258};
constexpr double kThinnestDepth = 1.0 / 32.0;
constexpr double kThinnestChange = 1.0 / 16.0;  // of the extinction, across the piece

// ∫₀ᴸ T(s) ds, T = exp(−depth); `gentle`: the extinction changes by at
// most kThinnestChange of itself across the piece.
double integral_of_transmittance(const OpticalDepth& depth, double length, double total_depth, bool gentle) {
    if (gentle && total_depth <= kThinnestDepth)
        return 0.5 * length *
               (std::exp(-depth(0.5 * length * (kNodes2[0] + 1.0))) + std::exp(-depth(0.5 * length * (kNodes2[1] + 1.0))));
    if (total_depth <= kThinDepth) {
        double sum = 0.0;
        for (int q = 0; q < 4; ++q) sum += kWeights4[q] * std::exp(-depth(0.5 * length * (kNodes4[q] + 1.0)));
        return 0.5 * length * sum;
    }
    const int parts = std::clamp(static_cast<int>(std::ceil(total_depth)), 1, kMaxParts);
    const double h = length / parts;
    double sum = 0.0;
    for (int p = 0; p < parts; ++p) {
        const double a = p * h;
        if (depth(a) > kNegligibleDepth) break;
        double part = 0.0;
        for (int q = 0; q < 8; ++q) part += kWeights[q] * std::exp(-depth(a + 0.5 * h * (kNodes[q] + 1.0)));
        sum += 0.5 * h * part;
    }
    return sum;
}

}  // namespace

SegmentColor integrate_piece(const LinearPiece& piece, double opacity_unit) {
    const double length = piece.length;
    if (!(length > 0.0)) return {};
    const double a0 = std::clamp(piece.alpha0, 0.0, 1.0), a1 = std::clamp(piece.alpha1, 0.0, 1.0);
    if (a0 <= 0.0 && a1 <= 0.0) return {};
    const OpticalDepth depth(std::max(1.0 - a0, kMinUnitTransmittance), std::max(1.0 - a1, kMinUnitTransmittance),
                             length, opacity_unit);
    const double total = depth(length);
    const double t_end = std::exp(-total);
    SegmentColor out;
    out.alpha = 1.0 - t_end;
    if (piece.color0 == piece.color1) {
        out.premultiplied = piece.color0 * out.alpha;
        return out;
    }
    // −ln u ≥ 1 − u, so the extinction changes across the piece by at most
    // |Δα| / (min(α) · min(1 − α)) of itself: no logarithm needed to tell.
    const bool gentle = std::abs(a1 - a0) <= kThinnestChange * std::min(a0, a1) * std::min(1.0 - a0, 1.0 - a1);
    const double t_integral = a0 == a1 && total > 0.0 ? (1.0 - t_end) * length / total
                                                      : integral_of_transmittance(depth, length, total, gentle);
    out.premultiplied = piece.color0 - piece.color1 * t_end + (piece.color1 - piece.color0) * (t_integral / length);
    return out;
}

namespace {

// Composites the pieces of [v0, v1] (split at control values) front to
// back; `color_at(fa, fb, inside)` is the unlit colour at fractions fa and
// fb of the segment, taken from the piece holding fraction `inside`.
template <typename ColorAt>
SegmentColor integrate_split(const TransferFunction& transfer, double v0, double v1, double length,
                             const AffineLight& light, const ColorAt& color_at) {
    const double unit = transfer.opacity_unit();
    if (v0 == v1) {
        const double a = transfer.opacity_on_piece(v0, v0);
        const glm::dvec3 c = light(color_at(0.0, 0.0, 0.0)[0]);
        return integrate_piece({length, a, a, c, c}, unit);
    }
    const double change = v1 - v0;
    if (std::isfinite(change) && !transfer.has_control_value_between(std::min(v0, v1), std::max(v0, v1))) {
        // One piece (most segments): the loop's fractions without its
        // divisions — (v0 − v0) / change is a zero of change's sign, and
        // change / change is 1 — so the same piece, bit for bit.
        const double fa = std::copysign(0.0, change), fb = 1.0;
        const auto [alpha_a, alpha_b] = transfer.opacity_on_piece(v0, v1, 0.5 * (v0 + v1));
        const auto [color_a, color_b] = color_at(fa, fb, 0.5 * (fa + fb));
        SegmentColor sum;
        sum.add_behind(integrate_piece({length * (fb - fa), alpha_a, alpha_b, light(color_a), light(color_b)}, unit));
        return sum;
    }
    thread_local std::vector<double> splits;
    transfer.control_values_between(std::min(v0, v1), std::max(v0, v1), splits);
    if (v1 < v0) std::reverse(splits.begin(), splits.end());
    splits.push_back(v1);
    SegmentColor sum;
    double wa = v0;
    for (const double wb : splits) {
        if (wb == wa) continue;
        const double fa = (wa - v0) / (v1 - v0), fb = (wb - v0) / (v1 - v0), mid = 0.5 * (wa + wb);
        const double fm = 0.5 * (fa + fb);
        const auto [alpha_a, alpha_b] = transfer.opacity_on_piece(wa, wb, mid);
        const auto [color_a, color_b] = color_at(fa, fb, fm);
        const LinearPiece piece{length * (fb - fa), alpha_a, alpha_b, light(color_a), light(color_b)};
        sum.add_behind(integrate_piece(piece, unit));
        if (sum.alpha >= 1.0) break;
        wa = wb;
    }
    return sum;
}

}  // namespace

SegmentColor integrate_segment(const TransferFunction& transfer, double v0, double v1, double length,
                               const AffineLight& light) {
    return integrate_split(transfer, v0, v1, length, light, [&](double fa, double fb, double inside) {
        const double va = v0 + fa * (v1 - v0), vb = v0 + fb * (v1 - v0), in = v0 + inside * (v1 - v0);
        return transfer.color_on_piece(va, vb, in);
    });
}

SegmentColor integrate_segment(const TransferFunction& transfer, double v0, double v1, double c0, double c1,
                               double length, const AffineLight& light) {
    const glm::dvec3 color0 = transfer.color_on_piece(c0, c0), color1 = transfer.color_on_piece(c1, c1);
    return integrate_split(transfer, v0, v1, length, light, [&](double fa, double fb, double) {
        return std::array<glm::dvec3, 2>{color0 + fa * (color1 - color0), color0 + fb * (color1 - color0)};
    });
}

}  // namespace hexray
