// A whole frame of ../shared/data/meshes/cow.obj at 512², with and without
// the scanline active lists' per-pixel culling (the baseline tests every
// triangle for every ray), measured in the same run.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "io/mesh_file.h"
#include "primitives/triangle_mesh.h"
#include "scanline/frame.h"

namespace {

const std::filesystem::path kCow = std::filesystem::path(HEXRAY_SHARED_DATA) / "meshes" / "cow.obj";

// Every triangle in every pixel: what a ray caster without R's lists does.
class UnculledMesh final : public hexray::Renderable {
public:
    explicit UnculledMesh(std::unique_ptr<hexray::TriangleMesh> mesh) : mesh_(std::move(mesh)) {
        all_.resize(mesh_->triangle_count());
        for (std::size_t i = 0; i < all_.size(); ++i) all_[i] = static_cast<hexray::ElementId>(i);
    }
    std::string_view kind() const override { return "unculled mesh"; }
    std::vector<hexray::ScreenFootprint> prepare(const hexray::Camera& camera) override {
        mesh_->prepare(camera);
        return {hexray::ScreenFootprint{0, camera.width() - 1, 0, camera.height() - 1}};
    }
    void intersect(const hexray::Ray& ray, std::span<const hexray::ElementId>, std::uint32_t self,
                   hexray::IntersectionList& list) const override {
        mesh_->intersect(ray, all_, self, list);
    }
    void shade(const hexray::Ray& ray, const hexray::Intersection& hit, const hexray::DepthInterval& interval,
               const hexray::ShadeContext& context, hexray::Pixel& pixel) const override {
        mesh_->shade(ray, hit, interval, context, pixel);
    }

private:
    std::unique_ptr<hexray::TriangleMesh> mesh_;
    std::vector<hexray::ElementId> all_;
};

hexray::Scene cow_scene(bool culled) {
    hexray::Scene s;
    s.image.width = s.image.height = 512;
    s.camera.eye = {8.0, 4.0, 12.0};
    s.camera.look_at = {0.8, -0.4, 0.0};
    s.camera.fov_degrees = 45.0;
    auto mesh = std::make_unique<hexray::TriangleMesh>(hexray::read_mesh(kCow), hexray::Transform(), glm::dvec3(0.8));
    if (culled) s.objects.push_back(std::move(mesh));
    else s.objects.push_back(std::make_unique<UnculledMesh>(std::move(mesh)));
    s.lights = {hexray::Light{}};
    return s;
}

void frame(benchmark::State& state, bool culled) {
    if (!std::filesystem::exists(kCow)) {
        state.SkipWithError(("skipped: " + kCow.string() + " is absent").c_str());
        return;
    }
    hexray::Scene scene = cow_scene(culled);
    hexray::FrameStats stats;
    for (auto _ : state) benchmark::DoNotOptimize(hexray::render_frame(scene, &stats));
    // The unculled mesh is one element to the frame but tests all its triangles.
    const double per_candidate = culled ? 1.0 : static_cast<double>(hexray::read_mesh(kCow).triangles.size());
    state.counters["triangle_tests_per_ray"] =
        per_candidate * static_cast<double>(stats.element_tests) / static_cast<double>(stats.rays);
    state.counters["prepare_ms"] = stats.prepare_ms;
}

void BM_CowFrameScanlineLists(benchmark::State& state) { frame(state, true); }
void BM_CowFrameEveryTriangle(benchmark::State& state) { frame(state, false); }
BENCHMARK(BM_CowFrameScanlineLists)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CowFrameEveryTriangle)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
