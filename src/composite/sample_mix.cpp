#include "composite/sample_mix.h"

#include <algorithm>
#include <tuple>

namespace hexray {

void SampleMix::clear() {
    surfaces_.clear();
    color_sum_ = glm::dvec3(0.0);
    alpha_sum_ = 0.0;
    transparency_ = 1.0;
    media_ = 0;
}

void SampleMix::add_medium(const glm::dvec3& premultiplied, double alpha) {
    color_sum_ += premultiplied;
    alpha_sum_ += alpha;
    transparency_ *= 1.0 - alpha;
    ++media_;
}

void SampleMix::add_surface(double t, const glm::dvec3& color, double alpha) { surfaces_.push_back({t, color, alpha}); }

void SampleMix::composite_into(Pixel& pixel) {
    if (surfaces_.size() > 1)
        std::sort(surfaces_.begin(), surfaces_.end(), [](const Surface& a, const Surface& b) {
            return std::tie(a.t, a.alpha, a.color.x, a.color.y, a.color.z) <
                   std::tie(b.t, b.alpha, b.color.x, b.color.y, b.color.z);
        });
    for (const Surface& s : surfaces_) pixel.composite(s.color, s.alpha);
    if (alpha_sum_ <= 0.0) return;
    if (media_ == 1) return pixel.composite_premultiplied(color_sum_, alpha_sum_);  // exactly as given
    const double alpha = 1.0 - transparency_;
    pixel.composite_premultiplied(color_sum_ * (alpha / alpha_sum_), alpha);
}

}  // namespace hexray
