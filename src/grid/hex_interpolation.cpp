#include "grid/hex_interpolation.h"

#include <algorithm>
#include <cmath>

namespace hexray {
namespace {

// ∂X/∂(r, s, t) at `local`: the columns of the Jacobian.
glm::dmat3 jacobian(const CellCorners& p, const glm::dvec3& l) {
    glm::dvec3 dr(0.0), ds(0.0), dt(0.0);
    for (int c = 0; c < 8; ++c) {
        const double wr = (c & 1) ? l.x : 1.0 - l.x, sr = (c & 1) ? 1.0 : -1.0;
        const double ws = (c & 2) ? l.y : 1.0 - l.y, ss = (c & 2) ? 1.0 : -1.0;
        const double wt = (c & 4) ? l.z : 1.0 - l.z, st = (c & 4) ? 1.0 : -1.0;
        const glm::dvec3& q = p[static_cast<std::size_t>(c)];
        dr += sr * ws * wt * q;
        ds += wr * ss * wt * q;
        dt += wr * ws * st * q;
    }
    return glm::dmat3(dr, ds, dt);
}

std::array<double, 8> monomials(const glm::dvec3& q) {
    return {1.0, q.x, q.y, q.z, q.x * q.y, q.x * q.z, q.y * q.z, q.x * q.y * q.z};
}

}  // namespace

glm::dvec3 isoparametric_gradient(const CellCorners& corners, const CornerValues& values, const glm::dvec3& l) {
    glm::dvec3 local_gradient(0.0);
    for (int c = 0; c < 8; ++c) {
        const double wr = (c & 1) ? l.x : 1.0 - l.x, sr = (c & 1) ? 1.0 : -1.0;
        const double ws = (c & 2) ? l.y : 1.0 - l.y, ss = (c & 2) ? 1.0 : -1.0;
        const double wt = (c & 4) ? l.z : 1.0 - l.z, st = (c & 4) ? 1.0 : -1.0;
        local_gradient += values[static_cast<std::size_t>(c)] * glm::dvec3(sr * ws * wt, wr * ss * wt, wr * ws * st);
    }
    const glm::dmat3 j = jacobian(corners, l);
    if (glm::determinant(j) == 0.0) return glm::dvec3(0.0);
    return glm::transpose(glm::inverse(j)) * local_gradient;
}

glm::dvec3 trilinear_map(const CellCorners& p, const glm::dvec3& l) {
    glm::dvec3 x(0.0);
    for (int c = 0; c < 8; ++c) {
        const double w = ((c & 1) ? l.x : 1.0 - l.x) * ((c & 2) ? l.y : 1.0 - l.y) * ((c & 4) ? l.z : 1.0 - l.z);
        x += w * p[static_cast<std::size_t>(c)];
    }
    return x;
}

double cell_size(const CellCorners& p) {
    glm::dvec3 lo = p[0], hi = p[0];
    for (const auto& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return glm::length(hi - lo);
}

std::optional<glm::dvec3> invert_trilinear_map(const CellCorners& corners, const glm::dvec3& p,
                                               const glm::dvec3& start) {
    constexpr int kMaxIterations = 30;
    const double size = cell_size(corners);
    if (!(size > 0.0)) return std::nullopt;
    glm::dvec3 local = start;
    for (int i = 0; i < kMaxIterations; ++i) {
        const glm::dvec3 residual = p - trilinear_map(corners, local);
        if (glm::length(residual) <= 1e-10 * size) return local;
        const glm::dmat3 j = jacobian(corners, local);
        // Relative to the cell's scale, not VTK's absolute 1e-20.
        if (!(std::abs(glm::determinant(j)) > 1e-12 * size * size * size)) return std::nullopt;
        const glm::dvec3 step = glm::inverse(j) * residual;
        local += step;
        if (glm::length(step) <= 1e-12) return local;
        if (!std::isfinite(local.x + local.y + local.z)) return std::nullopt;
    }
    return std::nullopt;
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
