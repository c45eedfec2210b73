#include "scanline/frame.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/pixel_sampler.h"
#include "scanline/adaptive_refinement.h"
#include "scanline/ray_walk.h"
#include "scanline/scanline_list.h"

namespace hexray {
namespace {

// Fixed, so the work split never depends on the number of threads.
constexpr int kBandRows = 8;
static_assert(kBandRows % AdaptiveRefinement::kBlock == 0, "bands hold whole blocks");

using Clock = std::chrono::steady_clock;
double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Adaptive refinement traces, for each band, the block corners and edge
// midpoints on its first and last rows; the last is the next band's first.
// Traced once for the frame before the bands run, so no ray is traced twice.
struct BandEdgeCorners {
    std::vector<int> rows;     // ascending
    std::vector<int> columns;  // AdaptiveRefinement::band_edge_columns
    std::vector<glm::vec4> values;  // [row index][column index]

    const glm::vec4* find(int column, int row) const {
        const auto r = std::lower_bound(rows.begin(), rows.end(), row);
        if (r == rows.end() || *r != row) return nullptr;
        const auto c = std::lower_bound(columns.begin(), columns.end(), column);
        if (c == columns.end() || *c != column) return nullptr;
        return &values[static_cast<std::size_t>(r - rows.begin()) * columns.size() +
                       static_cast<std::size_t>(c - columns.begin())];
    }
};

struct FrameInputs {
    const Camera& camera;
    const ImageSettings& image;
    const RenderSettings& render;
    std::span<const Renderable* const> objects;
    std::span<const ScanlineList> scanline_lists;
    ShadeContext context;
    const IntegratorSetup& integrator;
    PixelSampler sampler;
    const BandEdgeCorners* edge_corners = nullptr;  // adaptive refinement only
};

// The per-band state: each renderable's active list and, for every row the
// band traces, each renderable's pixel candidates.
class BandRenderer {
public:
    explicit BandRenderer(const FrameInputs& in)
        : in_(in),
          active_(in.objects.size()),
          refinement_(static_cast<float>(in.render.adaptive_tolerance)),
          integrator_(in.integrator) {}

    /// Renders rows [row_begin, row_end) into `image`.
    void render_rows(int row_begin, int row_end, Image& image) {
        const int height = in_.image.height, width = in_.image.width;
        // Refinement traces the next band's first row too, as its blocks' bottom corners.
        const int last = in_.render.refines() ? AdaptiveRefinement::last_row(row_begin, row_end, height)
                                                             : row_end - 1;
        const auto rows = static_cast<std::size_t>(last - row_begin + 1);
        if (candidates_.size() < rows) candidates_.resize(rows, std::vector<PixelCandidates>(in_.objects.size()));
        for (std::size_t o = 0; o < in_.objects.size(); ++o) {
            active_[o].start(in_.scanline_lists[o], row_begin);
            for (std::size_t r = 0; r < rows; ++r) {
                if (r > 0) active_[o].advance(in_.scanline_lists[o]);
                candidates_[r][o].build(active_[o], in_.scanline_lists[o], width);
            }
        }
        if (!in_.render.refines()) {  // every pixel traced: straight into the image
            for (int row = row_begin; row < row_end; ++row)
                for (int column = 0; column < width; ++column)
                    image.at(column, row) =
                        render_pixel(column, row, candidates_[static_cast<std::size_t>(row - row_begin)]);
            return;
        }
        mark_traced_only(rows);
        const AdaptiveRefinement::Trace trace = [&](int column, int row) {
            if (in_.edge_corners)
                if (const glm::vec4* known = in_.edge_corners->find(column, row)) return *known;
            return render_pixel(column, row, candidates_[static_cast<std::size_t>(row - row_begin)]);
        };
        refinement_.refine_band(width, row_begin, row_end, height, trace, traced_only_, band_pixels_);
        for (int row = row_begin; row < row_end; ++row)
            for (int column = 0; column < width; ++column)
                image.at(column, row) =
                    band_pixels_[static_cast<std::size_t>(row - row_begin) * static_cast<std::size_t>(width) +
                                 static_cast<std::size_t>(column)];
    }

