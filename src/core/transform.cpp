#include "core/transform.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexray {

Transform::Transform(const glm::dmat4& matrix) : matrix_(matrix) {
    const double det = glm::determinant(glm::dmat3(matrix));
    if (!(std::abs(det) > 0.0) || !std::isfinite(det))
        throw std::invalid_argument("transform is singular (a zero scale?)");
    inverse_ = glm::inverse(matrix);
}

Transform Transform::translate(const glm::dvec3& offset) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(offset, 1.0);
    return Transform(m);
}

Transform Transform::rotate(const glm::dvec3& axis, double degrees) {
    const double len = glm::length(axis);
    if (!(len > 0.0)) throw std::invalid_argument("rotation axis is zero");
    const glm::dvec3 a = axis / len;
    const double r = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(r), s = std::sin(r), k = 1.0 - c;
    // Rodrigues' rotation matrix, column-major as GLM stores it.
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(c + a.x * a.x * k, a.y * a.x * k + a.z * s, a.z * a.x * k - a.y * s, 0.0);
    m[1] = glm::dvec4(a.x * a.y * k - a.z * s, c + a.y * a.y * k, a.z * a.y * k + a.x * s, 0.0);
    m[2] = glm::dvec4(a.x * a.z * k + a.y * s, a.y * a.z * k - a.x * s, c + a.z * a.z * k, 0.0);
    return Transform(m);
}

Transform Transform::scale(const glm::dvec3& factors) {
    glm::dmat4 m(1.0);
    m[0][0] = factors.x;
    m[1][1] = factors.y;
    m[2][2] = factors.z;
    return Transform(m);
}

Transform Transform::then(const Transform& next) const {
    return Transform(next.matrix_ * matrix_);
}

glm::dvec3 Transform::point(const glm::dvec3& p) const {
    return glm::dvec3(matrix_ * glm::dvec4(p, 1.0));
}
glm::dvec3 Transform::vector(const glm::dvec3& v) const {
    return glm::dvec3(matrix_ * glm::dvec4(v, 0.0));
}
glm::dvec3 Transform::normal(const glm::dvec3& n) const {
    return glm::transpose(glm::dmat3(inverse_)) * n;
}
glm::dvec3 Transform::inverse_point(const glm::dvec3& p) const {
    return glm::dvec3(inverse_ * glm::dvec4(p, 1.0));
}
glm::dvec3 Transform::inverse_vector(const glm::dvec3& v) const {
    return glm::dvec3(inverse_ * glm::dvec4(v, 0.0));
}
bool Transform::flips_orientation() const { return glm::determinant(glm::dmat3(matrix_)) < 0.0; }

}  // namespace hexray
