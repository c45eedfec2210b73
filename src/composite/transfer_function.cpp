#include "composite/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hexray {
namespace {

// Enough entries that the closest two control points are at least 4 table
// intervals apart,
// so a narrow shell (M's Table 3) survives tabulation; bounded for memory.
constexpr std::size_t kMinTableSize = 4096;
constexpr std::size_t kMaxTableSize = 1u << 20;

template <typename Point, typename Value>
Value piecewise_linear(const std::vector<Point>& points, double v, Value Point::*member) {
    if (v <= points.front().value) return points.front().*member;
    if (v >= points.back().value) return points.back().*member;
    const auto hi = std::upper_bound(points.begin(), points.end(), v,
                                     [](double x, const Point& p) { return x < p.value; });
    const auto lo = hi - 1;
    const double span = hi->value - lo->value;
    if (span <= 0.0) return (*hi).*member;  // a step
    const double f = (v - lo->value) / span;
    return (*lo).*member + f * ((*hi).*member - (*lo).*member);
}

// The linear function of the piece holding `inside`, at `v`.
template <typename Point, typename Value>
Value on_piece(const std::vector<Point>& points, double v, double inside, Value Point::*member) {
    if (inside <= points.front().value) return points.front().*member;
    if (inside >= points.back().value) return points.back().*member;
    const auto hi = std::upper_bound(points.begin(), points.end(), inside,
                                     [](double x, const Point& p) { return x < p.value; });
    const auto lo = hi - 1;
    const double span = hi->value - lo->value;
    if (span <= 0.0) return (*hi).*member;
    const double f = (v - lo->value) / span;
    return (*lo).*member + f * ((*hi).*member - (*lo).*member);
}

// on_piece at two values with one search: the same arithmetic for each.
template <typename Point, typename Value>
std::array<Value, 2> on_piece(const std::vector<Point>& points, double a, double b, double inside,
                              Value Point::*member) {
    if (inside <= points.front().value) return {points.front().*member, points.front().*member};
    if (inside >= points.back().value) return {points.back().*member, points.back().*member};
    const auto hi = std::upper_bound(points.begin(), points.end(), inside,
                                     [](double x, const Point& p) { return x < p.value; });
    const auto lo = hi - 1;
    const double span = hi->value - lo->value;
    if (span <= 0.0) return {(*hi).*member, (*hi).*member};
    const double fa = (a - lo->value) / span, fb = (b - lo->value) / span;
    return {(*lo).*member + fa * ((*hi).*member - (*lo).*member), (*lo).*member + fb * ((*hi).*member - (*lo).*member)};
}

template <typename Point>
void sort_and_check(std::vector<Point>& points, const char* what) {
    if (points.empty()) throw std::invalid_argument(std::string(what) + " has no control points");
    for (const Point& p : points)
        if (!std::isfinite(p.value)) throw std::invalid_argument(std::string(what) + " has a value that is not finite");
    std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.value < b.value; });
}

}  // namespace

TransferFunction::TransferFunction(std::vector<ColorPoint> colors, std::vector<OpacityPoint> opacities,
                                   double opacity_unit)
    : color_points_(std::move(colors)), opacity_points_(std::move(opacities)), opacity_unit_(opacity_unit) {
    sort_and_check(color_points_, "the colour map");
    sort_and_check(opacity_points_, "the opacity map");
    for (const auto& p : opacity_points_)
        if (!(p.opacity >= 0.0 && p.opacity <= 1.0)) throw std::invalid_argument("an opacity lies outside [0, 1]");
    if (!(opacity_unit > 0.0 && std::isfinite(opacity_unit)))
        throw std::invalid_argument("opacity_unit must be a positive length");
    build_tables();
}

TransferFunction TransferFunction::paper(double lo, double hi, double opacity_unit) {
    if (!(hi > lo)) throw std::invalid_argument("the range must have hi > lo");
    const double mid = 0.5 * (lo + hi);
    return TransferFunction({{lo, {0.0, 1.0, 0.0}}, {mid, {0.0, 0.0, 1.0}}, {hi, {1.0, 0.0, 0.0}}},
                            {{lo, 0.0}, {hi, 1.0}}, opacity_unit);
}

