#include "io/legend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "io/image_codec.h"

namespace hexray {
namespace {

constexpr int smallest_labelled_image = 64;
constexpr glm::vec4 label_color{1.0f, 1.0f, 1.0f, 1.0f};

int font_size_for(const LegendLayout& layout) { return std::clamp(layout.bar_height / 16, 10, 48); }
int tick_length_for(const LegendLayout& layout) { return std::max(2, layout.bar_width / 2); }

/// The fraction of the way up the bar of tick `tick` of `ticks`.
double tick_fraction(int tick, int ticks) {
    return ticks == 1 ? 0.5 : static_cast<double>(tick) / (ticks - 1);
}

int tick_row(const LegendLayout& layout, double fraction) {
    return layout.bar_bottom() - static_cast<int>(std::lround(fraction * (layout.bar_height - 1)));
}

std::string format_value(double value, double domain_span) {
    // A tick at zero computed as lo + f * (hi - lo) can come out as 1e-17.
    if (std::abs(value) <= 1e-9 * std::abs(domain_span)) value = 0.0;
    std::array<char, 32> text{};
    std::snprintf(text.data(), text.size(), "%.4g", value);
    return text.data();
}

void draw_bar(Image& image, const LegendLayout& layout, const TransferFunction& transfer) {
    for (int y = layout.bar_top; y <= layout.bar_bottom(); ++y) {
        const glm::vec4 color(glm::vec3(transfer.color(legend_bar_value(layout, transfer, y))), 1.0f);
        for (int x = layout.bar_left; x < layout.bar_left + layout.bar_width; ++x) image.at(x, y) = color;
    }
}

void draw_tick_marks(Image& image, const LegendLayout& layout, int ticks) {
    const int length = tick_length_for(layout);
    for (int tick = 0; tick < ticks; ++tick) {
        const int y = tick_row(layout, tick_fraction(tick, ticks));
        for (int x = std::max(0, layout.bar_left - length); x < layout.bar_left; ++x)
            image.at(x, y) = label_color;
    }
}

/// Draws into the image's own pixels; false when the text cannot be drawn,
/// e.g. for a missing font.
class TextPainter {
public:
    TextPainter(Image& image, std::string font, int font_size) : image_(image), codec_(image_codec()) {
        style_.font = std::move(font);
        style_.size = font_size;
        for (int c = 0; c < 4; ++c) style_.color[c] = label_color[c];
        style_.shadow = 1;  // a dark halo keeps white text legible on a white background
    }

    bool draw(int x, int y, const std::string& text, TextAlignX align_x, TextAlignY align_y) {
        style_.align_x = align_x;
        style_.align_y = align_y;
        return codec_.draw_text(image_, x, y, text, style_);
    }

private:
    Image& image_;
    const ImageCodec& codec_;
    TextStyle style_;
};

void draw_labels(Image& image, const LegendLayout& layout, const TransferFunction& transfer,
                 const LegendOptions& options) {
    const std::string font = options.font.empty() ? default_legend_font() : options.font;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(font, ec)) return;
    const int font_size = font_size_for(layout);
    TextPainter painter(image, font, font_size);
    const double lo = transfer.domain_min(), hi = transfer.domain_max();
    const int text_right = layout.bar_left - tick_length_for(layout) - 2;
    for (int tick = 0; tick < options.ticks; ++tick) {
        const double fraction = tick_fraction(tick, options.ticks);
        const double value = fraction == 1.0 ? hi : lo + fraction * (hi - lo);
        if (!painter.draw(text_right, tick_row(layout, fraction), format_value(value, hi - lo),
                          TextAlignX::right, TextAlignY::center))
            return;
    }
    // Right-aligned with the bar, far enough above it to clear the top label.
    if (!options.title.empty())
        painter.draw(layout.bar_left + layout.bar_width, layout.bar_top - font_size, options.title,
                     TextAlignX::right, TextAlignY::baseline);
}

}  // namespace

LegendLayout legend_layout(int image_width, int image_height) {
    LegendLayout layout;
    if (image_width <= 0 || image_height <= 0) return layout;
    layout.bar_height = std::max(1, static_cast<int>(std::lround(0.6 * image_height)));
    layout.bar_width = std::min(image_width, std::max(3, static_cast<int>(std::lround(0.04 * image_width))));
    const int margin = std::min(std::max(1, static_cast<int>(std::lround(0.03 * image_width))),
                                image_width - layout.bar_width);
    layout.bar_left = image_width - margin - layout.bar_width;
    layout.bar_top = (image_height - layout.bar_height) / 2;
    layout.labels = image_width >= smallest_labelled_image && image_height >= smallest_labelled_image;
    return layout;
}

double legend_bar_value(const LegendLayout& layout, const TransferFunction& transfer, int y) {
    const double lo = transfer.domain_min(), hi = transfer.domain_max();
    if (layout.bar_height <= 1) return lo;
    const int rows_up = layout.bar_bottom() - y;
    if (rows_up == layout.bar_height - 1) return hi;  // exact at the top, whatever the rounding
    return lo + (hi - lo) * static_cast<double>(rows_up) / (layout.bar_height - 1);
}

std::string default_legend_font() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

void draw_legend(Image& image, const TransferFunction& transfer, const LegendOptions& options) {
    const LegendLayout layout = legend_layout(image.width(), image.height());
    if (layout.bar_width == 0 || layout.bar_height == 0) return;
    draw_bar(image, layout, transfer);
    if (!layout.labels) return;
    draw_tick_marks(image, layout, options.ticks);
    try {
        draw_labels(image, layout, transfer, options);
    } catch (const std::exception&) {
        // Labels are a courtesy: a font or text failure leaves the bar alone.
    }
}

}  // namespace hexray
