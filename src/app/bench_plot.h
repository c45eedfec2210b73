#pragma once
// The trade-off plot: frame time (log) against image error (log), one panel
// per dataset, one labelled point per row, coloured by representation,
// drawn into an Image (written with hexray's own image writer; labels with
// the legend's font through the image codec, left out where it cannot draw).

#include <string>
#include <vector>

#include "core/image.h"

namespace hexray {

/// A logarithmic axis from `lo` to `hi` (both positive) onto pixels
/// [pixel_lo, pixel_hi] (pixel_hi may be smaller: a y axis grows upwards).
struct LogAxis {
    double lo = 1.0, hi = 10.0;
    double pixel_lo = 0.0, pixel_hi = 1.0;

    /// Values at or below zero map to pixel_lo's end (the axis's floor).
    double to_pixel(double value) const;
    /// Rounded out to whole decades around [min, max] (a single decade at least).
    static LogAxis covering(double min, double max, double pixel_lo, double pixel_hi);
    /// 1, 2 and 5 times each power of ten within [lo, hi].
    std::vector<double> ticks() const;
    /// The powers of ten within [lo, hi], the labelled ticks.
    std::vector<double> decades() const;
};

struct PlotPoint {
    double x = 0.0, y = 0.0;  // frame ms, image RMSE
    std::string label;
    int series = 0;  // an index into the plot's series names (its colour)
};

struct PlotPanel {
    std::string title;
    std::vector<PlotPoint> points;
};

/// The panels side by side, a legend of `series` below them.
Image tradeoff_plot(const std::vector<PlotPanel>& panels, const std::vector<std::string>& series,
                    const std::string& x_title, const std::string& y_title);

/// "1e-3", "0.01", "100", "1e+04": a tick label for a power of ten.
std::string decade_label(double value);

}  // namespace hexray
