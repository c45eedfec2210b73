// Speed against error on NASA's blunt fin (R's own data set, issue 4 item 9):
// a 512² frame of scenes/bluntfin_volume.toml (density, the "paper" preset, its
// camera) for both cell strategies — (a) scanline: R's active element lists;
// (b) walk: boundary faces, then cell to cell — and the four interpolations,
// with prepare time (projecting and filing the elements) and render time (the
// scanline loop) apart, and each frame's error against a reference frame.
//
// The reference (issue 4 item 9): isoparametric, 4 samples per pixel, and a
// step ⅛ of the default. The default has no single world step — every cell
// is sampled at its own step, half its mean edge — so the reference uses one
// world step for the whole ray: ⅛ of the median of the cells' own steps
// (counter ref_step). Half the cells are smaller than the median, so there the
// reference step is more than ⅛ of the cell's own; ref_coarser_cells_pct
// counts the cells where it is even coarser than the default's own step (the
// thinnest cells, at the fin's wall, where the field is sampled less finely
// than by the defaults). A per-cell ⅛ would need a per-cell step override.
//
// Errors are over all pixels and all four channels (RGBA, floats in [0, 1]):
//   rmse_pct      = 100 · sqrt(mean (image − reference)²), a percentage of
//                   full scale (1.0) — the figure the 1% target is read as;
//   rmse_rel_pct  = the same RMSE as a percentage of the reference's own RMS.
//
// The scene is read through read_scene with --set-style overrides, so the
// frame is exactly the one `hexray render scenes/bluntfin_volume.toml` makes (minus
// the legend, which would add the same pixels to both images). Loading (the
// PLOT3D read, the derived density, the CGAL cell checks) is not timed.
// Compare variants within one run: the machines are small and noisy.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/scene_file.h"
#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"

namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
const fs::path kGrid = kData / "bluntfinxyz.bin";
const fs::path kSolution = kData / "bluntfinq.bin";
const fs::path kScene = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "bluntfin_volume.toml";

constexpr const char* kStrategies[] = {"scanline", "walk"};
constexpr const char* kInterpolations[] = {"nearest", "inverse_distance", "trilinear", "isoparametric"};

bool data_present(benchmark::State& state) {
    if (fs::exists(kGrid) && fs::exists(kSolution)) return true;
    state.SkipWithError(
        ("skipped: " + kData.string() + " (bluntfinxyz.bin, bluntfinq.bin) is absent").c_str());
    return false;
}

// `adaptive`: the scene's default image-space refinement; false traces every pixel.
hexray::Scene bluntfin_scene(const std::string& strategy, const std::string& interpolation,
                             std::optional<double> step = std::nullopt, int samples_per_pixel = 1,
                             bool adaptive = true) {
    std::vector<hexray::SceneOverride> set{
        {"object.0.grid", kGrid.string()}, {"object.0.solution", kSolution.string()},
        {"object.0.strategy", strategy},   {"object.0.interpolation", interpolation},
        {"image.legend", "false"},         {"image.width", "512"},
        {"image.height", "512"},
    };
    if (!adaptive) set.push_back({"render.adaptive_tolerance", "0"});
    if (step) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", *step);
        set.push_back({"object.0.step", text});
        // The reference: sampled at that step (pre-integration, the default,
        // integrates curvilinear cells face to face and ignores it).
        set.push_back({"render.integration", "sampled"});
    }
    hexray::Scene scene = hexray::read_scene(kScene, set);
    scene.image.samples_per_pixel = samples_per_pixel;
    return scene;
}

struct Reference {
    hexray::Image image;
    double step = 0.0;  // the world step it used
    double median_cell_step = 0.0;
    double coarser_cells_pct = 0.0;  // cells whose own (default) step < the reference step
    double rms = 0.0;
    hexray::FrameStats stats;
};