    /// Traces one row at `columns` (a band edge's corners and midpoints) into `out`.
    void trace_corners(int row, const std::vector<int>& columns, glm::vec4* out) {
        if (candidates_.empty()) candidates_.resize(1, std::vector<PixelCandidates>(in_.objects.size()));
        for (std::size_t o = 0; o < in_.objects.size(); ++o) {
            active_[o].start(in_.scanline_lists[o], row);
            candidates_[0][o].build(active_[o], in_.scanline_lists[o], in_.image.width);
        }
        for (std::size_t c = 0; c < columns.size(); ++c) out[c] = render_pixel(columns[c], row, candidates_[0]);
    }

    /// Counts since this band renderer was made: element tests, pixels
    /// traced, samples replaced by add_sample.
    std::uint64_t element_tests() const { return tests_; }
    std::uint64_t pixels_traced() const { return pixels_traced_; }
    std::uint64_t nonfinite_samples() const { return nonfinite_; }
    std::uint64_t volume_spans() const { return spans_; }

private:
    // Every pixel an object with sharp features may cover (its elements'
    // footprints) is traced, never interpolated.
    void mark_traced_only(std::size_t rows) {
        const auto width = static_cast<std::size_t>(in_.image.width);
        traced_only_.assign(rows * width, 0);
        for (std::size_t o = 0; o < in_.objects.size(); ++o) {
            if (!in_.objects[o]->has_sharp_features()) continue;
            for (std::size_t r = 0; r < rows; ++r)
                for (std::size_t c = 0; c < width; ++c)
                    if (!candidates_[r][o].at(static_cast<int>(c)).empty()) traced_only_[r * width + c] = 1;
        }
    }

    glm::vec4 render_pixel(int column, int row, const std::vector<PixelCandidates>& candidates) {
        ++pixels_traced_;
        glm::dvec3 color_sum(0.0);
        double alpha_sum = 0.0;
        for (int s = 0; s < in_.sampler.count(); ++s) {
            const glm::dvec2 offset = in_.sampler.offset(s, column, row);
            const Ray ray = in_.camera.ray_through(column + offset.x, row + offset.y);
            list_.clear();
            for (std::size_t o = 0; o < in_.objects.size(); ++o) {
                const auto here = candidates[o].at(column);
                if (here.empty()) continue;
                tests_ += here.size();
                in_.objects[o]->intersect(ray, here, static_cast<std::uint32_t>(o), list_);
            }
            list_.sort();
            for (const Intersection& i : list_.entries()) spans_ += i.kind == IntersectionKind::volume_entry;
            Pixel pixel(in_.render.opacity_threshold);
            walk_intersections(ray, list_, in_.objects, in_.context, integrator_, pixel);
            add_sample(pixel.color(), pixel.alpha(), color_sum, alpha_sum);
        }
        const double n = in_.sampler.count();
        return glm::vec4(glm::vec3(color_sum / n), static_cast<float>(alpha_sum / n));
    }

    // The last guard before the image: a sample that is not finite counts as
    // empty (the bare background, once added), so one bad sample cannot make
    // the pixel NaN.
    void add_sample(const glm::dvec3& color, double alpha, glm::dvec3& color_sum, double& alpha_sum) {
        if (!std::isfinite(alpha) || !std::isfinite(color.x) || !std::isfinite(color.y) || !std::isfinite(color.z)) {
            ++nonfinite_;
            return;
        }
        color_sum += color;
        alpha_sum += alpha;
    }

