#pragma once
// Pre-integrated segments: the emission–absorption integral (Max 1995) over a
// stretch of ray along which the field is linear, evaluated exactly for a
// piecewise-linear transfer function — the segment is split wherever its
// value passes a control point, and inside a piece the table's colour and
// opacity are linear in the value, so linear along the ray (partial
// pre-integration, after Moreland and Angel 2004, without their tables).
//
// hexray's opacity convention holds: the table's α is that of a slab
// `opacity_unit` thick, so the extinction is τ(s) = −ln(1 − α(s)) / unit and
// a uniform slab of length l composites to 1 − (1 − α)^(l / unit) whatever
// the segments it is cut into. With T(s) = exp(−∫₀ˢ τ) (closed form for α
// linear in s) and colour c linear in s, the premultiplied colour
//   C = ∫₀ᴸ c τ T ds = c(0) − c(L)·T(L) + c′ ∫₀ᴸ T ds     (by parts)
// needs only ∫T, a smooth integral of a function between 0 and 1, taken by
// Gauss–Legendre quadrature over parts of optical depth at most one.

#include <glm/glm.hpp>

#include "composite/transfer_function.h"

namespace hexray {

/// What a slab one `opacity_unit` thick of table opacity 1 lets through: the
/// extinction of opacity 1 is −ln of it per unit, large but finite. With an
/// infinite one a piece of any length above the top control value was
/// opaque and one just below it was not, so the rounding of values on a
/// boundary at the field's maximum speckled the image; with a finite one the
/// integral is continuous in the values, and 1e-12 is far below what any
/// image format shows.
inline constexpr double kMinUnitTransmittance = 1e-12;

/// Premultiplied colour and opacity of a stretch of ray.
struct SegmentColor {
    glm::dvec3 premultiplied{0.0};
    double alpha = 0.0;

    /// Puts `behind` behind this (front-to-back "over").
    void add_behind(const SegmentColor& behind) {
        premultiplied += (1.0 - alpha) * behind.premultiplied;
        alpha += (1.0 - alpha) * behind.alpha;
    }
};

/// Lighting that is affine in the albedo (Phong, composite/shading.h, with
/// one normal): lit = albedo · scale + offset.
struct AffineLight {
    glm::dvec3 scale{1.0};
    glm::dvec3 offset{0.0};
    glm::dvec3 operator()(const glm::dvec3& albedo) const { return albedo * scale + offset; }
};

/// A stretch `length` long over which the table opacity goes linearly from
/// alpha0 to alpha1 and the (lit) colour from color0 to color1.
struct LinearPiece {
    double length = 0.0;
    double alpha0 = 0.0, alpha1 = 0.0;
    glm::dvec3 color0{0.0}, color1{0.0};
};

/// The piece's premultiplied colour and opacity: closed form where the
/// opacity is constant, else quadrature: relative error below 1e-6 of the
/// colour where the opacity moves from 0.3 to 0.7 across the piece (about
/// 3e-7 measured; the rule's error follows how far the extinction is from a
/// polynomial over the piece, not its depth), far less on gentler pieces.
SegmentColor integrate_piece(const LinearPiece& piece, double opacity_unit);

/// A segment `length` long along which the value goes linearly from v0 to
/// v1, through `transfer`, lit by `light`; split at every control point the
/// value passes.
SegmentColor integrate_segment(const TransferFunction& transfer, double v0, double v1, double length,
                               const AffineLight& light = {});

/// The same with the colour taken from a second field (R §7's solid
/// texturing), whose value goes linearly from c0 to c1: the colour is then
/// linear between the transfer function's colours at c0 and c1.
SegmentColor integrate_segment(const TransferFunction& transfer, double v0, double v1, double c0, double c1,
                               double length, const AffineLight& light = {});

}  // namespace hexray
