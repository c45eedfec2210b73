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

constexpr int kSmallestLabelledImage = 64;
// DejaVu Sans' digits advance 0.636 em; a little more for a safe estimate.
constexpr double kCharWidthEm = 0.66;

int round_int(double v) { return static_cast<int>(std::lround(v)); }

/// The bar's pixel (row or column) at a fraction of its length from the low end.
int bar_pixel(const LegendLayout& layout, double fraction) {
    if (layout.vertical) return layout.bar.bottom() - 1 - round_int(fraction * (layout.bar.height - 1));
    return layout.bar.x + round_int(fraction * (layout.bar.width - 1));
}

std::string format_with(double value, int significant_digits) {
    std::array<char, 32> text{};
    std::snprintf(text.data(), text.size(), "%.*g", significant_digits, value);
    return text.data();
}

/// 1, 2 or 5 × 10^k nearest a raw step (Heckbert's rounded rule); 0 where
/// there is no range to step through.
double round_step(double lo, double hi, int ticks) {
    if (ticks < 2 || !(hi > lo) || !std::isfinite(hi - lo)) return 0.0;
    const double raw = (hi - lo) / (ticks - 1);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * magnitude;
}

/// A value's fraction of the way from lo to hi.
double fraction_of(double value, double lo, double hi) { return hi > lo ? (value - lo) / (hi - lo) : 0.5; }

struct Candidate {
    double value;
    double fraction;
    std::string label;
};

/// Every tick before crowded labels are left out: the ends first (they are
/// never left out), then the round numbers from low to high.
std::vector<Candidate> candidate_ticks(const TransferFunction& transfer, int ticks) {
    const double lo = transfer.color_domain_min(), hi = transfer.color_domain_max();
    if (ticks <= 0) return {};
    if (ticks == 1 || !(hi > lo)) {
        const double middle = hi > lo ? lo + 0.5 * (hi - lo) : lo;
        return {{middle, 0.5, format_with(middle, 4)}};
    }
    std::vector<Candidate> out{{lo, 0.0, format_with(lo, 4)}, {hi, 1.0, format_with(hi, 4)}};
    const double step = round_step(lo, hi, ticks);
    const double largest = std::max(std::abs(lo), std::abs(hi));
    const int digits = std::clamp(static_cast<int>(std::floor(std::log10(largest)) - std::floor(std::log10(step))) + 1, 1, 15);
    for (double v : round_values_between(lo, hi, ticks)) out.push_back({v, fraction_of(v, lo, hi), format_with(v, digits)});
    return out;
}

/// Whether two labels at these pixels along the bar would touch.
bool labels_touch(const LegendLayout& layout, int a_pixel, std::size_t a_chars, int b_pixel, std::size_t b_chars) {
    const int f = layout.font_size;
    const double apart = std::abs(a_pixel - b_pixel);
    if (layout.vertical) return apart < 1.15 * f;
    return apart < 0.5 * kCharWidthEm * f * static_cast<double>(a_chars + b_chars) + 0.5 * f;
}

void fill(Image& image, const PixelRect& r, const glm::vec4& color) {
    for (int y = std::max(0, r.y); y < std::min(image.height(), r.bottom()); ++y)
        for (int x = std::max(0, r.x); x < std::min(image.width(), r.right()); ++x) image.at(x, y) = color;
}

void draw_panel(Image& image, const LegendLayout& layout, const LegendColors& colors) {
    const PixelRect& p = layout.panel;
    const glm::vec4 edge = 0.7f * colors.panel + 0.3f * colors.ink;
    fill(image, p, edge);
    fill(image, {p.x + 1, p.y + 1, p.width - 2, p.height - 2}, colors.panel);
}

void draw_bar(Image& image, const LegendLayout& layout, const TransferFunction& transfer) {
    const PixelRect& b = layout.bar;
    for (int y = b.y; y < b.bottom(); ++y)
        for (int x = b.x; x < b.right(); ++x) {
            const double value = legend_bar_value(layout, transfer, layout.vertical ? y : x);
            if (x >= 0 && y >= 0 && x < image.width() && y < image.height())
                image.at(x, y) = glm::vec4(glm::vec3(transfer.color(value)), 1.0f);
        }
}

void draw_tick_marks(Image& image, const LegendLayout& layout, const std::vector<LegendTick>& ticks,
                     const glm::vec4& ink) {
    for (const LegendTick& tick : ticks) {
        if (layout.vertical) fill(image, {layout.bar.right(), tick.pixel, layout.tick_length, 1}, ink);
        else fill(image, {tick.pixel, layout.bar.bottom(), 1, layout.tick_length}, ink);
    }
}

