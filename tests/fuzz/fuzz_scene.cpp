// Scene files: the input is read as scene.toml in a private folder that also
// holds small data files for it to name (grid.xyz, grid.q, volume.vti,
// volume.nrrd, mesh.obj, mesh.ply, preset.json; hexray's own writers make
// the grid and volumes).
//
// Two things a fuzzed scene may not do, which the harness checks before
// reading it (with the same TOML parser, so escapes cannot slip past):
// - name a file outside the folder: a string starting with '/' or '~', or
//   holding "..", skips the input;
// - ask for big generated data: scene keys legitimately allow 1024³-node
//   grids and 4096-segment spheres, which would only test the machine's
//   memory. Generated sources (64³ nodes when `dims` is absent) and shape
//   segments are summed, and an input over kMaxNodes is skipped.

#include <toml++/toml.h>

#include <array>
#include <cmath>

#include "fuzz_common.h"
#include "grid/analytic_volume.h"
#include "grid/curvilinear_generators.h"
#include "io/plot3d_writer.h"
#include "io/scene_file.h"
#include "io/volume_file.h"

namespace {

constexpr double kMaxNodes = 1 << 19;

struct Budget {
    double nodes = 0;
    bool outside_folder = false;
};

void check_string(const std::string& s, Budget& budget) {
    if (s.starts_with('/') || s.starts_with('~') || s.find("..") != std::string::npos) budget.outside_folder = true;
}

double dims_product(const toml::node* dims) {
    const auto* array = dims ? dims->as_array() : nullptr;
    if (!array) return 64.0 * 64.0 * 64.0;
    double product = 1;
    for (const auto& d : *array) {
        const double v = d.value<double>().value_or(1.0);
        product *= std::isfinite(v) ? std::max(1.0, std::abs(v)) : 1e30;
    }
    return product;
}

void walk(const toml::node& node, Budget& budget);

void walk_table(const toml::table& table, Budget& budget) {
    if (const auto source = table["source"].value<std::string>(); source && source->starts_with("generate:"))
        budget.nodes += dims_product(table.get("dims"));
    if (const auto segments = table["segments"].value<double>())
        budget.nodes += std::isfinite(*segments) ? *segments * *segments : 1e30;
    for (const auto& [key, value] : table) {
        check_string(std::string(key.str()), budget);
        walk(value, budget);
    }
}

void walk(const toml::node& node, Budget& budget) {
    if (const auto* table = node.as_table()) return walk_table(*table, budget);
    if (const auto* array = node.as_array()) {
        for (const auto& item : *array) walk(item, budget);
        return;
    }
    if (const auto* s = node.as_string()) check_string(s->get(), budget);
}

// Whether the harness lets read_scene see this input (see the top).
bool within_limits(std::string_view text) {
    try {
        const toml::table doc = toml::parse(text);
        Budget budget;
        walk_table(doc, budget);
        return !budget.outside_folder && budget.nodes <= kMaxNodes;
    } catch (const toml::parse_error&) {
        return true;  // read_scene reports it; nothing gets loaded
    }
}

void write_data_files() {
    using namespace hexray;
    const GeneratedCurvilinear made = make_curvilinear({"o_grid_cylinder", GridDims{8, 4, 2}});
    const auto grid_path = fuzz::work_dir() / "grid.xyz";
    write_plot3d_grid(grid_path, std::span(&made.grid, 1), {});
    write_plot3d_solution(fuzz::work_dir() / "grid.q", std::span(&*made.solution, 1), {});

    AnalyticVolumeRequest request;
    request.name = "sphere_distance";
    request.dims = GridDims{4, 4, 4};
    const RectilinearGrid volume = make_analytic_volume(request);
    write_volume(fuzz::work_dir() / "volume.vti", volume);
    write_volume(fuzz::work_dir() / "volume.nrrd", volume);

    fuzz::write_file("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
    fuzz::write_file("mesh.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    fuzz::write_file("preset.json",
                     "[{\"Name\": \"Two\", \"ColorSpace\": \"RGB\", \"RGBPoints\": [0, 0, 0, 1, 1, 1, 0, 0]}]\n");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    write_data_files();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hexray;
    const std::string_view text = fuzz::as_text(data, size);
    if (!within_limits(text)) return 0;
    const auto path = fuzz::write_file("scene.toml", text);
    fuzz::expect_input_error_only([&] { read_scene(path); });
    return 0;
}
