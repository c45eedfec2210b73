#pragma once
// M §6's colour legend: a vertical bar along the right edge of the image
// showing a transfer function's colours from domain_min() at the bottom to
// domain_max() at the top, with value labels at evenly spaced ticks to its
// left (OpenImageIO's text rendering, which needs a TrueType font).

#include <string>

#include "composite/transfer_function.h"
#include "core/image.h"

namespace hexray {

struct LegendOptions {
    std::string title;  // drawn above the bar; empty: none
    int ticks = 5;      // labelled values, both ends included when 2 or more; 0: none
    /// A TrueType font file; empty: default_legend_font().
    std::string font;
};

/// Where the bar lies, in pixels (row 0 at the top, as in Image).
struct LegendLayout {
    int bar_left = 0;
    int bar_top = 0;
    int bar_width = 0;
    int bar_height = 0;
    bool labels = false;  // false for images under 64 pixels either way: no room for text

    int bar_bottom() const { return bar_top + bar_height - 1; }  // the last row of the bar
    bool contains(int x, int y) const {
        return x >= bar_left && x < bar_left + bar_width && y >= bar_top && y <= bar_bottom();
    }
};

/// The bar for an image of this size: about 60% of the height, centred
/// vertically; about 4% of the width, at least 3 pixels; a small margin from
/// the right edge. Empty (zero width and height) for an empty image.
LegendLayout legend_layout(int image_width, int image_height);

/// The value whose colour the bar shows on image row `y`: domain_min() on its
/// bottom row, domain_max() on its top row, linear between.
double legend_bar_value(const LegendLayout& layout, const TransferFunction& transfer, int y);

/// DejaVu Sans where Debian's fonts-dejavu-core puts it.
std::string default_legend_font();

/// Draws the bar (opaque: alpha 1) and, when the image is large enough, white
/// tick marks beside it and, if the font renders, value labels and the title.
/// Never throws for a missing or unusable font: the bar is drawn regardless.
void draw_legend(Image& image, const TransferFunction& transfer, const LegendOptions& options = {});

}  // namespace hexray
