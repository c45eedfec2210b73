#pragma once
// Values inside one hexahedral cell of a curvilinear grid from its 8 corners
// (corner c at offsets (c & 1, c >> 1 & 1, c >> 2 & 1)):
//
// - isoparametric: invert the cell's trilinear map X(r, s, t) = Σ N_c P_c by
//   Newton's method, then interpolate trilinearly in (r, s, t). C0 across
//   faces, exact for fields linear in physical space on parallelepipeds; the
//   reference.
// - physical trilinear: R's a + bx + cy + dz + exy + fxz + gyz + hxyz fitted
//   to the 8 corners (an 8 × 8 system); not C0 across faces, and singular on
//   some cells (e.g. a parallelogram face has xy, x, y dependent), which is
//   detected.

#include <array>
#include <optional>

#include <glm/glm.hpp>

namespace hexray {

using CellCorners = std::array<glm::dvec3, 8>;
using CornerValues = std::array<double, 8>;

/// Where Newton's method starts and what it leaves for the next point: a
/// nearby point's local coordinates, the point itself and the inverse
/// Jacobian there. Consecutive samples along a ray lie close, so the first
/// guess local + J⁻¹ (p − world) is usually within the tolerance already.
struct InversionHint {
    glm::dvec3 local{0.5};
    glm::dvec3 world{0.0};
    glm::dmat3 inverse_jacobian{0.0};  // zero: no point yet; start from `local`
};

/// A cell's trilinear map X(r, s, t) = Σ N_c(r, s, t) P_c for local
/// coordinates in [0, 1]³, kept in monomial form
/// a + b r + c s + d t + e rs + f rt + g st + h rst, so the map and its
/// Jacobian cost a few multiply-adds each. Made once per cell a ray samples.
class TrilinearMap {
public:
    TrilinearMap() = default;
    explicit TrilinearMap(const CellCorners& corners);
    /// With the cell's size (cell_size) already known, as a volume keeps it.
    /// Inline: a walking ray makes one for every cell it crosses.
    TrilinearMap(const CellCorners& p, double size) : size_(size) {
        monomial_[0] = p[0];
        monomial_[1] = p[1] - p[0];
        monomial_[2] = p[2] - p[0];
        monomial_[3] = p[4] - p[0];
        monomial_[4] = (p[3] - p[2]) - (p[1] - p[0]);
        monomial_[5] = (p[5] - p[4]) - (p[1] - p[0]);
        monomial_[6] = (p[6] - p[4]) - (p[2] - p[0]);
        monomial_[7] = ((p[7] - p[6]) - (p[5] - p[4])) - ((p[3] - p[2]) - (p[1] - p[0]));
    }

    glm::dvec3 operator()(const glm::dvec3& l) const {
        const auto& m = monomial_;
        return m[0] + l.x * (m[1] + l.y * (m[4] + l.z * m[7]) + l.z * m[5]) + l.y * (m[2] + l.z * m[6]) + l.z * m[3];
    }
    /// ∂X/∂(r, s, t) at `l`: the columns of the Jacobian.
    glm::dmat3 jacobian(const glm::dvec3& l) const {
        const auto& m = monomial_;
        return glm::dmat3(m[1] + l.y * (m[4] + l.z * m[7]) + l.z * m[5], m[2] + l.x * (m[4] + l.z * m[7]) + l.z * m[6],
                          m[3] + l.x * (m[5] + l.y * m[7]) + l.y * m[6]);
    }
    /// The diagonal of the corners' bounding box: the scale of every tolerance.
    double size() const { return size_; }
    /// a, b, c, d, e, f, g, h of the monomial form above (for evaluating
    /// the map in another arrangement, grid/row_inversion.cpp).
    const std::array<glm::dvec3, 8>& monomials() const { return monomial_; }

    /// The local coordinates of `p`: Newton's method from the hint's guess,
    /// stopping when the residual is below 1e-10 of the cell's size or the
    /// step below 1e-12 in local units. nullopt where it does not converge
    /// within 30 iterations or the Jacobian is singular relative to the
    /// cell's size (|det J| < 1e-12 · size³): a collapsed or badly tangled
    /// cell. On success the hint is moved to `p`.
    std::optional<glm::dvec3> invert(const glm::dvec3& p, InversionHint& hint) const;

private:
    std::optional<glm::dvec3> newton(const glm::dvec3& p, glm::dvec3 local, glm::dmat3& inverse_jacobian) const;

    std::array<glm::dvec3, 8> monomial_;  // a, b, c, d, e, f, g, h
    double size_ = 0.0;
};

/// The physical-space gradient of the field interpolated trilinearly in the
/// cell's local coordinates: J⁻ᵀ ∇_local f, at `local`. Zero where the
/// Jacobian is singular.
glm::dvec3 isoparametric_gradient(const TrilinearMap& map, const CornerValues& values, const glm::dvec3& local);

/// R's physical-space trilinear polynomial for one cell, in coordinates
/// centred on the cell and scaled by its size, so conditioning reflects the
/// shape, not the position or units.
class PhysicalTrilinear {
public:
    /// nullopt when the 8 × 8 system is singular or ill-conditioned (the
    /// ratio of smallest to largest pivot below 1e-10).
    static std::optional<PhysicalTrilinear> fit(const CellCorners& corners, const CornerValues& values);
    double operator()(const glm::dvec3& p) const;
    glm::dvec3 gradient(const glm::dvec3& p) const;
    /// The point in the polynomial's own coordinates, (p − centre) / scale,
    /// and its coefficients there (1, x, y, z, xy, xz, yz, xyz): for
    /// evaluating it along a line (grid/segment_cubic.h).
    glm::dvec3 scaled(const glm::dvec3& p) const { return (p - centre_) * inverse_scale_; }
    const std::array<double, 8>& coefficients() const { return coefficients_; }

private:
    glm::dvec3 centre_{0.0};
    double inverse_scale_ = 1.0;
    std::array<double, 8> coefficients_{};
};

/// The cell's size: the diagonal of its corners' bounding box.
double cell_size(const CellCorners& corners);

}  // namespace hexray
