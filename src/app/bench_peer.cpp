#include "app/bench_peer.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "resample/output_box.h"

namespace hexray {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPython = "/usr/bin/python3";

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// bench/vtk_bench_peer.py beside the source tree the executable was built
// in (build/hexray → bench/), else under the current folder.
fs::path peer_script() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    for (const fs::path& base : {exe.parent_path().parent_path(), fs::current_path(ec)}) {
        const fs::path script = base / "bench" / "vtk_bench_peer.py";
        if (fs::is_regular_file(script, ec)) return script;
    }
    return {};
}

// VTK's offscreen window still wants an X display: the one there is, or xvfb-run's.
std::string display_prefix() {
    if (std::getenv("DISPLAY")) return "";
    return "xvfb-run -a ";
}

void write_raw(const fs::path& path, const void* data, std::size_t bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

// The first block (every bench dataset has one) as raw little-endian arrays
// and the JSON spec the script reads.
fs::path write_spec(const BenchDataset& d, const BenchFrameSettings& settings, const fs::path& folder) {
    const CurvilinearGrid& g = *d.blocks.front();
    std::vector<double> xyz;
    for (const glm::dvec3& p : g.points()) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    std::vector<float> values = g.field(d.field).values;
    for (std::size_t n = 0; n < values.size(); ++n)
        if (!g.is_valid(n)) values[n] = std::numeric_limits<float>::quiet_NaN();
    write_raw(folder / "points.f64", xyz.data(), xyz.size() * sizeof(double));
    write_raw(folder / "values.f32", values.data(), values.size() * sizeof(float));
    const GridDims i1 = scaled_dims(g.dims(), 1.0), i2 = scaled_dims(g.dims(), 2.0);
    nlohmann::json spec{{"dims", {g.dims().nx, g.dims().ny, g.dims().nz}},
                        {"points", (folder / "points.f64").string()},
                        {"values", (folder / "values.f32").string()},
                        {"field", d.field},
                        {"range", {d.field_min, d.field_max}},
                        {"opacity_unit", d.opacity_unit},
                        {"eye", {d.camera.eye.x, d.camera.eye.y, d.camera.eye.z}},
                        {"look_at", {d.camera.look_at.x, d.camera.look_at.y, d.camera.look_at.z}},
                        {"up", {d.camera.up.x, d.camera.up.y, d.camera.up.z}},
                        {"fov", d.camera.fov_degrees},
                        {"size", settings.size},
                        {"frames", settings.timed_frames},
                        {"interpolate1", {i1.nx, i1.ny, i1.nz}},
                        {"interpolate2", {i2.nx, i2.ny, i2.nz}},
                        {"out", folder.string()}};
    std::ofstream(folder / "spec.json") << spec.dump();
    return folder / "spec.json";
}

std::string run_captured(const std::string& command, int& status) {
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) {
        status = -1;
        return out;
    }
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    status = pclose(pipe);
    return out;
}

// VTK's framebuffer as the script saved it: RGB bytes, bottom row first,
// the values VTK composited (no colour-space encoding), opaque over black.
Image read_vtk_rgb(const fs::path& path, int size) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
        throw std::runtime_error(path.string() + ": a frame of " + std::to_string(bytes.size()) + " bytes expected");
    Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const std::size_t at = (static_cast<std::size_t>(size - 1 - y) * static_cast<std::size_t>(size) +
                                    static_cast<std::size_t>(x)) * 3;
            image.at(x, y) = glm::vec4(bytes[at] / 255.0f, bytes[at + 1] / 255.0f, bytes[at + 2] / 255.0f, 1.0f);
        }
    return image;
}

BenchResult peer_result(const BenchDataset& d, const nlohmann::json& row, const Image& frame, const Image& reference) {
    BenchResult r;
    r.dataset = d.name;
    r.renderer = "vtk 9.1";
    r.representation = row.at("representation").get<std::string>();
    r.method = row.at("method").get<std::string>();
    r.integration = "sampled";
    r.label = r.representation + " " + r.method;
    r.dims = row.at("dims").get<std::string>();
    r.nodes = row.at("nodes").get<std::uint64_t>();
    r.prepare_ms = row.at("prepare_ms").get<double>();
    r.frame_ms = row.at("frame_ms").get<double>();
    r.peak_bytes = row.value("peak_bytes", std::int64_t{0});
    r.value_min = row.at("value_min").get<double>();
    r.value_max = row.at("value_max").get<double>();
    const ImageError e = image_error(frame, reference);
    r.image_rmse = e.rmse, r.image_max = e.max;
    r.frame = "frames/" + d.name + "-vtk-" + r.representation + ".png";
    return r;
}

}  // namespace

bool vtk_peer_available(std::vector<std::string>& notes) {
    int status = 0;
    run_captured(std::string(kPython) + " -c 'import vtk' 2>/dev/null", status);
    if (status != 0) {
        notes.push_back("vtk: /usr/bin/python3 cannot import vtk (apt-get install python3-vtk9): VTK's rows are left out");
        return false;
    }
    if (peer_script().empty()) {
        notes.push_back("vtk: bench/vtk_bench_peer.py not found beside the build or here: VTK's rows are left out");
        return false;
    }
    if (!std::getenv("DISPLAY") && std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
        notes.push_back("vtk: no X display and no xvfb-run (apt-get install xvfb): VTK's rows are left out");
        return false;
    }
    return true;
}

std::vector<BenchResult> vtk_peer_rows(const BenchDataset& d, const BenchFrameSettings& settings,
                                       const Image& reference, std::vector<std::string>& notes,
                                       std::vector<std::pair<std::string, Image>>& frames) {
    std::error_code ec;
    const fs::path folder = fs::temp_directory_path() / ("hexray-bench-vtk-" + std::to_string(getpid()) + "-" + d.name);
    fs::create_directories(folder, ec);
    std::vector<BenchResult> rows;
    try {
        const fs::path spec = write_spec(d, settings, folder);
        int status = 0;
        const std::string out = run_captured(display_prefix() + kPython + " " + quoted(peer_script().string()) + " " +
                                                 quoted(spec.string()) + " 2>" + quoted((folder / "stderr").string()),
                                             status);
        if (status != 0) throw std::runtime_error("the script failed (exit " + std::to_string(status) + ")");
        const nlohmann::json answer = nlohmann::json::parse(out);
        for (const nlohmann::json& row : answer.at("rows")) {
            const Image frame = read_vtk_rgb(row.at("rgb").get<std::string>(), settings.size);
            BenchResult r = peer_result(d, row, frame, reference);
            frames.emplace_back(r.frame, frame);
            rows.push_back(std::move(r));
        }
    } catch (const std::exception& e) {
        notes.push_back("vtk: " + d.name + ": " + e.what() + "; its VTK rows are left out");
        rows.clear();
    }
    fs::remove_all(folder, ec);
    return rows;
}

}  // namespace hexray
