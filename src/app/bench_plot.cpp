#include "app/bench_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/image_codec.h"
#include "io/legend.h"  // default_legend_font

namespace hexray {
namespace {

constexpr int kPanelWidth = 640, kPanelHeight = 520;
constexpr int kMarginLeft = 78, kMarginRight = 30, kMarginTop = 36, kMarginBottom = 56;
constexpr int kLegendRow = 24, kLegendHeight = 2 * kLegendRow + 8;
const glm::vec4 kInk{0.0f, 0.0f, 0.0f, 1.0f};
const glm::vec4 kGrid{0.82f, 0.82f, 0.82f, 1.0f};

// Distinct colours (linear), one per series; they repeat past twelve.
glm::vec4 series_color(int series) {
    static const glm::vec4 colors[] = {{0.80f, 0.05f, 0.05f, 1}, {0.95f, 0.45f, 0.0f, 1}, {0.05f, 0.25f, 0.80f, 1},
                                       {0.0f, 0.55f, 0.15f, 1},  {0.55f, 0.0f, 0.60f, 1}, {0.0f, 0.55f, 0.60f, 1},
                                       {0.35f, 0.35f, 0.35f, 1}, {0.55f, 0.80f, 0.05f, 1}, {0.05f, 0.05f, 0.05f, 1},
                                       {1.0f, 0.35f, 0.65f, 1},  {0.40f, 0.20f, 0.05f, 1}, {0.45f, 0.75f, 1.0f, 1}};
    return colors[static_cast<std::size_t>(series) % std::size(colors)];
}

void fill(Image& image, int x0, int y0, int w, int h, const glm::vec4& color) {
    for (int y = std::max(0, y0); y < std::min(image.height(), y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width(), x0 + w); ++x) image.at(x, y) = color;
}

// Text through the lettering module (FreeType), DejaVu Sans; silently nothing
// where the module or the font is missing: the plot stays readable by its marks.
class Text {
public:
    explicit Text(Image& image) : image_(image) {
        try {
            codec_ = &text_codec();
        } catch (const std::exception&) {
            codec_ = nullptr;
        }
        style_.font = default_legend_font();
        for (int c = 0; c < 4; ++c) style_.color[c] = kInk[c];
    }
    void draw(int x, int y, const std::string& text, int size, TextAlignX ax, TextAlignY ay,
              const glm::vec4& color = kInk) {
        if (!codec_) return;
        style_.size = size;
        style_.align_x = ax;
        style_.align_y = ay;
        for (int c = 0; c < 4; ++c) style_.color[c] = color[c];
        if (!codec_->draw_text(image_, x, y, text, style_)) codec_ = nullptr;
    }

private:
    Image& image_;
    const ImageCodec* codec_ = nullptr;
    TextStyle style_;
};

struct Box {
    int x0, y0, x1, y1;
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

void draw_axes(Image& image, Text& text, const LogAxis& x, const LogAxis& y, int left, int top) {
    const int x0 = static_cast<int>(x.pixel_lo), x1 = static_cast<int>(x.pixel_hi);
    const int y0 = static_cast<int>(y.pixel_lo), y1 = static_cast<int>(y.pixel_hi);
    for (double t : x.ticks()) fill(image, static_cast<int>(std::lround(x.to_pixel(t))), y1, 1, y0 - y1, kGrid);
    for (double t : y.ticks()) fill(image, x0, static_cast<int>(std::lround(y.to_pixel(t))), x1 - x0, 1, kGrid);
    fill(image, x0, y1, 1, y0 - y1 + 1, kInk);  // the axes
    fill(image, x0, y0, x1 - x0 + 1, 1, kInk);
    for (double t : x.ticks()) fill(image, static_cast<int>(std::lround(x.to_pixel(t))), y0, 1, 5, kInk);
    for (double t : y.ticks()) fill(image, x0 - 5, static_cast<int>(std::lround(y.to_pixel(t))), 5, 1, kInk);
    for (double t : x.decades())
        text.draw(static_cast<int>(std::lround(x.to_pixel(t))), y0 + 8, decade_label(t), 13, TextAlignX::center,
                  TextAlignY::top);
    for (double t : y.decades())
        text.draw(x0 - 8, static_cast<int>(std::lround(y.to_pixel(t))), decade_label(t), 13, TextAlignX::right,
                  TextAlignY::center);
    (void)left, (void)top;
}

// Right of the mark, else left, above or below: the first place that
// overlaps no label drawn before (a label is left out where none is free).
void draw_points(Image& image, Text& text, const PlotPanel& panel, const LogAxis& x, const LogAxis& y) {
    std::vector<Box> taken;
    for (const PlotPoint& p : panel.points) {
        const int px = static_cast<int>(std::lround(x.to_pixel(p.x))), py = static_cast<int>(std::lround(y.to_pixel(p.y)));
        fill(image, px - 4, py - 4, 9, 9, kInk);
        fill(image, px - 3, py - 3, 7, 7, series_color(p.series));
        taken.push_back({px - 4, py - 4, px + 5, py + 5});
    }
    for (const PlotPoint& p : panel.points) {
        const int px = static_cast<int>(std::lround(x.to_pixel(p.x))), py = static_cast<int>(std::lround(y.to_pixel(p.y)));
        const int w = static_cast<int>(p.label.size()) * 7 + 2, h = 14;
        const Box options[] = {{px + 7, py - h / 2, px + 7 + w, py + h / 2}, {px - 7 - w, py - h / 2, px - 7, py + h / 2},
                               {px - w / 2, py - 7 - h, px + w / 2, py - 7}, {px - w / 2, py + 7, px + w / 2, py + 7 + h}};
        for (const Box& b : options) {
            if (b.x0 < x.pixel_lo || b.x1 > x.pixel_hi || b.y0 < y.pixel_hi || b.y1 > y.pixel_lo) continue;
            if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b); })) continue;
            text.draw(b.x0, (b.y0 + b.y1) / 2, p.label, 12, TextAlignX::left, TextAlignY::center,
                      series_color(p.series) * glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
            taken.push_back(b);
            break;
        }
    }
}

