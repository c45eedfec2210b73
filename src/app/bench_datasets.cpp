#include "app/bench_datasets.h"

#include <cmath>
#include <limits>

#include "core/camera_framing.h"
#include "grid/curvilinear_generators.h"
#include "io/curvilinear_input.h"

namespace hexray {
namespace {

Bounds grid_bounds(const BenchDataset& d) {
    Bounds b;
    for (const auto& block : d.blocks) {
        b.add(block->bounds_min());
        b.add(block->bounds_max());
    }
    return b;
}

BenchDataset generated(const std::string& name, const std::string& generator, GridDims dims,
                       const CameraFraming& framing, std::string description) {
    BenchDataset d;
    d.name = name;
    d.description = std::move(description);
    d.blocks.push_back(std::make_shared<const CurvilinearGrid>(make_curvilinear({generator, dims}).grid));
    d.field = "value";
    d.generator = generator;
    const Bounds b = grid_bounds(d);
    CameraSettings lens;
    lens.fov_degrees = 30.0;
    d.camera = frame_bounds(b, framing, lens, 128, 128, ScreenRegion{0.0, 0.0, 128.0, 128.0});
    // About four opacity units across the volume: the far side shows through.
    d.opacity_unit = glm::length(b.max - b.min) / 4.0;
    return d;
}

std::string dims_text(GridDims d) {
    return std::to_string(d.nx) + "×" + std::to_string(d.ny) + "×" + std::to_string(d.nz);
}

std::optional<BenchDataset> blunt_fin(const std::filesystem::path& folder) {
    const auto xyz = folder / "bluntfinxyz.bin", q = folder / "bluntfinq.bin";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(xyz, ec) || !std::filesystem::is_regular_file(q, ec)) return std::nullopt;
    CurvilinearInput input = read_curvilinear_input(xyz, q, {});
    provide_field(input, "density", {}, xyz);
    BenchDataset d;
    d.name = "bluntfin";
    d.field = "density";
    for (CurvilinearGrid& g : input.blocks) d.blocks.push_back(std::make_shared<const CurvilinearGrid>(std::move(g)));
    d.description = "NASA's blunt fin (R §5's data), " + dims_text(d.blocks.front()->dims()) + ", density";
    // R's view of the fin (the blunt fin scenes' eye before they left the
    // legend room), closer: R's "zooming in on the middle region of the volume".
    d.camera.eye = {-14.0, 22.0, 24.0};
    d.camera.look_at = {3.3, 4.2, 2.9};
    d.camera.fov_degrees = 30.0;
    d.opacity_unit = 2.0;  // scenes/bluntfin_volume.toml's
    return d;
}

}  // namespace

std::pair<double, double> field_range(const std::vector<std::shared_ptr<const CurvilinearGrid>>& blocks,
                                      const std::string& field) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& grid : blocks) {
        const auto& values = grid->field(field).values;
        for (std::size_t n = 0; n < values.size(); ++n)
            if (grid->is_valid(n) && std::isfinite(values[n])) {
                lo = std::min(lo, static_cast<double>(values[n]));
                hi = std::max(hi, static_cast<double>(values[n]));
            }
    }
    return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0};
}

std::vector<BenchDataset> load_bench_datasets(const BenchDataRequest& request, std::vector<std::string>& skipped) {
    std::vector<BenchDataset> sets;
    const GridDims ogrid = request.quick ? GridDims{25, 9, 3} : GridDims{97, 41, 9};
    const GridDims shells = request.quick ? GridDims{9, 17, 4} : GridDims{17, 33, 8};
    sets.push_back(generated("o_grid", "o_grid_cylinder", ogrid, CameraFraming{"-z", -30.0, 35.0, 1.6},
                             "generated O-grid round a cylinder, " + dims_text(ogrid) +
                                 ", local Mach number of potential flow (analytic)"));
    sets.push_back(generated("spheres", "spherical_shells", shells, CameraFraming{"-z", 20.0, 25.0, 1.0},
                             "M's concentric spherical shells (§5.4), " + dims_text(shells) +
                                 ", value = radius (analytic |p|)"));
    if (request.quick) skipped.push_back("bluntfin: left out of --quick runs");
    else if (auto fin = blunt_fin(request.data)) sets.push_back(std::move(*fin));
    else skipped.push_back("bluntfin: " + request.data.string() + " has no bluntfinxyz.bin and bluntfinq.bin");
    for (BenchDataset& d : sets) std::tie(d.field_min, d.field_max) = field_range(d.blocks, d.field);
    return sets;
}

}  // namespace hexray
