#include "app/render_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/memory_budget.h"
#include "app/progress_bar.h"
#include "app/stats_json.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_file.h"
#include "io/legend.h"
#include "primitives/volume_primitive.h"
#include "io/scene_file.h"
#include "io/scene_description.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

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

// M §6's colour legend: the transfer function of the scene's first volume.
void draw_scene_legend(const Scene& scene, Image& image) {
    for (const auto& object : scene.objects)
        if (const auto* volume = dynamic_cast<const VolumePrimitive*>(object.get())) {
            LegendOptions options;
            options.title = scene.image.legend_title;
            draw_legend(image, volume->style().transfer, options);
            return;
        }
}

// Sized from the scene's descriptions before anything they name is loaded.
void check_render_memory(const RenderOptions& options, const SceneDescription& description) {
    const std::uint64_t limit = memory_limit(options.max_memory);
    const int width = options.width.value_or(description.image.width);
    const int height = options.height.value_or(description.image.height);
    check_memory_budget(estimate_render_memory(description, width, height), limit, options.scene);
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
    json.add("nonfinite_samples", static_cast<long long>(frame.nonfinite_samples));
    json.add("load_ms", ms_between(times.start, times.loaded));
    json.add("prepare_ms", frame.prepare_ms);
    json.add("render_ms", frame.render_ms);
    json.add("write_ms", ms_between(times.write_start, times.end));
    json.add("total_ms", ms_between(times.start, times.end));
    std::printf("%s\n", json.str().c_str());
}

}  // namespace

int run_render(const RenderOptions& options) {
    const auto start = Clock::now();
    std::unique_ptr<tbb::global_control> thread_limit;
    if (options.threads)
        thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                             static_cast<std::size_t>(*options.threads));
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
    if (options.width) description.image.width = *options.width;
    if (options.height) description.image.height = *options.height;
    if (options.print_scene) {
        std::fputs(print_scene(description).c_str(), stdout);
        return 0;
    }
    check_render_memory(options, description);
    Scene scene = build_scene(description);
    if (!options.quiet)
        for (const std::string& w : scene.warnings) std::fprintf(stderr, "hexray: warning: %s\n", w.c_str());
    const auto loaded = Clock::now();

    FrameStats frame;
    ProgressBar bar("rendering", !options.quiet && ProgressBar::stderr_is_terminal());
    Image image = render_frame(scene, &frame, [&](int done, int total) { bar.update(done, total); });
    bar.finish();
    add_background(image, scene.image.background);  // the frame is premultiplied and without it
    // Likely a camera set up wrong (none given, or looking away): say so
    // once, rather than leave the user wondering at an empty image.
    if (!options.quiet && !scene.objects.empty() && frame.objects_in_view == 0)
        std::fprintf(stderr, "hexray: warning: no object of %s is in view of the camera\n",
                     options.scene.string().c_str());
    if (scene.image.legend) draw_scene_legend(scene, image);

    ensure_output_folder(out, !options.output);
    const auto write_start = Clock::now();
    write_image(out, image);
    const auto end = Clock::now();

    if (!options.quiet && !options.stats) std::printf("wrote %s\n", out.string().c_str());
    if (options.stats) print_stats(options, scene, out, frame, {start, loaded, write_start, end});
    return 0;
}

}  // namespace hexray
