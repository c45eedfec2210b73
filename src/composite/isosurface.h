#pragma once
// Isosurface crossings between two samples (R §3.1, after Goldwasser).
// Consecutive samples a, b cross level L when exactly one of them lies below
// it: (f(a) < L) != (f(b) < L). The half-open test counts a sample that
// equals L on the upper side, so a crossing at a sample, or at a cell or step
// boundary between samples, is found once — never missed, never twice.

#include <functional>

namespace hexray {

inline bool crosses_level(double a, double b, double level) { return (a < level) != (b < level); }

/// The depth in [t0, t1] where f crosses `level`, f(t0) = f0 and f(t1) = f1
/// lying on opposite sides. A false-position step (the linear guess) and a
/// bisection step alternate, so the bracket at least halves every two
/// evaluations, until it is narrower than `tolerance`.
double refine_crossing(const std::function<double(double)>& f, double t0, double f0, double t1, double f1,
                       double level, double tolerance);

}  // namespace hexray
