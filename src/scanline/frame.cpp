#include "scanline/frame.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/pixel_sampler.h"
#include "scanline/ray_walk.h"

namespace hexray {
namespace {

// Fixed, so the work split never depends on the number of threads.
constexpr int kBandRows = 8;

using Clock = std::chrono::steady_clock;
double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct FrameInputs {
    const Camera& camera;
    const ImageSettings& image;
    const RenderSettings& render;
    std::span<const Renderable* const> objects;
    std::span<const ScanlineList> scanline_lists;
    ShadeContext context;
    PixelSampler sampler;
};

// The per-band state: each renderable's active list and pixel candidates.
class BandRenderer {
public:
    explicit BandRenderer(const FrameInputs& in) : in_(in), active_(in.objects.size()), candidates_(in.objects.size()) {}

    /// Renders rows [row_begin, row_end) into `image`; returns the element tests made.
    std::uint64_t render_rows(int row_begin, int row_end, Image& image) {
        tests_ = 0;
        for (std::size_t o = 0; o < in_.objects.size(); ++o) active_[o].start(in_.scanline_lists[o], row_begin);
        for (int row = row_begin; row < row_end; ++row) {
            for (std::size_t o = 0; o < in_.objects.size(); ++o) {
                if (row > row_begin) active_[o].advance(in_.scanline_lists[o]);
                candidates_[o].build(active_[o], in_.scanline_lists[o], in_.image.width);
            }
            for (int column = 0; column < in_.image.width; ++column) image.at(column, row) = render_pixel(column, row);
        }
        return tests_;
    }

    /// Samples replaced by add_sample since this band renderer was made.
    std::uint64_t nonfinite_samples() const { return nonfinite_; }

private:
    glm::vec4 render_pixel(int column, int row) {
        glm::dvec3 color_sum(0.0);
        double alpha_sum = 0.0;
        for (int s = 0; s < in_.sampler.count(); ++s) {
            const glm::dvec2 offset = in_.sampler.offset(s, column, row);
            const Ray ray = in_.camera.ray_through(column + offset.x, row + offset.y);
            list_.clear();
            for (std::size_t o = 0; o < in_.objects.size(); ++o) {
                const auto candidates = candidates_[o].at(column);
                if (candidates.empty()) continue;
                tests_ += candidates.size();
                in_.objects[o]->intersect(ray, candidates, static_cast<std::uint32_t>(o), list_);
            }
            list_.sort();
            Pixel pixel(in_.render.opacity_threshold);
            walk_intersections(ray, list_, in_.objects, in_.context, pixel);
            add_sample(pixel.over_background(in_.image.background), pixel.alpha(), color_sum, alpha_sum);
        }
        const double n = in_.sampler.count();
        return glm::vec4(glm::vec3(color_sum / n), static_cast<float>(alpha_sum / n));
    }

    // The last guard before the image: a sample that is not finite counts as
    // the bare background, so one bad sample cannot make the pixel NaN.
    void add_sample(const glm::dvec3& color, double alpha, glm::dvec3& color_sum, double& alpha_sum) {
        if (!std::isfinite(alpha) || !std::isfinite(color.x) || !std::isfinite(color.y) || !std::isfinite(color.z)) {
            ++nonfinite_;
            color_sum += in_.image.background;
            return;
        }
        color_sum += color;
        alpha_sum += alpha;
    }

    const FrameInputs& in_;
    std::vector<ActiveList> active_;
    std::vector<PixelCandidates> candidates_;
    IntersectionList list_;
    std::uint64_t tests_ = 0;
    std::uint64_t nonfinite_ = 0;
};

}  // namespace

SamplePositions sample_positions(const Scene& scene) {
    double dt = scene.render.step;
    if (!(dt > 0.0)) {
        dt = 0.0;
        for (const auto& object : scene.objects) {
            const double wanted = object->preferred_step();
            if (wanted > 0.0 && (dt == 0.0 || wanted < dt)) dt = wanted;
        }
    }
    return SamplePositions{0.0, dt};
}

Image render_frame(Scene& scene, FrameStats* stats, const ProgressCallback& progress) {
    const ImageSettings& settings = scene.image;
    const Camera camera(scene.camera, settings.width, settings.height);

    const auto prepare_start = Clock::now();
    std::vector<ScanlineList> scanline_lists;
    std::vector<const Renderable*> objects;
    for (auto& object : scene.objects) {
        scanline_lists.emplace_back(object->prepare(camera), settings.height);
        objects.push_back(object.get());
    }
    const double prepare_ms = milliseconds_since(prepare_start);

    const auto render_start = Clock::now();
    const FrameInputs inputs{camera, settings, scene.render, objects, scanline_lists,
                             ShadeContext{scene.lights, sample_positions(scene)},
                             PixelSampler(settings.samples_per_pixel)};
    Image image(settings.width, settings.height);
    const int bands = (settings.height + kBandRows - 1) / kBandRows;
    std::atomic<std::uint64_t> tests{0};
    std::atomic<std::uint64_t> nonfinite{0};
    std::atomic<int> rows_done{0};
    std::mutex progress_mutex;
    tbb::parallel_for(tbb::blocked_range<int>(0, bands, 1), [&](const tbb::blocked_range<int>& range) {
        BandRenderer band(inputs);
        for (int b = range.begin(); b < range.end(); ++b) {
            const int row_begin = b * kBandRows;
            const int row_end = std::min(settings.height, row_begin + kBandRows);
            tests += band.render_rows(row_begin, row_end, image);
            const int done = rows_done += row_end - row_begin;
            if (progress) {
                std::lock_guard lock(progress_mutex);
                progress(done, settings.height);
            }
        }
        nonfinite += band.nonfinite_samples();
    });

    if (stats) {
        stats->prepare_ms = prepare_ms;
        stats->render_ms = milliseconds_since(render_start);
        stats->rays = static_cast<std::uint64_t>(settings.width) * settings.height * settings.samples_per_pixel;
        stats->element_tests = tests;
        stats->nonfinite_samples = nonfinite;
    }
    return image;
}

}  // namespace hexray
