#include "composite/isosurface.h"

#include <cmath>

namespace hexray {

double refine_crossing(const std::function<double(double)>& f, double t0, double f0, double t1, double f1,
                       double level, double tolerance) {
    constexpr int kMaxEvaluations = 100;
    const bool low_below = f0 < level;  // which side t0 is on; t1 is on the other
    for (int i = 0; i < kMaxEvaluations && t1 - t0 > tolerance; ++i) {
        double t;
        if (i % 2 == 0 && f1 != f0) {
            t = t0 + (level - f0) / (f1 - f0) * (t1 - t0);
            if (!(t > t0 && t < t1)) t = 0.5 * (t0 + t1);
        } else {
            t = 0.5 * (t0 + t1);
        }
        const double ft = f(t);
        if ((ft < level) == low_below) {
            t0 = t;
            f0 = ft;
        } else {
            t1 = t;
            f1 = ft;
        }
    }
    // The linear estimate inside the final bracket.
    if (f1 != f0) {
        const double t = t0 + (level - f0) / (f1 - f0) * (t1 - t0);
        if (t >= t0 && t <= t1) return t;
    }
    return 0.5 * (t0 + t1);
}

}  // namespace hexray
