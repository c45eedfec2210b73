#include "grid/interpolation.h"

namespace hexray {

std::optional<Interpolation> parse_interpolation(std::string_view name) {
    if (name == "nearest") return Interpolation::nearest;
    if (name == "trilinear") return Interpolation::trilinear;
    if (name == "inverse_distance") return Interpolation::inverse_distance;
    if (name == "isoparametric") return Interpolation::isoparametric;
    return std::nullopt;
}

std::string_view to_string(Interpolation method) {
    switch (method) {
        case Interpolation::nearest: return "nearest";
        case Interpolation::trilinear: return "trilinear";
        case Interpolation::inverse_distance: return "inverse_distance";
        case Interpolation::isoparametric: return "isoparametric";
    }
    return "?";
}

CornerWeights trilinear_weights(const glm::dvec3& f) {
    CornerWeights w{};
    for (int c = 0; c < 8; ++c) {
        const double wx = (c & 1) ? f.x : 1.0 - f.x;
        const double wy = (c & 2) ? f.y : 1.0 - f.y;
        const double wz = (c & 4) ? f.z : 1.0 - f.z;
        w[static_cast<std::size_t>(c)] = wx * wy * wz;
    }
    return w;
}

CornerWeights inverse_distance_weights(const std::array<glm::dvec3, 8>& corners, const glm::dvec3& p) {
    std::array<double, 8> d2{};
    for (std::size_t i = 0; i < 8; ++i) {
        const glm::dvec3 d = corners[i] - p;
        d2[i] = glm::dot(d, d);
    }
    CornerWeights w{};
    double total = 0.0;
    for (std::size_t i = 0; i < 8; ++i) {
        double product = 1.0;
        for (std::size_t k = 0; k < 8; ++k)
            if (k != i) product *= d2[k];
        w[i] = product;
        total += product;
    }
    if (!(total > 0.0)) {  // several corners coincide with p (a collapsed cell): share equally
        int at = 0;
        for (double d : d2) at += d == 0.0;
        for (std::size_t i = 0; i < 8; ++i) w[i] = d2[i] == 0.0 ? 1.0 / at : 0.0;
        return w;
    }
    for (double& x : w) x /= total;
    return w;
}

double weighted_sum(const CornerWeights& w, const std::array<double, 8>& values) {
    double s = 0.0;
    for (std::size_t i = 0; i < 8; ++i) s += w[i] * values[i];
    return s;
}

}  // namespace hexray
