#include "app/render_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <tbb/info.h>

#include "app/huge_page_heap.h"
#include "app/memory_budget.h"
#include "app/progress_bar.h"
#include "app/render_command_legend.h"
#include "app/thread_limit.h"
#include "app/stats_json.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_file.h"
#include "composite/colormap_presets.h"
#include "primitives/octree_volume.h"
#include "io/scene_file.h"
#include "io/scene_description.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

struct ImageSize {
    int width, height;
};

struct RenderTimes {
    Clock::time_point start, loaded, write_start, end;
};

std::filesystem::path output_path(const RenderOptions& options) {
    if (options.output) return *options.output;
    return std::filesystem::path("out") / (options.scene.stem().string() + ".png");
}

// The default folder is made when the image is ready; a folder the user
// named must already exist and take a new file, and is checked before
// anything is rendered.
void ensure_output_folder(const std::filesystem::path& out, bool may_create) {
    const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
    std::error_code ec;
    if (may_create && !std::filesystem::exists(folder, ec)) {
        std::filesystem::create_directories(folder, ec);
        if (ec) throw InputError(SourceLocation(folder), "cannot create the output folder: " + ec.message());
    }
    check_output_folder(out);
}

// --width or --height alone keeps the scene's aspect ratio; --scale then
// shrinks (or grows) both sides.
ImageSize resolved_size(const RenderOptions& options, int scene_width, int scene_height) {
    double w = scene_width, h = scene_height;
    if (options.width && options.height) w = *options.width, h = *options.height;
    else if (options.width) h = h * *options.width / w, w = *options.width;
    else if (options.height) w = w * *options.height / h, h = *options.height;
    const double scale = options.scale.value_or(1.0);
    const auto side = [&](double v) { return static_cast<int>(std::max(1.0, std::round(v * scale))); };
    const ImageSize size{side(w), side(h)};
    if (size.width > kMaxImageSide || size.height > kMaxImageSide)
        throw InputError(SourceLocation(options.scene),
                         "the image would be " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                             " pixels", "at most " + std::to_string(kMaxImageSide) + " a side (lower --scale)");
    return size;
}

// Sized from the scene's descriptions before anything they name is loaded.
void check_render_memory(const RenderOptions& options, const SceneDescription& description) {
    const std::uint64_t limit = memory_limit(options.max_memory);
    check_memory_budget(estimate_render_memory(description, description.image.width, description.image.height), limit,
                        options.scene);
}

// The octrees' size and build time (part of load_ms), summed over every octree volume.
void add_octree_stats(const Scene& scene, StatsJson& json) {
    long long leaves = 0, samples = 0;
    int depth = -1;
    double build_ms = 0.0;
    for (const auto& object : scene.objects)
        if (const auto* octree = dynamic_cast<const OctreeVolume*>(object.get())) {
            leaves += static_cast<long long>(octree->tree().leaves.size());
            samples += static_cast<long long>(octree->tree().sample_count);
            depth = std::max(depth, octree->tree().depth);
            build_ms += std::chrono::duration<double, std::milli>(octree->tree().build_time).count();
        }
    if (depth < 0) return;
    json.add("octree_samples", samples);
    json.add("octree_leaves", leaves);
    json.add("octree_depth", depth);
    json.add("octree_build_ms", build_ms);
}

