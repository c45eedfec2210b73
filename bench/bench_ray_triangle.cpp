// Ray–triangle throughput: a fixed batch of rays against one triangle, half
// of them hitting, so branch prediction sees a realistic mix.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "primitives/ray_triangle.h"

namespace {

std::vector<hexray::Ray> make_rays(std::size_t n) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.5, 1.5), tilt(-0.3, 0.3);
    std::vector<hexray::Ray> rays(n);
    for (auto& r : rays) {
        r.origin = {u(rng), u(rng), 3.0};
        r.direction = glm::normalize(glm::dvec3(tilt(rng), tilt(rng), -1.0));
    }
    return rays;
}

void BM_RayTriangle(benchmark::State& state) {
    const auto rays = make_rays(4096);
    const glm::dvec3 a{0, 0, 0}, b{1, 0, 0.1}, c{0, 1, -0.1};
    std::size_t hits = 0;
    for (auto _ : state) {
        for (const auto& r : rays) hits += hexray::intersect_triangle(hexray::RayTriangleFrame(r), a, b, c).has_value();
        benchmark::DoNotOptimize(hits);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.size()));
}
BENCHMARK(BM_RayTriangle);

// The per-ray frame shared by many triangles, as a mesh uses it.
void BM_RayTriangleSharedFrame(benchmark::State& state) {
    const auto rays = make_rays(64);
    std::vector<glm::dvec3> v;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-0.5, 1.5);
    for (int i = 0; i < 3 * 256; ++i) v.emplace_back(u(rng), u(rng), u(rng));
    std::size_t hits = 0;
    for (auto _ : state) {
        for (const auto& r : rays) {
            const hexray::RayTriangleFrame f(r);
            for (std::size_t t = 0; t < v.size(); t += 3) hits += hexray::intersect_triangle(f, v[t], v[t + 1], v[t + 2]).has_value();
        }
        benchmark::DoNotOptimize(hits);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.size() * 256));
}
BENCHMARK(BM_RayTriangleSharedFrame);

}  // namespace

BENCHMARK_MAIN();
