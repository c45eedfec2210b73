#pragma once
// Colour and opacity transfer functions (R §3.1, after Upson and Keeler):
// tables indexed by value, built from piecewise-linear control points.
//
// The table's opacity is the opacity of a slab `opacity_unit` thick (as
// ParaView's ScalarOpacityUnitDistance); a sample standing for a length l of
// ray gets 1 − (1 − α)^(l / unit), so a uniform slab composites to the same
// pixel for any step.

#include <array>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

struct ColorPoint {
    double value;
    glm::dvec3 color;
};
struct OpacityPoint {
    double value;
    double opacity;
};

class TransferFunction {
public:
    /// Piecewise linear through the points (sorted here); constant beyond the
    /// first and last. Throws std::invalid_argument when either list is empty,
    /// an opacity lies outside [0, 1] or a value is not finite.
    TransferFunction(std::vector<ColorPoint> colors, std::vector<OpacityPoint> opacities, double opacity_unit = 1.0);

    /// R's: low values green, medium blue, high red; opacity rising linearly
    /// from 0 at `lo` to 1 at `hi`.
    static TransferFunction paper(double lo, double hi, double opacity_unit = 1.0);

    /// Opacity from `opacity_from`'s map (over the opacity field) and colour
    /// from `colors` (over a second field's values, R §7's solid texturing,
    /// ParaView's "color by" another array): the two maps keep their own
    /// domains, and only the opacity map's control points break a segment.
    static TransferFunction with_color_map(const TransferFunction& opacity_from, std::vector<ColorPoint> colors);
    /// True when colour() takes a second field's values (with_color_map).
    bool colors_a_second_field() const { return colors_a_second_field_; }

    glm::dvec3 color(double value) const;
    double opacity(double value) const;
    /// The opacity of a sample standing for `length` of ray.
    double opacity_for_length(double value, double length) const;

    /// The largest opacity over [lo, hi] (the ends by the table, as samples
    /// take them, and the map's control points between): zero means samples
    /// there are invisible (empty-space skipping). O(log n), not O(range).
    double max_opacity(double lo, double hi) const;

    /// The steepest change, between consecutive control points, of the
    /// opacity or of any colour channel, per unit of the domain scaled to
    /// [0, 1]: about 1 for a map that sweeps its range once over the domain,
    /// infinite for a step. A steep map draws thin bands in the image.
    double steepest_change() const;

    /// The piecewise-linear map itself (not its table) at `value`, taken
    /// from the piece that holds `inside`: at a step, the side `inside` lies
    /// on. For pre-integration, which is exact for the map, not the table.
    glm::dvec3 color_on_piece(double value, double inside) const;
    double opacity_on_piece(double value, double inside) const;
    /// Both at two values on the one piece holding `inside`: what the
    /// one-value forms give for `a` and for `b`, bit for bit, with one
    /// search (segment_integral.cpp asks for both ends of every piece).
    std::array<glm::dvec3, 2> color_on_piece(double a, double b, double inside) const;
    std::array<double, 2> opacity_on_piece(double a, double b, double inside) const;
    /// The control-point values strictly between lo and hi (both maps),
    /// ascending, with duplicates: where a segment's pieces end.
    void control_values_between(double lo, double hi, std::vector<double>& out) const;
    /// Whether control_values_between(lo, hi) would give any value: one
    /// search of both maps' values merged once, no list (segment_integral.cpp
    /// asks for every piece, and nearly every piece has none).
    bool has_control_value_between(double lo, double hi) const;
    /// The smallest positive distance between two control-point values (of
    /// either map): the transfer function's resolution in value.
    double value_resolution() const { return value_resolution_; }

    double opacity_unit() const { return opacity_unit_; }
    /// The values both maps span (the opacity map's alone with a second
    /// colour field).
    double domain_min() const { return domain_min_; }
    double domain_max() const { return domain_max_; }
    /// The values the colour map spans: what a legend shows.
    double color_domain_min() const { return color_min_; }
    double color_domain_max() const { return color_max_; }
    const std::vector<ColorPoint>& color_points() const { return color_points_; }
    const std::vector<OpacityPoint>& opacity_points() const { return opacity_points_; }

private:
    struct Table {
        double lo = 0.0, hi = 1.0;
        double position(double value, std::size_t size) const;
    };
    void build_tables();

    std::vector<ColorPoint> color_points_;
    std::vector<OpacityPoint> opacity_points_;
    double opacity_unit_;
    bool colors_a_second_field_ = false;
    double domain_min_ = 0.0, domain_max_ = 1.0;
    double color_min_ = 0.0, color_max_ = 1.0;
    Table color_span_, opacity_span_;
    double value_resolution_ = 1.0;
    std::vector<glm::dvec3> color_table_;
    std::vector<double> opacity_table_;
    std::vector<double> breaks_;  // the values control_values_between draws from, ascending
};

}  // namespace hexray

namespace hexray {

/// M's target values (its Table 3): values within `width` of `value` show
/// `color` at `opacity`; everything else is transparent.
struct Shell {
    double value = 0.0;
    double width = 0.0;
    glm::dvec3 color{1.0};
    double opacity = 1.0;
};

/// A transfer function of non-overlapping shells. Throws
/// std::invalid_argument when shells overlap or a width is not positive.
TransferFunction make_shell_transfer(std::vector<Shell> shells, double opacity_unit = 1.0);

}  // namespace hexray
