#pragma once
// Phong (composite/shading.h's shade_phong) for the samples of one ray, in
// float and in few instructions a sample: what depends only on the ray and
// the lights (the viewer, each directional light's direction and half
// vector, the ambient sum) is set up once, and a sample's lighting has no
// branch on the side its normal faces (a gradient's direction is noise to a
// branch predictor: a mispredicted branch costs more than the arithmetic).
// Affine in the albedo c: lit = c · scale + offset (the form
// composite/segment_integral.h's AffineLight takes).

#include <cmath>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "core/light.h"

namespace hexray {

struct Material;

class RayPhong {
public:
    static constexpr int kMaxDirectionalLights = 8;

    /// For a ray travelling along `direction`; `lit` false gives an unlit
    /// RayPhong (scale 1, offset 0). nullopt where a light is neither
    /// ambient nor directional, or there are more than kMaxDirectionalLights.
    static std::optional<RayPhong> for_ray(const glm::dvec3& direction, std::span<const Light> lights,
                                           const Material& material, double gradient_threshold, bool lit);

    bool lit() const { return lit_; }

    /// Phong at world gradient g (not normalised; at or below the gradient
    /// threshold, or zero, the sample is not lit): lit = c · scale + offset.
    [[gnu::always_inline]] inline void factors(const glm::vec3& g, glm::vec3& scale, glm::vec3& offset) const {
        scale = glm::vec3(1.0f);
        offset = glm::vec3(0.0f);
        const float magnitude = glm::length(g);
        if (!(magnitude > threshold_) || magnitude == 0.0f) return;
        const glm::vec3 unit = g / magnitude;
        const glm::vec3 n = unit * (glm::dot(unit, to_viewer_) < 0.0f ? -1.0f : 1.0f);  // towards the viewer
        glm::vec3 d(0.0f), s(0.0f);
        for (int i = 0; i < lights_; ++i) {  // a term left out adds 0: the sums with the branches
            const float n_dot_l = glm::dot(n, l_[i]);
            const float n_dot_h = glm::dot(n, h_[i]);
            const bool highlit = n_dot_l > 0.0f && n_dot_h > 0.0f;
            d += radiance_[i] * (n_dot_l > 0.0f ? n_dot_l : 0.0f);
            s += radiance_[i] * ((highlit ? 1.0f : 0.0f) * power(highlit ? n_dot_h : 1.0f));
        }
        scale = ambient_ + diffuse_ * d;
        offset = specular_ * s;
    }
    /// The lit colour of albedo c at world gradient g.
    [[gnu::always_inline]] inline glm::vec3 shade(const glm::vec3& c, const glm::vec3& g) const {
        glm::vec3 scale, offset;
        factors(g, scale, offset);
        return c * scale + offset;
    }
    /// Four floats, one sample each (GCC's and Clang's vector extension).
    using Lanes = float __attribute__((vector_size(16)));
    /// shade() of four samples at once, lane by lane the same operations in
    /// the same order (the same bits): albedos (r, g, b) in, lit colours out,
    /// at world gradients (gx, gy, gz).
    [[gnu::always_inline]] inline void shade4(Lanes& r, Lanes& g, Lanes& b, const Lanes& gx, const Lanes& gy,
                                              const Lanes& gz) const {
        using Mask = int __attribute__((vector_size(16)));
        const auto select = [](Mask m, Lanes yes, Lanes no) {
            return reinterpret_cast<Lanes>((m & reinterpret_cast<Mask>(yes)) | (~m & reinterpret_cast<Mask>(no)));
        };
        const Lanes zero{}, one = zero + 1.0f;
        const Lanes magnitude = sqrt4(gx * gx + gy * gy + gz * gz);
        const Mask shaded = (magnitude > threshold_) & (magnitude != zero);
        const Lanes safe = select(shaded, magnitude, one);  // no 0/0 in the lanes left alone
        Lanes nx = gx / safe, ny = gy / safe, nz = gz / safe;
        const Lanes side = select(nx * to_viewer_.x + ny * to_viewer_.y + nz * to_viewer_.z < zero, -one, one);
        nx *= side, ny *= side, nz *= side;
        Lanes dr = zero, dg = zero, db = zero, sr = zero, sg = zero, sb = zero;
        for (int i = 0; i < lights_; ++i) {
            const Lanes n_dot_l = nx * l_[i].x + ny * l_[i].y + nz * l_[i].z;
            const Lanes n_dot_h = nx * h_[i].x + ny * h_[i].y + nz * h_[i].z;
            const Mask highlit = (n_dot_l > zero) & (n_dot_h > zero);
            const Lanes diffuse = select(n_dot_l > zero, n_dot_l, zero);
            const Lanes highlight = select(highlit, one, zero) * power4(select(highlit, n_dot_h, one));
            dr += radiance_[i].x * diffuse, dg += radiance_[i].y * diffuse, db += radiance_[i].z * diffuse;
            sr += radiance_[i].x * highlight, sg += radiance_[i].y * highlight, sb += radiance_[i].z * highlight;
        }
        r = select(shaded, r * (ambient_.x + diffuse_ * dr) + specular_ * sr, r * one + zero);
        g = select(shaded, g * (ambient_.y + diffuse_ * dg) + specular_ * sg, g * one + zero);
        b = select(shaded, b * (ambient_.z + diffuse_ * db) + specular_ * sb, b * one + zero);
    }
    /// x^shininess: by squaring where the exponent is a whole number.
    [[gnu::always_inline]] inline float power(float x) const {
        if (integer_shininess_ == 0) return std::pow(x, shininess_);
        float result = 1.0f;
        for (int e = integer_shininess_; e > 0; e >>= 1, x *= x)
            if (e & 1) result *= x;
        return result;
    }

private:
    [[gnu::always_inline]] inline Lanes power4(Lanes x) const {
        if (integer_shininess_ == 0) return Lanes{power(x[0]), power(x[1]), power(x[2]), power(x[3])};
        Lanes result = Lanes{} + 1.0f;
        for (int e = integer_shininess_; e > 0; e >>= 1, x *= x)
            if (e & 1) result *= x;
        return result;
    }
    static Lanes sqrt4(Lanes x) {
#if defined(__SSE__)
        return __builtin_ia32_sqrtps(x);
#else
        return Lanes{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
    }

    bool lit_ = false;
    glm::vec3 to_viewer_{0.0f}, ambient_{0.0f};
    float diffuse_ = 0.0f, specular_ = 0.0f, shininess_ = 1.0f, threshold_ = 0.0f;
    int integer_shininess_ = 0;  // > 0: shininess is this whole number
    int lights_ = 0;
    glm::vec3 l_[kMaxDirectionalLights], h_[kMaxDirectionalLights], radiance_[kMaxDirectionalLights];
};

}  // namespace hexray
