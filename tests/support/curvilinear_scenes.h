#pragma once
// Grids, styles and cameras shared by the curvilinear tests.

#include <cmath>
#include <memory>
#include <numbers>

#include "grid/curvilinear_grid.h"
#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"

namespace hexray::test {

// A box [0,1]³ of n³ nodes whose interior nodes are displaced smoothly; the
// six outer faces stay planar, so every ray parallel to z crosses exactly
// one unit of it. `field` is evaluated at the displaced nodes.
inline std::shared_ptr<CurvilinearGrid> warped_box(std::size_t n, double amplitude, double (*field)(const glm::dvec3&)) {
    std::vector<glm::dvec3> points;
    const double h = 1.0 / static_cast<double>(n - 1);
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < n; ++i) {
                const glm::dvec3 u(i * h, j * h, k * h);
                const double bump = std::sin(std::numbers::pi * u.x) * std::sin(std::numbers::pi * u.y) *
                                    std::sin(std::numbers::pi * u.z);
                points.push_back(u + amplitude * h * bump * glm::dvec3(std::cos(7 * u.y), std::sin(5 * u.z), std::cos(3 * u.x)));
            }
    auto grid = std::make_shared<CurvilinearGrid>(GridDims{n, n, n}, std::move(points));
    std::vector<float> values;
    for (const auto& p : grid->points()) values.push_back(static_cast<float>(field(p)));
    grid->add_field("value", std::move(values));
    return grid;
}

inline double constant(const glm::dvec3&) { return 0.5; }

inline VolumeStyle constant_style(double unit_opacity) {
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0, 0.6, 0.2)}}, {{0.0, unit_opacity}});
    return style;
}

inline CurvilinearVolumeSettings settings(CellStrategy strategy, Interpolation method = Interpolation::isoparametric,
                                   double step = 0.0) {
    CurvilinearVolumeSettings s;
    s.field = "value";
    s.strategy = strategy;
    s.interpolation = method;
    s.step = step;
    return s;
}

inline Scene orthographic_down_z(int size, double view = 0.9) {
    Scene s;
    s.image.width = s.image.height = size;
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {0.5, 0.5, 5.0};
    s.camera.look_at = {0.5, 0.5, 0.0};
    s.camera.view_height = view;
    s.render.opacity_threshold = 1.0;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced: the tests check each ray
    return s;
}

inline Image render(Scene& s) { return render_frame(s); }

}  // namespace hexray::test
