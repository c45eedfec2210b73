// Frame time at 512² of a 128³ analytic volume with and without early ray
// termination and empty-space skipping, and of ../shared/data's ironProt.vtk,
// every pixel traced, on the sampled integration (the rectilinear marcher,
// primitives/rectilinear_marcher.h) and, for ironProt, on the general
// sampler too. Counters: the marcher's interpolated and jumped samples and
// ns per interpolated sample per core. Compare the variants within one run:
// the machines are small and noisy.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <thread>

#include "grid/analytic_volume.h"
#include "io/volume_file.h"
#include "primitives/rectilinear_volume.h"
#include "scanline/frame.h"

namespace {

const std::filesystem::path kIron = std::filesystem::path(HEXRAY_SHARED_DATA) / "rectilinear" / "ironProt.vtk";

hexray::Scene volume_scene(std::shared_ptr<const hexray::RectilinearGrid> grid, double lo, double hi,
                           bool early_termination, bool skipping, bool fast = true) {
    hexray::Scene s;
    s.image.width = s.image.height = 512;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced, as VTK does
    s.render.integration = hexray::Integration::sampled;
    const glm::dvec3 centre = 0.5 * (grid->bounds_min() + grid->bounds_max());
    const double size = glm::length(grid->bounds_max() - grid->bounds_min());
    s.camera.look_at = centre;
    s.camera.eye = centre + size * glm::dvec3(0.9, 0.6, 1.2);
    s.camera.fov_degrees = 30.0;
    s.render.opacity_threshold = early_termination ? 0.99 : 1.0;
    hexray::RectilinearVolumeSettings settings;
    settings.field = grid->fields().front().name;
    settings.skip_empty_space = skipping;
    settings.fast_march = fast;
    hexray::VolumeStyle style;
    // Transparent below the middle of the range, as a feature-finding transfer function is.
    const double mid = 0.5 * (lo + hi);
    style.transfer = hexray::TransferFunction({{lo, {0.2, 0.4, 1.0}}, {hi, {1.0, 0.5, 0.1}}},
                                              {{mid, 0.0}, {hi, 1.0}}, 0.05 * size);
    style.shading = true;
    s.objects.push_back(std::make_unique<hexray::RectilinearVolume>(std::move(grid), settings, hexray::Transform(), style));
    s.lights = {hexray::Light{}};
    return s;
}

std::shared_ptr<const hexray::RectilinearGrid> blobs() {
    static const auto grid = std::make_shared<const hexray::RectilinearGrid>(
        hexray::make_analytic_volume({"gaussian_blobs", {128, 128, 128}, glm::dvec3(-1.0), glm::dvec3(1.0), false}));
    return grid;
}

void render(benchmark::State& state, hexray::Scene scene) {
    hexray::FrameStats stats;
    hexray::MarchCounts counts;
    auto* marcher = static_cast<hexray::RectilinearVolume&>(*scene.objects.front()).marcher();
    if (marcher) marcher->count_into(&counts);
    int frames = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(hexray::render_frame(scene, &stats));
        ++frames;
    }
    state.counters["render_ms"] = stats.render_ms;
    if (!marcher || frames == 0) return;
    const double interpolated = static_cast<double>(counts.interpolated) / frames;
    state.counters["interpolated"] = interpolated;
    state.counters["skipped"] = static_cast<double>(counts.skipped) / frames;
    state.counters["ns_per_sample_core"] =
        stats.render_ms * 1e6 * std::thread::hardware_concurrency() / std::max(interpolated, 1.0);
}

void BM_Blobs128(benchmark::State& state) {
    render(state, volume_scene(blobs(), 0.0, 1.0, state.range(0) != 0, state.range(1) != 0));
}
BENCHMARK(BM_Blobs128)
    ->ArgNames({"early_termination", "skipping"})
    ->Args({1, 1})->Args({1, 0})->Args({0, 1})->Args({0, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_IronProt(benchmark::State& state) {
    if (!std::filesystem::exists(kIron)) {
        state.SkipWithError(("skipped: " + kIron.string() + " is absent").c_str());
        return;
    }
    static const auto grid = std::make_shared<const hexray::RectilinearGrid>(hexray::read_volume(kIron));
    render(state, volume_scene(grid, 0.0, 255.0, state.range(0) != 0, state.range(1) != 0, state.range(2) != 0));
}
BENCHMARK(BM_IronProt)
    ->ArgNames({"early_termination", "skipping", "marcher"})
    ->Args({1, 1, 1})->Args({0, 0, 1})->Args({1, 1, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