TransferFunction TransferFunction::with_color_map(const TransferFunction& opacity_from, std::vector<ColorPoint> colors) {
    TransferFunction out = opacity_from;
    out.color_points_ = std::move(colors);
    sort_and_check(out.color_points_, "the colour map");
    out.colors_a_second_field_ = true;
    out.build_tables();
    return out;
}

namespace {
// Lowest and highest value of `points`, widened to a unit when they are one.
template <typename Point>
std::pair<double, double> span_of(const std::vector<Point>& points) {
    const double lo = points.front().value, hi = points.back().value;
    return {lo, hi > lo ? hi : lo + 1.0};
}
}  // namespace

// The colour and opacity tables each span their own map's control points
// (the maps are constant beyond them). Without a second colour field the
// maps share one domain, the union, for resolution and steepness.
void TransferFunction::build_tables() {
    const auto [clo, chi] = span_of(color_points_);
    const auto [olo, ohi] = span_of(opacity_points_);
    color_min_ = clo, color_max_ = chi;
    domain_min_ = colors_a_second_field_ ? olo : std::min(color_points_.front().value, opacity_points_.front().value);
    domain_max_ = colors_a_second_field_ ? opacity_points_.back().value
                                         : std::max(color_points_.back().value, opacity_points_.back().value);
    if (!(domain_max_ > domain_min_)) domain_max_ = domain_min_ + 1.0;
    double closest = domain_max_ - domain_min_;
    auto gaps = [&](const auto& points) {
        for (std::size_t i = 1; i < points.size(); ++i)
            if (points[i].value > points[i - 1].value) closest = std::min(closest, points[i].value - points[i - 1].value);
    };
    if (!colors_a_second_field_) gaps(color_points_);
    gaps(opacity_points_);
    value_resolution_ = closest;
    breaks_.clear();
    if (!colors_a_second_field_)
        for (const auto& p : color_points_) breaks_.push_back(p.value);
    for (const auto& p : opacity_points_) breaks_.push_back(p.value);
    std::sort(breaks_.begin(), breaks_.end());
    const double wanted = std::ceil(4.0 * (domain_max_ - domain_min_) / closest) + 1.0;  // intervals + 1 entries
    const std::size_t size = std::clamp(static_cast<std::size_t>(std::min(wanted, double(kMaxTableSize))),
                                        kMinTableSize, kMaxTableSize);
    color_span_ = colors_a_second_field_ ? Table{clo, chi} : Table{domain_min_, domain_max_};
    opacity_span_ = colors_a_second_field_ ? Table{olo, ohi} : Table{domain_min_, domain_max_};
    color_table_.resize(size);
    opacity_table_.resize(size);
    const auto at = [&](const Table& t, std::size_t i) {
        return t.lo + (t.hi - t.lo) * static_cast<double>(i) / static_cast<double>(size - 1);
    };
    for (std::size_t i = 0; i < size; ++i) {
        color_table_[i] = piecewise_linear(color_points_, at(color_span_, i), &ColorPoint::color);
        opacity_table_[i] = piecewise_linear(opacity_points_, at(opacity_span_, i), &OpacityPoint::opacity);
    }
}

double TransferFunction::Table::position(double value, std::size_t size) const {
    const double f = (value - lo) / (hi - lo);
    return std::clamp(f, 0.0, 1.0) * static_cast<double>(size - 1);
}

glm::dvec3 TransferFunction::color(double value) const {
    const double p = color_span_.position(value, color_table_.size());
    const auto i = std::min(static_cast<std::size_t>(p), color_table_.size() - 2);
    const double f = p - static_cast<double>(i);
    return color_table_[i] + f * (color_table_[i + 1] - color_table_[i]);
}

double TransferFunction::opacity(double value) const {
    const double p = opacity_span_.position(value, opacity_table_.size());
    const auto i = std::min(static_cast<std::size_t>(p), opacity_table_.size() - 2);
    const double f = p - static_cast<double>(i);
    return opacity_table_[i] + f * (opacity_table_[i + 1] - opacity_table_[i]);
}

double TransferFunction::opacity_for_length(double value, double length) const {
    const double a = opacity(value);
    if (a <= 0.0 || length <= 0.0) return 0.0;
    if (a >= 1.0) return 1.0;
    return 1.0 - std::pow(1.0 - a, length / opacity_unit_);
}

