// Speed against error of the two integrations (composite/integration.h):
// for each scene, a reference traced sampled at 1/16 of the default step
// with 4 samples per pixel, then frames of both integrations at the step
// scaled from 4× to 1/8× the default ([render] step_scale, which scales the
// curvilinear cells' own steps too), 1 sample per pixel, every pixel traced
// (adaptive refinement off, so the error is the integration's alone).
//
// Error: 100 · sqrt(mean over pixels and R, G, B of (image − reference)²),
// the image as written (over the scene's background), full scale 1.0.
// Time: render_ms (the scanline loop), on the threads the machine has.
//
//   build/integration_error OUT_FOLDER [WIDTH] [SCENE_ID...]
// scene ids: shells (scenes/shells.toml), bluntfin (scenes/bluntfin_volume.toml
// with the shared data; skipped with a message when absent). Writes
// OUT_FOLDER/SCENE.dat (columns: integration step_scale render_ms rmse_pct)
// and each frame as OUT_FOLDER/SCENE_INTEGRATION_SCALE.png, for looking at.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/image.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "io/scene_overrides.h"
#include "scanline/frame.h"

namespace {

namespace fs = std::filesystem;

struct SceneCase {
    std::string id;
    fs::path file;
    std::vector<std::string> overrides;
};

struct Frame {
    hexray::Image image;
    double render_ms = 0.0;
};

Frame render(const SceneCase& c, int width, const std::string& integration, double scale, int samples) {
    std::vector<hexray::SceneOverride> overrides;
    for (const std::string& o : c.overrides) overrides.push_back(hexray::parse_scene_override(o));
    for (const std::string& o : {"render.integration=" + integration, "render.step_scale=" + std::to_string(scale),
                                 std::string("render.adaptive_tolerance=0"), "image.samples_per_pixel=" + std::to_string(samples),
                                 "image.width=" + std::to_string(width), "image.height=" + std::to_string(width)})
        overrides.push_back(hexray::parse_scene_override(o));
    hexray::Scene scene = hexray::read_scene(c.file, overrides);
    hexray::FrameStats stats;
    Frame f{hexray::render_frame(scene, &stats), stats.render_ms};
    hexray::add_background(f.image, scene.image.background);
    return f;
}

double rmse_rgb_pct(const hexray::Image& a, const hexray::Image& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int ch = 0; ch < 3; ++ch) {
                const double d = static_cast<double>(a.at(x, y)[ch]) - b.at(x, y)[ch];
                sum += d * d;
            }
    return 100.0 * std::sqrt(sum / (3.0 * a.width() * a.height()));
}

std::string scale_name(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", s);
    return buffer;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT_FOLDER [WIDTH] [shells|bluntfin ...]\n", argv[0]);
        return 2;
    }
    const fs::path out = argv[1];
    fs::create_directories(out);
    const int width = argc > 2 ? std::stoi(argv[2]) : 256;
    const fs::path source = HEXRAY_SOURCE_DIR, data = fs::path(HEXRAY_SHARED_DATA) / "bluntfin";
    std::vector<SceneCase> cases{
        {"shells", source / "scenes/shells.toml", {}},
        {"bluntfin",
         source / "scenes/bluntfin_volume.toml",
         {"object.0.grid=" + (data / "bluntfinxyz.bin").string(), "object.0.solution=" + (data / "bluntfinq.bin").string()}}};
    std::vector<std::string> wanted(argv + std::min(argc, 3), argv + argc);
    for (const SceneCase& c : cases) {
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.id) == wanted.end()) continue;
        if (c.id == "bluntfin" && !fs::exists(data / "bluntfinxyz.bin")) {
            std::fprintf(stderr, "skipped bluntfin: %s is absent\n", data.string().c_str());
            continue;
        }
        std::fprintf(stderr, "%s: reference (sampled, 1/16 step, 4 samples per pixel)...\n", c.id.c_str());
        const Frame reference = render(c, width, "sampled", 1.0 / 16.0, 4);
        hexray::write_image(out / (c.id + "_reference.png"), reference.image);
        std::ofstream dat(out / (c.id + ".dat"));
        dat << "# integration step_scale render_ms rmse_pct (" << c.id << ", " << width << "^2; reference "
            << reference.render_ms << " ms)\n";
        for (const std::string integration : {"preintegrated", "sampled"}) {
            for (const double scale : {4.0, 2.0, 1.0, 0.5, 0.25, 0.125}) {
                const Frame f = render(c, width, integration, scale, 1);
                const double e = rmse_rgb_pct(f.image, reference.image);
                dat << integration << ' ' << scale << ' ' << f.render_ms << ' ' << e << '\n';
                std::printf("%s %s step_scale %g: %.1f ms, RMSE %.4f%%\n", c.id.c_str(), integration.c_str(), scale,
                            f.render_ms, e);
                std::fflush(stdout);
                hexray::write_image(out / (c.id + "_" + integration + "_" + scale_name(scale) + ".png"), f.image);
            }
            dat << "\n\n";  // gnuplot: one data set per integration
        }
    }
    return 0;
}
