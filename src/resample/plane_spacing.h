#pragma once
// Where the planes of a splat's rectangular grid lie along one axis (M §4.4).
//
// constant  planes from min to max at (max − min)/(n − 1), as OutputBox.
// variable  M's data-driven spacing: bins = n/2 equal bins over [min, max];
//           the unique coordinates falling in each bin are counted (bin b
//           holds min + b·w ≤ c < min + (b+1)·w, the last bin also max);
//           a bin with bp of the tp unique coordinates gets
//               np = floor(bp/tp · n + 0.5)            (M's eq. 1)
//           planes, placed evenly from the bin's lower end up to, but not
//           including, its upper end. The total can differ from n by the
//           rounding, and the last plane falls short of max (and the first
//           of min, when the first bin is empty): force_range (M's `-f`)
//           adds planes at min and max where they are missing.

#include <cstddef>
#include <span>
#include <vector>

namespace hexray {

/// n planes from min to max (n ≥ 1; min < max unless n == 1).
std::vector<double> constant_planes(double min, double max, std::size_t n);

/// M's variable spacing of the coordinates `coords` (all in [min, max];
/// others are ignored) for a request of n planes. min == max gives the one
/// plane at min. Strictly increasing, never empty.
std::vector<double> variable_planes(std::span<const double> coords, double min, double max, std::size_t n,
                                    bool force_range);

}  // namespace hexray