/// Draws into the image's own pixels; false when the text cannot be drawn,
/// e.g. for a missing font.
class TextPainter {
public:
    TextPainter(Image& image, std::string font, int font_size, const glm::vec4& ink)
        : image_(image), codec_(text_codec()) {
        style_.font = std::move(font);
        style_.size = font_size;
        for (int c = 0; c < 4; ++c) style_.color[c] = ink[c];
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

void draw_labels(Image& image, const LegendLayout& layout, const std::vector<LegendTick>& ticks,
                 const LegendOptions& options, const glm::vec4& ink) {
    const std::string font = options.font.empty() ? default_legend_font() : options.font;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(font, ec)) return;
    TextPainter painter(image, font, layout.font_size, ink);
    const int gap = std::max(1, layout.font_size / 4);
    for (const LegendTick& tick : ticks) {
        const bool drawn = layout.vertical
                               ? painter.draw(layout.bar.right() + layout.tick_length + gap, tick.pixel, tick.label,
                                              TextAlignX::left, TextAlignY::center)
                               : painter.draw(tick.pixel, layout.bar.bottom() + layout.tick_length + gap, tick.label,
                                              TextAlignX::center, TextAlignY::top);
        if (!drawn) return;
    }
    if (options.title.empty()) return;
    // Above the bar: at the panel's left edge (vertical), centred (horizontal).
    const int baseline = layout.bar.y - (layout.vertical ? layout.font_size : layout.font_size / 3);
    if (layout.vertical)
        painter.draw(layout.bar.x, baseline, options.title, TextAlignX::left, TextAlignY::baseline);
    else
        painter.draw(layout.bar.x + layout.bar.width / 2, baseline, options.title, TextAlignX::center,
                     TextAlignY::baseline);
}

int longest_label(const TransferFunction& transfer, int ticks) {
    std::size_t longest = 1;
    for (const Candidate& c : candidate_ticks(transfer, ticks)) longest = std::max(longest, c.label.size());
    return static_cast<int>(longest);
}

}  // namespace

std::optional<LegendPosition> parse_legend_position(std::string_view name) {
    if (name == "right") return LegendPosition::right;
    if (name == "left") return LegendPosition::left;
    if (name == "top") return LegendPosition::top;
    if (name == "bottom") return LegendPosition::bottom;
    return std::nullopt;
}

LegendLayout legend_layout(int w, int h, const LegendOptions& options, int label_chars) {
    LegendLayout l;
    if (w <= 0 || h <= 0) return l;
    l.vertical = options.position == LegendPosition::right || options.position == LegendPosition::left;
    l.labels = w >= kSmallestLabelledImage && h >= kSmallestLabelledImage;
    l.font_size = l.labels ? std::clamp(round_int(std::min(w, h) / 32.0), 10, 40) : 0;
    const int f = l.font_size;
    const int pad = l.labels ? std::max(2, round_int(0.6 * f)) : 1;
    const int thickness = l.labels ? round_int(1.2 * f) : std::max(3, round_int(0.04 * std::min(w, h)));
    l.tick_length = l.labels ? std::max(2, round_int(0.35 * f)) : 0;
    l.margin = l.labels ? pad : 1;
    const int label_w = l.labels ? round_int(std::ceil(kCharWidthEm * f * std::max(1, label_chars))) : 0;
    const int label_room = l.labels ? l.tick_length + std::max(1, f / 4) + label_w : 0;
    const int title_h = l.labels && !options.title.empty() ? round_int(1.6 * f) : 0;
    const int title_w = title_h ? round_int(kCharWidthEm * f * static_cast<double>(options.title.size())) : 0;
    const double size = std::clamp(options.size, 0.0, 1.0);
    if (l.vertical) {
        const int room = h - 2 * l.margin - 2 * pad - title_h - f;
        l.bar = {0, 0, thickness, std::clamp(round_int(size * h), 1, std::max(1, room))};
        l.panel.width = std::min(w, std::max(2 * pad + thickness + label_room, 2 * pad + title_w));
        l.panel.height = std::min(h, 2 * pad + title_h + f + l.bar.height);
        l.panel.x = std::max(0, options.position == LegendPosition::right ? w - l.margin - l.panel.width : l.margin);
        l.panel.y = std::max(0, (h - l.panel.height) / 2);
        l.bar.x = l.panel.x + pad;
        l.bar.y = l.panel.y + pad + title_h + f / 2;
    } else {
        const int room = w - 2 * l.margin - 2 * pad - label_w;
        l.bar = {0, 0, std::clamp(round_int(size * w), 1, std::max(1, room)), thickness};
        l.panel.width = std::min(w, std::max(2 * pad + label_w + l.bar.width, 2 * pad + title_w));
        l.panel.height = std::min(h, 2 * pad + title_h + thickness + label_room - label_w + (l.labels ? f : 0));
        l.panel.x = std::max(0, (w - l.panel.width) / 2);
        l.panel.y = std::max(0, options.position == LegendPosition::top ? l.margin : h - l.margin - l.panel.height);
        l.bar.x = l.panel.x + (l.panel.width - l.bar.width) / 2;
        l.bar.y = l.panel.y + pad + title_h;
    }
    return l;
}