glm::dvec3 TransferFunction::color_on_piece(double value, double inside) const {
    return on_piece(color_points_, value, inside, &ColorPoint::color);
}

double TransferFunction::opacity_on_piece(double value, double inside) const {
    return on_piece(opacity_points_, value, inside, &OpacityPoint::opacity);
}

std::array<glm::dvec3, 2> TransferFunction::color_on_piece(double a, double b, double inside) const {
    return on_piece(color_points_, a, b, inside, &ColorPoint::color);
}

std::array<double, 2> TransferFunction::opacity_on_piece(double a, double b, double inside) const {
    return on_piece(opacity_points_, a, b, inside, &OpacityPoint::opacity);
}

void TransferFunction::control_values_between(double lo, double hi, std::vector<double>& out) const {
    out.clear();
    for (auto it = std::upper_bound(breaks_.begin(), breaks_.end(), lo); it != breaks_.end() && *it < hi; ++it)
        out.push_back(*it);
}

bool TransferFunction::has_control_value_between(double lo, double hi) const {
    const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), lo);
    return it != breaks_.end() && *it < hi;
}

double TransferFunction::steepest_change() const {
    double steepest = 0.0;
    const auto change = [&](double domain, double dv, double d) {
        d = std::abs(d);
        if (d == 0.0) return;
        steepest = std::max(steepest, dv > 0.0 ? d * domain / dv : std::numeric_limits<double>::infinity());
    };
    for (std::size_t i = 1; i < opacity_points_.size(); ++i)
        change(domain_max_ - domain_min_, opacity_points_[i].value - opacity_points_[i - 1].value,
               opacity_points_[i].opacity - opacity_points_[i - 1].opacity);
    // A second field's colours change over that field's own domain.
    const double color_domain = colors_a_second_field_ ? color_max_ - color_min_ : domain_max_ - domain_min_;
    for (std::size_t i = 1; i < color_points_.size(); ++i) {
        const glm::dvec3 d = color_points_[i].color - color_points_[i - 1].color;
        change(color_domain, color_points_[i].value - color_points_[i - 1].value,
               std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}));
    }
    return steepest;
}

double TransferFunction::max_opacity(double lo, double hi) const {
    // The map is piecewise linear, so its largest value over [lo, hi] is at
    // an end or a control point inside: a binary search and the few points
    // between, not every table entry of the range (the integrator asks once
    // for every cell a ray crosses). The ends are taken from the table, as
    // samples are, and by the map, so the answer is never below the table
    // anywhere in range, and zero where the table is.
    double m = std::max({opacity(lo), opacity(hi), piecewise_linear(opacity_points_, lo, &OpacityPoint::opacity),
                         piecewise_linear(opacity_points_, hi, &OpacityPoint::opacity)});
    auto it = std::upper_bound(opacity_points_.begin(), opacity_points_.end(), lo,
                               [](double x, const OpacityPoint& p) { return x < p.value; });
    for (; it != opacity_points_.end() && it->value < hi; ++it) m = std::max(m, it->opacity);
    return m;
}

}  // namespace hexray

namespace hexray {

TransferFunction make_shell_transfer(std::vector<Shell> shells, double opacity_unit) {
    if (shells.empty()) throw std::invalid_argument("no shells given");
    std::sort(shells.begin(), shells.end(), [](const Shell& a, const Shell& b) { return a.value < b.value; });
    std::vector<ColorPoint> colors;
    std::vector<OpacityPoint> opacities;
    for (std::size_t i = 0; i < shells.size(); ++i) {
        const Shell& s = shells[i];
        if (!(s.width > 0.0)) throw std::invalid_argument("a shell's width must be positive");
        if (i > 0 && shells[i - 1].value + shells[i - 1].width >= s.value - s.width)
            throw std::invalid_argument("shells overlap");
        const double lo = s.value - s.width, hi = s.value + s.width;
        colors.push_back({lo, s.color});
        colors.push_back({hi, s.color});
        // Steps up and down at the shell's edges.
        opacities.push_back({lo, 0.0});
        opacities.push_back({lo, s.opacity});
        opacities.push_back({hi, s.opacity});
        opacities.push_back({hi, 0.0});
    }
    return TransferFunction(std::move(colors), std::move(opacities), opacity_unit);
}

}  // namespace hexray