const Reference& reference() {
    static const Reference ref = [] {
        Reference r;
        {
            hexray::Scene defaults = bluntfin_scene("walk", "isoparametric");
            const auto& volume = dynamic_cast<const hexray::CurvilinearVolume&>(*defaults.objects.at(0));
            std::vector<double> steps;
            const auto cells = static_cast<std::uint32_t>(volume.grid().cell_count());
            for (std::uint32_t c = 0; c < cells; ++c)
                if (volume.cell_step(c) > 0.0) steps.push_back(volume.cell_step(c));
            std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
            r.median_cell_step = steps[steps.size() / 2];
            r.step = r.median_cell_step / 8.0;
            const auto coarser =
                std::count_if(steps.begin(), steps.end(), [&](double s) { return s < r.step; });
            r.coarser_cells_pct = 100.0 * static_cast<double>(coarser) / static_cast<double>(steps.size());
        }
        hexray::Scene scene = bluntfin_scene("walk", "isoparametric", r.step, 4, false);
        r.image = hexray::render_frame(scene, &r.stats);
        double sum = 0.0;
        const float* p = r.image.data();
        const std::size_t n = static_cast<std::size_t>(r.image.width()) * r.image.height() * 4;
        for (std::size_t i = 0; i < n; ++i) sum += static_cast<double>(p[i]) * p[i];
        r.rms = std::sqrt(sum / static_cast<double>(n));
        return r;
    }();
    return ref;
}

double rmse(const hexray::Image& a, const hexray::Image& b) {
    const std::size_t n = static_cast<std::size_t>(a.width()) * a.height() * 4;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = static_cast<double>(a.data()[i]) - b.data()[i];
        sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(n));
}

void BM_BluntFinReference(benchmark::State& state) {
    if (!data_present(state)) return;
    const auto start = std::chrono::steady_clock::now();
    for (auto _ : state) benchmark::DoNotOptimize(reference().image.data());
    const Reference& r = reference();
    state.counters["render_ms"] = r.stats.render_ms;
    state.counters["prepare_ms"] = r.stats.prepare_ms;
    state.counters["ref_step"] = r.step;
    state.counters["median_cell_step"] = r.median_cell_step;
    state.counters["ref_coarser_cells_pct"] = r.coarser_cells_pct;
    state.counters["ref_rms"] = r.rms;
    state.counters["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
BENCHMARK(BM_BluntFinReference)->Unit(benchmark::kMillisecond)->Iterations(1);

// Arguments: strategy (0 scanline = (a), 1 walk = (b)), interpolation (0
// nearest, 1 inverse_distance, 2 trilinear, 3 isoparametric), adaptive (1:
// the default image-space refinement, 0: every pixel traced). Every other
// setting is the scene's default (per-cell step, 1 sample per pixel).
void BM_BluntFin(benchmark::State& state) {
    if (!data_present(state)) return;
    const std::string strategy = kStrategies[state.range(0)];
    const std::string interpolation = kInterpolations[state.range(1)];
    const bool adaptive = state.range(2) != 0;
    state.SetLabel(strategy + "/" + interpolation + (adaptive ? "/adaptive" : "/every_pixel"));
    const Reference& ref = reference();  // outside the timing
    hexray::Scene scene = bluntfin_scene(strategy, interpolation, std::nullopt, 1, adaptive);
    hexray::FrameStats stats;
    hexray::Image image;
    double render_ms = 0.0, prepare_ms = 0.0;
    for (auto _ : state) {
        image = hexray::render_frame(scene, &stats);
        benchmark::DoNotOptimize(image.data());
        render_ms += stats.render_ms;
        prepare_ms += stats.prepare_ms;
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["render_ms"] = render_ms / n;
    state.counters["prepare_ms"] = prepare_ms / n;
    const double e = rmse(image, ref.image);
    state.counters["rmse_pct"] = 100.0 * e;
    state.counters["rmse_rel_pct"] = ref.rms > 0.0 ? 100.0 * e / ref.rms : 0.0;
    state.counters["element_tests"] = static_cast<double>(stats.element_tests);
    state.counters["pixels_traced"] = static_cast<double>(stats.pixels_traced);
}
BENCHMARK(BM_BluntFin)
    ->ArgNames({"strategy", "interpolation", "adaptive"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
