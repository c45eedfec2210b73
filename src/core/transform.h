#pragma once
// An affine placement of an object in the world, built from translate, rotate
// (about an axis, degrees) and scale steps, applied in the order given.

#include <glm/glm.hpp>

namespace hexray {

class Transform {
public:
    Transform() = default;
    explicit Transform(const glm::dmat4& matrix);

    static Transform translate(const glm::dvec3& offset);
    static Transform rotate(const glm::dvec3& axis, double degrees);
    static Transform scale(const glm::dvec3& factors);

    /// `then(next)` applies this transform first, `next` after it.
    Transform then(const Transform& next) const;

    glm::dvec3 point(const glm::dvec3& p) const;
    glm::dvec3 vector(const glm::dvec3& v) const;
    /// Normals transform by the inverse transpose so they stay perpendicular.
    glm::dvec3 normal(const glm::dvec3& n) const;
    glm::dvec3 inverse_point(const glm::dvec3& p) const;
    glm::dvec3 inverse_vector(const glm::dvec3& v) const;

    const glm::dmat4& matrix() const { return matrix_; }
    const glm::dmat4& inverse_matrix() const { return inverse_; }
    /// True where the transform mirrors space (negative determinant).
    bool flips_orientation() const;

private:
    glm::dmat4 matrix_{1.0};
    glm::dmat4 inverse_{1.0};
};

}  // namespace hexray
