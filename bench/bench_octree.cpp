// R §6's octree (issue 15): what building it costs per grid node inserted,
// and what a frame costs per leaf span and per ray, beside the curvilinear
// volume's frame of the same grid and view (scenes/octree.toml against
// scenes/ogrid.toml: the generated O-grid's pressure, 128², every pixel
// traced). Counters:
//   build:  ns_per_sample  (inserting every node, then the corners' values),
//           leaves, depth;
//   frame:  ns_per_ray, ns_per_span (FrameStats::volume_spans: leaves or cells
//           crossed), spans_per_ray.
// Compare rows within one run: the machines are small and noisy.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "grid/curvilinear_generators.h"
#include "io/scene_file.h"
#include "resample/octree_build.h"
#include "scanline/frame.h"

namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(HEXRAY_SOURCE_DIR) / "scenes";

void BM_OctreeBuild(benchmark::State& state) {
    const auto max_samples = static_cast<std::size_t>(state.range(0));
    const hexray::CurvilinearGrid grid =
        hexray::make_curvilinear({"o_grid_cylinder", std::nullopt}).grid;
    const hexray::CurvilinearSampler sampler({{&grid, std::nullopt}}, "value", hexray::Interpolation::isoparametric);
    const hexray::CurvilinearGrid* blocks[] = {&grid};
    hexray::Octree tree;
    for (auto _ : state) {
        tree = hexray::build_octree(blocks, sampler, max_samples);
        benchmark::DoNotOptimize(tree.leaves.data());
    }
    state.counters["ns_per_sample"] = benchmark::Counter(
        static_cast<double>(tree.sample_count) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
    state.counters["leaves"] = static_cast<double>(tree.leaves.size());
    state.counters["depth"] = tree.depth;
}
// Real time: the corners are filled on every core.
BENCHMARK(BM_OctreeBuild)->Arg(2)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond)->UseRealTime();

// `which`: 0 the curvilinear volume; the octree sampled 1 at its leaves, 2 at its leaves with those across
// the grid's boundary left empty (R's as written), 3 with the grid's values (original).
void BM_OctreeFrame(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    std::vector<hexray::SceneOverride> set{{"image.legend", "false"}, {"image.width", "128"},
                                           {"image.height", "128"}, {"render.adaptive_tolerance", "0"}};
    if (which == 2) set.push_back({"object.0.boundary", "empty"});
    if (which == 3) set.push_back({"object.0.sampling", "original"});
    hexray::Scene scene = hexray::read_scene(kScenes / (which == 0 ? "ogrid.toml" : "octree.toml"), set);
    scene.objects.resize(1);  // the volume alone, not the wall
    hexray::FrameStats stats;
    double render_ms = 0.0;
    for (auto _ : state) {
        stats = {};
        benchmark::DoNotOptimize(hexray::render_frame(scene, &stats));
        render_ms += stats.render_ms;
    }
    const double per_frame_ns = render_ms * 1e6 / static_cast<double>(state.iterations());
    state.counters["ns_per_ray"] = per_frame_ns / static_cast<double>(stats.rays);
    state.counters["ns_per_span"] = per_frame_ns / static_cast<double>(std::max<std::uint64_t>(stats.volume_spans, 1));
    state.counters["spans_per_ray"] = static_cast<double>(stats.volume_spans) / static_cast<double>(stats.rays);
    const char* labels[] = {"curvilinear", "octree leaf", "octree leaf, boundary empty", "octree original"};
    state.SetLabel(labels[which]);
}
BENCHMARK(BM_OctreeFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