void print_stats(const RenderOptions& options, const Scene& scene, const std::filesystem::path& out,
                 const FrameStats& frame, const RenderTimes& times) {
    StatsJson json;
    json.add("scene", options.scene.string());
    json.add("output", out.string());
    json.add("width", scene.image.width);
    json.add("height", scene.image.height);
    json.add("samples_per_pixel", scene.image.samples_per_pixel);
    json.add("threads", static_cast<long long>(options.threads.value_or(tbb::info::default_concurrency())));
    json.add("objects", static_cast<long long>(scene.objects.size()));
    json.add("pixels_traced", static_cast<long long>(frame.pixels_traced));
    json.add("rays", static_cast<long long>(frame.rays));
    json.add("element_tests", static_cast<long long>(frame.element_tests));
    json.add("volume_spans", static_cast<long long>(frame.volume_spans));
    json.add("nonfinite_samples", static_cast<long long>(frame.nonfinite_samples));
    add_octree_stats(scene, json);
    json.add("load_ms", ms_between(times.start, times.loaded));
    json.add("prepare_ms", frame.prepare_ms);
    json.add("render_ms", frame.render_ms);
    json.add("write_ms", ms_between(times.write_start, times.end));
    json.add("total_ms", ms_between(times.start, times.end));
    std::printf("%s\n", json.str().c_str());
}

}  // namespace

void list_presets() {
    for (const ColormapPreset& preset : colormap_presets())
        std::printf("%-13s %s\n", std::string(preset.name).c_str(), std::string(preset.source).c_str());
}

int run_render(const RenderOptions& options) {
    if (options.list_presets) {
        list_presets();
        return 0;
    }
    if (options.scene.empty()) throw InputError("render: a scene file is required (hexray render SCENE.toml)");
    const auto start = Clock::now();
    // The volume's arrays, the frame's image and the bands' buffers are
    // large and fresh: in huge pages their first touches cost a few faults,
    // not one per 4 KiB (20 µs each here: a 512² float image's 1024 pages
    // were a fifth of a 90 ms frame).
    prepare_heap_for_large_arrays(kLargeArrayHeapReserve);
    const auto thread_limit = limit_threads(options.threads);
    // Before the scene loads, so that `render_ms` is the frame's own time, as
    // a viewer's second frame (and VTK's timed frames, after an untimed
    // first) would be.
    start_thread_pool();
    if (options.output && !is_supported_image_extension(*options.output))
        throw InputError(SourceLocation(*options.output),
                         "unsupported image format '" + options.output->extension().string() + "'",
                         ".png, .tif, .tiff or .exr");

    // Every check that needs no rendering comes first: a bad output fails at once.
    const std::filesystem::path out = output_path(options);
    if (options.output) ensure_output_folder(out, false);

    std::vector<SceneOverride> overrides;
    for (const std::string& o : options.overrides) overrides.push_back(parse_scene_override(o));
    SceneDescription description = parse_scene(options.scene, overrides);
    const ImageSize size = resolved_size(options, description.image.width, description.image.height);
    description.image.width = size.width;
    description.image.height = size.height;
    if (options.print_scene) {
        std::fputs(print_scene(description).c_str(), stdout);
        return 0;
    }
    check_render_memory(options, description);
    Scene scene = build_scene(description);
    if (!options.quiet)
        for (const std::string& w : scene.warnings) std::fprintf(stderr, "hexray: warning: %s\n", w.c_str());
    frame_camera(scene);
    const auto loaded = Clock::now();

    FrameStats frame;
    ProgressBar bar("rendering " + options.scene.filename().string(), ProgressBar::mode_for_stderr(options.quiet));
    Image image = render_frame(scene, &frame, [&](int done, int total) { bar.update(done, total); });
    bar.finish();
    // The frame is premultiplied and without the background.
    if (!scene.image.transparent_background) add_background(image, scene.image.background);
    // Likely a camera set up wrong (looking away): say so once, rather than
    // leave the user wondering at an empty image.
    if (!options.quiet && !scene.objects.empty() && frame.objects_in_view == 0)
        std::fprintf(stderr, "hexray: warning: no object of %s is in view of the camera\n",
                     options.scene.string().c_str());
    draw_scene_legends(image, scene);

    ensure_output_folder(out, !options.output);
    const auto write_start = Clock::now();
    write_image(out, image);
    const auto end = Clock::now();

    if (!options.quiet && !options.stats) std::printf("wrote %s\n", out.string().c_str());
    if (options.stats) print_stats(options, scene, out, frame, {start, loaded, write_start, end});
    return 0;
}

}  // namespace hexray