void axis_range(const std::vector<PlotPanel>& panels, double PlotPoint::*member, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const PlotPanel& panel : panels)
        for (const PlotPoint& p : panel.points)
            if (p.*member > 0.0 && std::isfinite(p.*member)) lo = std::min(lo, p.*member), hi = std::max(hi, p.*member);
    if (!(lo <= hi)) lo = 1.0, hi = 10.0;
}

}  // namespace

double LogAxis::to_pixel(double value) const {
    if (!(value > 0.0)) return pixel_lo;
    const double f = (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return pixel_lo + f * (pixel_hi - pixel_lo);
}

LogAxis LogAxis::covering(double min, double max, double pixel_lo, double pixel_hi) {
    double lo = std::floor(std::log10(min)), hi = std::ceil(std::log10(max));
    if (hi <= lo) hi = lo + 1.0;
    return {std::pow(10.0, lo), std::pow(10.0, hi), pixel_lo, pixel_hi};
}

std::vector<double> LogAxis::decades() const {
    std::vector<double> out;
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
        const double v = std::pow(10.0, e);
        if (v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9)) out.push_back(v);
    }
    return out;
}

std::vector<double> LogAxis::ticks() const {
    std::vector<double> out;
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, e);
            if (v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9)) out.push_back(v);
        }
    return out;
}

std::string decade_label(double value) {
    const int e = static_cast<int>(std::lround(std::log10(value)));
    char buffer[32];
    if (e >= -2 && e <= 3) std::snprintf(buffer, sizeof buffer, "%g", std::pow(10.0, e));
    else std::snprintf(buffer, sizeof buffer, "1e%+03d", e);
    return buffer;
}

Image tradeoff_plot(const std::vector<PlotPanel>& panels, const std::vector<std::string>& series,
                    const std::string& x_title, const std::string& y_title) {
    const int n = std::max<int>(1, static_cast<int>(panels.size()));
    Image image(kPanelWidth * n, kPanelHeight + kLegendHeight);
    fill(image, 0, 0, image.width(), image.height(), glm::vec4(1.0f));
    Text text(image);
    // One scale for every panel, so the datasets compare at a glance too.
    double xlo, xhi, ylo, yhi;
    axis_range(panels, &PlotPoint::x, xlo, xhi);
    axis_range(panels, &PlotPoint::y, ylo, yhi);
    for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
        const int left = i * kPanelWidth;
        const LogAxis x = LogAxis::covering(xlo, xhi, left + kMarginLeft, left + kPanelWidth - kMarginRight);
        const LogAxis y = LogAxis::covering(ylo, yhi, kPanelHeight - kMarginBottom, kMarginTop);
        draw_axes(image, text, x, y, left, 0);
        draw_points(image, text, panels[static_cast<std::size_t>(i)], x, y);
        text.draw(left + kPanelWidth / 2, 10, panels[static_cast<std::size_t>(i)].title, 16, TextAlignX::center,
                  TextAlignY::top);
        text.draw((static_cast<int>(x.pixel_lo) + static_cast<int>(x.pixel_hi)) / 2, kPanelHeight - 22, x_title, 14,
                  TextAlignX::center, TextAlignY::top);
        text.draw(left + 6, kMarginTop - 14, y_title, 14, TextAlignX::left, TextAlignY::center);
    }
    // The legend in rows below the panels, a new row where the next name would not fit.
    int lx = 20, ly = kPanelHeight + kLegendRow / 2 + 4;
    for (int s = 0; s < static_cast<int>(series.size()); ++s) {
        const int width = 30 + static_cast<int>(series[static_cast<std::size_t>(s)].size()) * 8;
        if (lx > 20 && lx + width > image.width()) lx = 20, ly += kLegendRow;
        fill(image, lx - 1, ly - 5, 11, 11, kInk);
        fill(image, lx, ly - 4, 9, 9, series_color(s));
        text.draw(lx + 16, ly, series[static_cast<std::size_t>(s)], 14, TextAlignX::left, TextAlignY::center);
        lx += width;
    }
    return image;
}

}  // namespace hexray