    const FrameInputs& in_;
    std::vector<ActiveList> active_;
    std::vector<std::vector<PixelCandidates>> candidates_;  // [row - row_begin][object]
    AdaptiveRefinement refinement_;
    std::vector<glm::vec4> band_pixels_;
    std::vector<std::uint8_t> traced_only_;  // laid out as band_pixels_
    IntersectionList list_;
    RayIntegrator integrator_;
    std::uint64_t tests_ = 0;
    std::uint64_t pixels_traced_ = 0;
    std::uint64_t nonfinite_ = 0;
    std::uint64_t spans_ = 0;
};

// The first and last rows of every band, and the columns traced there, with
// room for their values.
BandEdgeCorners band_edge_corners(const ImageSettings& image, int bands) {
    BandEdgeCorners corners;
    for (int b = 0; b < bands; ++b) {
        const int row_begin = b * kBandRows;
        const int row_end = std::min(image.height, row_begin + kBandRows);
        corners.rows.push_back(row_begin);
        corners.rows.push_back(AdaptiveRefinement::last_row(row_begin, row_end, image.height));
    }
    std::sort(corners.rows.begin(), corners.rows.end());
    corners.rows.erase(std::unique(corners.rows.begin(), corners.rows.end()), corners.rows.end());
    corners.columns = AdaptiveRefinement::band_edge_columns(image.width);
    corners.values.resize(corners.rows.size() * corners.columns.size());
    return corners;
}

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
    return SamplePositions{0.0, dt * scene.render.step_scale, scene.render.step_scale};
}

Image render_frame(Scene& scene, FrameStats* stats, const ProgressCallback& progress) {
    const ImageSettings& settings = scene.image;
    const Camera camera(scene.camera, settings.width, settings.height);

    const auto prepare_start = Clock::now();
    std::vector<ScanlineList> scanline_lists;
    std::vector<const Renderable*> objects;
    std::uint64_t objects_in_view = 0;
    for (auto& object : scene.objects) {
        auto footprints = object->prepare(camera);
        if (std::any_of(footprints.begin(), footprints.end(), [](const ScreenFootprint& f) { return !f.empty(); }))
            ++objects_in_view;
        scanline_lists.emplace_back(std::move(footprints), settings.height);
        objects.push_back(object.get());
    }
    const double prepare_ms = milliseconds_since(prepare_start);

    const auto render_start = Clock::now();
    const SamplePositions samples = sample_positions(scene);
    std::vector<const VolumeSource*> sources;
    for (const Renderable* object : objects) sources.push_back(object->volume_source());
    const IntegratorSetup integrator(std::move(sources), scene.render.integration, scene.lights, samples);
    FrameInputs inputs{camera,   settings,   scene.render, objects, scanline_lists, ShadeContext{scene.lights, samples},
                       integrator, PixelSampler(settings.samples_per_pixel)};
    Image image(settings.width, settings.height);
    const int bands = (settings.height + kBandRows - 1) / kBandRows;
    std::atomic<std::uint64_t> tests{0};
    std::atomic<std::uint64_t> nonfinite{0};
    std::atomic<std::uint64_t> traced{0};
    std::atomic<std::uint64_t> spans{0};
    const auto add_counts = [&](const BandRenderer& band) {
        tests += band.element_tests();
        traced += band.pixels_traced();
        nonfinite += band.nonfinite_samples();
        spans += band.volume_spans();
    };
    BandEdgeCorners edge_corners;
    if (scene.render.refines()) {
        edge_corners = band_edge_corners(settings, bands);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edge_corners.rows.size(), 1),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                              BandRenderer band(inputs);
                              for (std::size_t r = range.begin(); r < range.end(); ++r)
                                  band.trace_corners(edge_corners.rows[r], edge_corners.columns,
                                                     &edge_corners.values[r * edge_corners.columns.size()]);
                              add_counts(band);
                          });
        inputs.edge_corners = &edge_corners;
    }
    std::atomic<int> rows_done{0};
    std::mutex progress_mutex;
    tbb::parallel_for(tbb::blocked_range<int>(0, bands, 1), [&](const tbb::blocked_range<int>& range) {
        BandRenderer band(inputs);
        for (int b = range.begin(); b < range.end(); ++b) {
            const int row_begin = b * kBandRows;
            const int row_end = std::min(settings.height, row_begin + kBandRows);
            band.render_rows(row_begin, row_end, image);
            const int done = rows_done += row_end - row_begin;
            if (progress) {
                std::lock_guard lock(progress_mutex);
                progress(done, settings.height);
            }
        }
        add_counts(band);
    });

    if (stats) {
        stats->prepare_ms = prepare_ms;
        stats->render_ms = milliseconds_since(render_start);
        stats->pixels_traced = traced;
        stats->rays = traced * static_cast<std::uint64_t>(settings.samples_per_pixel);
        stats->element_tests = tests;
        stats->volume_spans = spans;
        stats->nonfinite_samples = nonfinite;
        stats->objects_in_view = objects_in_view;
    }
    return image;
}

}  // namespace hexray
