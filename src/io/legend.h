#pragma once
// M §6's colour legend, as ParaView's scalar bar: a colour bar on a panel of
// its own — opaque, in a colour chosen against the picture's background, with
// labels in the contrasting colour — so it reads on any background and over
// any data. The bar shows a transfer function's colour map from its lowest
// value to its highest (bottom to top, or left to right), labelled at both
// ends with the range and between them at round numbers, as ParaView's
// scalar bar does (FreeType's lettering, io/png_module/, which needs a TrueType
// font), with a title naming the field. The panel sits along one edge;
// legend_free_region is the rest of the image, where a framing camera puts
// the data (core/camera_framing.h).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "composite/transfer_function.h"
#include "core/camera_framing.h"
#include "core/image.h"

namespace hexray {

enum class LegendPosition { right, left, top, bottom };

/// "right", "left", "top", "bottom"; nullopt otherwise.
std::optional<LegendPosition> parse_legend_position(std::string_view name);
inline constexpr std::string_view kLegendPositionChoices = "\"right\", \"left\", \"top\" or \"bottom\"";

struct LegendOptions {
    std::string title;  // drawn above the bar; empty: none
    /// About how many labelled values: both ends and round numbers between
    /// (legend_ticks); 1: the middle alone; 0: none.
    int ticks = 5;
    /// A TrueType font file; empty: default_legend_font().
    std::string font;
    LegendPosition position = LegendPosition::right;
    /// The bar's length, a fraction of the image's height (right, left) or
    /// width (top, bottom), in (0, 1].
    double size = 0.5;
    /// The picture's background, which the panel's colours contrast with.
    glm::dvec3 background{0.0};
};

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    int right() const { return x + width; }    // one past the last column
    int bottom() const { return y + height; }  // one past the last row
    bool contains(int px, int py) const { return px >= x && px < right() && py >= y && py < bottom(); }
};

/// Where the panel and its bar lie, in pixels (row 0 at the top, as in Image).
struct LegendLayout {
    PixelRect panel;
    PixelRect bar;
    bool vertical = true;  // right, left: the bar runs up; top, bottom: across
    bool labels = false;   // false for images under 64 pixels either way: no room for text
    int font_size = 0;
    int tick_length = 0;
    int margin = 0;  // between the panel and the image's edge, and the panel and the data
};

/// The layout for an image of this size; `label_chars` is the longest
/// label's length (the labels' width is estimated from it). Empty (zero
/// sizes) for an empty image.
LegendLayout legend_layout(int image_width, int image_height, const LegendOptions& options, int label_chars = 6);
/// The layout for labelling `transfer` (its labels measured).
LegendLayout legend_layout(int image_width, int image_height, const LegendOptions& options,
                           const TransferFunction& transfer);

/// The part of the image beside the panel (and its margin): where the data
/// may go without being covered.
ScreenRegion legend_free_region(const LegendLayout& layout, int image_width, int image_height);

/// The value whose colour the bar shows at pixel row (vertical) or column
/// (horizontal) `along`: color_domain_min() at the bottom or left end,
/// color_domain_max() at the top or right end, linear between.
double legend_bar_value(const LegendLayout& layout, const TransferFunction& transfer, int along);

/// One labelled value of the bar.
struct LegendTick {
    double value = 0.0;
    std::string label;
    int pixel = 0;  // its row (vertical) or column (horizontal), as bar_value's `along`
};

/// The round numbers strictly inside (lo, hi) at about `ticks` − 1 equal
/// steps: multiples of a step of 1, 2 or 5 × 10^k (Heckbert's "nice
/// numbers", Graphics Gems, 1990). Empty for ticks < 2 or lo >= hi.
std::vector<double> round_values_between(double lo, double hi, int ticks);

/// The ticks `draw_legend` marks and labels: the colour domain's two ends,
/// labelled with the range to 4 significant digits, and the round numbers
/// between them with as many digits as their step needs; a round number
/// whose label would touch an end's or an earlier one's (estimated from the
/// font size) is left out. ticks = 1: the middle alone; none for images
/// too small for text.
std::vector<LegendTick> legend_ticks(const LegendLayout& layout, const TransferFunction& transfer, int ticks);

/// The panel's fill and the colour of its text and marks for a background.
struct LegendColors {
    glm::vec4 panel;
    glm::vec4 ink;
};
LegendColors legend_colors(const glm::dvec3& background);

/// DejaVu Sans where Debian's fonts-dejavu-core puts it.
std::string default_legend_font();

/// Draws the panel and bar (opaque: alpha 1) and, when the image is large
/// enough, tick marks and, if the font renders, value labels and the title.
/// Never throws for a missing or unusable font: the bar is drawn regardless.
void draw_legend(Image& image, const TransferFunction& transfer, const LegendOptions& options = {});

}  // namespace hexray
