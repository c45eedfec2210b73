#include "grid/hex_interpolation.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

std::array<double, 8> monomials(const glm::dvec3& q) {
    return {1.0, q.x, q.y, q.z, q.x * q.y, q.x * q.z, q.y * q.z, q.x * q.y * q.z};
}

constexpr int kMaxNewtonIterations = 30;

}  // namespace

TrilinearMap::TrilinearMap(const CellCorners& corners) : TrilinearMap(corners, cell_size(corners)) {}

std::optional<glm::dvec3> TrilinearMap::newton(const glm::dvec3& p, glm::dvec3 local,
                                               glm::dmat3& inverse_jacobian) const {
    const double tolerance = 1e-10 * size_;
    const double smallest_determinant = 1e-12 * size_ * size_ * size_;  // relative, not VTK's absolute 1e-20
    for (int i = 0; i < kMaxNewtonIterations; ++i) {
        const glm::dvec3 residual = p - (*this)(local);
        const bool converged = glm::dot(residual, residual) <= tolerance * tolerance;
        // After a step, the previous iterate's J⁻¹ (checked non-singular)
        // serves the hint. Before any, the Jacobian is still needed: a point
        // of a collapsed cell has no unique local coordinates, and the hint
        // needs a J⁻¹ for the next guess.
        if (converged && i > 0) return local;
        const glm::dmat3 j = jacobian(local);
        // J⁻¹ from cross products: its rows are (J₁ × J₂, J₂ × J₀, J₀ × J₁) / det.
        const glm::dvec3 r0 = glm::cross(j[1], j[2]);
        const double det = glm::dot(j[0], r0);
        if (!(std::abs(det) > smallest_determinant)) return std::nullopt;
        const glm::dvec3 r1 = glm::cross(j[2], j[0]), r2 = glm::cross(j[0], j[1]);
        const double inverse_det = 1.0 / det;
        inverse_jacobian = glm::transpose(glm::dmat3(r0, r1, r2)) * inverse_det;
        if (converged) return local;
        // Cramer's rule: the step's dot products need not wait for the division.
        const glm::dvec3 step = glm::dvec3(glm::dot(r0, residual), glm::dot(r1, residual), glm::dot(r2, residual)) * inverse_det;
        local += step;
        if (glm::dot(step, step) <= 1e-24) return local;
        if (!std::isfinite(local.x + local.y + local.z)) return std::nullopt;
    }
    return std::nullopt;
}

std::optional<glm::dvec3> TrilinearMap::invert(const glm::dvec3& p, InversionHint& hint) const {
    if (!(size_ > 0.0)) return std::nullopt;
    glm::dmat3 inverse_jacobian = hint.inverse_jacobian;
    // The guess from the hint's point; should a strongly curved cell throw it
    // off, the hint's own coordinates, then the centre (the fallbacks made
    // only when needed: nearly every solve converges from the first).
    const glm::dvec3 predicted = hint.local + inverse_jacobian * (p - hint.world);
    if (const auto local = newton(p, predicted, inverse_jacobian)) {
        hint = {*local, p, inverse_jacobian};
        return local;
    }
    const std::array<glm::dvec3, 3> starts{predicted, hint.local, glm::dvec3(0.5)};
    for (std::size_t s = 1; s < starts.size(); ++s) {
        if (starts[s] == starts[s - 1]) continue;
        if (const auto local = newton(p, starts[s], inverse_jacobian)) {
            hint = {*local, p, inverse_jacobian};
            return local;
        }
    }
    return std::nullopt;
}

glm::dvec3 isoparametric_gradient(const TrilinearMap& map, const CornerValues& values, const glm::dvec3& l) {
    glm::dvec3 local_gradient(0.0);
    for (int c = 0; c < 8; ++c) {
        const double wr = (c & 1) ? l.x : 1.0 - l.x, sr = (c & 1) ? 1.0 : -1.0;
        const double ws = (c & 2) ? l.y : 1.0 - l.y, ss = (c & 2) ? 1.0 : -1.0;
        const double wt = (c & 4) ? l.z : 1.0 - l.z, st = (c & 4) ? 1.0 : -1.0;
        local_gradient += values[static_cast<std::size_t>(c)] * glm::dvec3(sr * ws * wt, wr * ss * wt, wr * ws * st);
    }
    const glm::dmat3 j = map.jacobian(l);
    if (glm::determinant(j) == 0.0) return glm::dvec3(0.0);
    return glm::transpose(glm::inverse(j)) * local_gradient;
}

double cell_size(const CellCorners& p) {
    glm::dvec3 lo = p[0], hi = p[0];
    for (const auto& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return glm::length(hi - lo);
}

std::optional<PhysicalTrilinear> PhysicalTrilinear::fit(const CellCorners& corners, const CornerValues& values) {
    PhysicalTrilinear f;
    for (const auto& c : corners) f.centre_ += c / 8.0;
    const double size = cell_size(corners);
    if (!(size > 0.0)) return std::nullopt;
    f.inverse_scale_ = 1.0 / size;
    // Gaussian elimination with partial pivoting on [M | v].
    std::array<std::array<double, 9>, 8> m{};
    for (std::size_t r = 0; r < 8; ++r) {
        const auto row = monomials((corners[r] - f.centre_) * f.inverse_scale_);
        std::copy(row.begin(), row.end(), m[r].begin());
        m[r][8] = values[r];
    }
    double largest_pivot = 0.0, smallest_pivot = INFINITY;
    for (std::size_t col = 0; col < 8; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < 8; ++r)
            if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
        std::swap(m[col], m[pivot]);
        const double a = std::abs(m[col][col]);
        largest_pivot = std::max(largest_pivot, a);
        smallest_pivot = std::min(smallest_pivot, a);
        if (!(a > 0.0)) return std::nullopt;
        for (std::size_t r = col + 1; r < 8; ++r) {
            const double factor = m[r][col] / m[col][col];
            for (std::size_t c = col; c < 9; ++c) m[r][c] -= factor * m[col][c];
        }
    }
    if (smallest_pivot < 1e-10 * largest_pivot) return std::nullopt;
    for (std::size_t r = 8; r-- > 0;) {
        double s = m[r][8];
        for (std::size_t c = r + 1; c < 8; ++c) s -= m[r][c] * f.coefficients_[c];
        f.coefficients_[r] = s / m[r][r];
    }
    return f;
}

glm::dvec3 PhysicalTrilinear::gradient(const glm::dvec3& p) const {
    const glm::dvec3 q = (p - centre_) * inverse_scale_;
    const auto& a = coefficients_;  // 1, x, y, z, xy, xz, yz, xyz
    const glm::dvec3 dq(a[1] + a[4] * q.y + a[5] * q.z + a[7] * q.y * q.z,
                        a[2] + a[4] * q.x + a[6] * q.z + a[7] * q.x * q.z,
                        a[3] + a[5] * q.x + a[6] * q.y + a[7] * q.x * q.y);
    return dq * inverse_scale_;
}

double PhysicalTrilinear::operator()(const glm::dvec3& p) const {
    const auto row = monomials((p - centre_) * inverse_scale_);
    double v = 0.0;
    for (std::size_t i = 0; i < 8; ++i) v += coefficients_[i] * row[i];
    return v;
}

}  // namespace hexray