LegendLayout legend_layout(int w, int h, const LegendOptions& options, const TransferFunction& transfer) {
    return legend_layout(w, h, options, longest_label(transfer, options.ticks));
}

ScreenRegion legend_free_region(const LegendLayout& l, int w, int h) {
    ScreenRegion r{0.0, 0.0, double(w), double(h)};
    if (l.panel.width == 0 || l.panel.height == 0) return r;
    if (l.vertical && l.panel.x > w / 2) r.x1 = std::max(1, l.panel.x - l.margin);
    else if (l.vertical) r.x0 = std::min(w - 1, l.panel.right() + l.margin);
    else if (l.panel.y > h / 2) r.y1 = std::max(1, l.panel.y - l.margin);
    else r.y0 = std::min(h - 1, l.panel.bottom() + l.margin);
    return r;
}

double legend_bar_value(const LegendLayout& layout, const TransferFunction& transfer, int along) {
    const double lo = transfer.color_domain_min(), hi = transfer.color_domain_max();
    const int length = layout.vertical ? layout.bar.height : layout.bar.width;
    if (length <= 1) return lo;
    const int from_low = layout.vertical ? layout.bar.bottom() - 1 - along : along - layout.bar.x;
    if (from_low == length - 1) return hi;  // exact at the top, whatever the rounding
    return lo + (hi - lo) * static_cast<double>(from_low) / (length - 1);
}

std::vector<double> round_values_between(double lo, double hi, int ticks) {
    const double step = round_step(lo, hi, ticks);
    if (step == 0.0) return {};
    std::vector<double> values;
    // Multiples k·step, not a running sum, so 0.3 is 3 × 0.1 and zero is exact.
    for (double k = std::ceil(lo / step); k * step < hi; ++k)
        if (k * step > lo) values.push_back(k * step);
    return values;
}

std::vector<LegendTick> legend_ticks(const LegendLayout& layout, const TransferFunction& transfer, int ticks) {
    if (!layout.labels) return {};
    std::vector<LegendTick> kept;
    for (Candidate& c : candidate_ticks(transfer, ticks)) {
        const int pixel = bar_pixel(layout, c.fraction);
        const bool crowded = std::any_of(kept.begin(), kept.end(), [&](const LegendTick& k) {
            return labels_touch(layout, pixel, c.label.size(), k.pixel, k.label.size());
        });
        if (!crowded) kept.push_back({c.value, std::move(c.label), pixel});
    }
    return kept;
}

LegendColors legend_colors(const glm::dvec3& background) {
    const double luminance = glm::dot(background, glm::dvec3(0.2126, 0.7152, 0.0722));  // linear Rec. 709
    if (luminance > 0.25) return {{0.82f, 0.82f, 0.82f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}};
    return {{0.012f, 0.013f, 0.016f, 1.0f}, {1.0f, 1.0f, 1.0f, 1.0f}};
}

std::string default_legend_font() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

void draw_legend(Image& image, const TransferFunction& transfer, const LegendOptions& options) {
    const LegendLayout layout = legend_layout(image.width(), image.height(), options, transfer);
    if (layout.bar.width == 0 || layout.bar.height == 0) return;
    const LegendColors colors = legend_colors(options.background);
    draw_panel(image, layout, colors);
    draw_bar(image, layout, transfer);
    if (!layout.labels) return;
    const std::vector<LegendTick> ticks = legend_ticks(layout, transfer, options.ticks);
    draw_tick_marks(image, layout, ticks, colors.ink);
    try {
        draw_labels(image, layout, ticks, options, colors.ink);
    } catch (const std::exception&) {
        // Labels are a courtesy: a font or text failure leaves the bar alone.
    }
}

}  // namespace hexray
