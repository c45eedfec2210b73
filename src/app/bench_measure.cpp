#include "app/bench_measure.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "composite/transfer_function.h"
#include "grid/curvilinear_generators.h"
#include "grid/curvilinear_sampler.h"
#include "grid/rectilinear_sampler.h"
#include "grid/octree.h"
#include "primitives/curvilinear_volume.h"
#include "primitives/octree_volume.h"
#include "primitives/rectilinear_volume.h"
#include "resample/block_choice.h"
#include "resample/octree_build.h"
#include "resample/output_box.h"
#include "resample/resample_grid.h"
#include "resample/splat_grid.h"
#include "resample/splat_radius.h"
#include "resample/structured_points.h"
#include "scanline/frame.h"

namespace hexray {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// /proc/self/status's line `key` ("VmHWM:"), bytes; 0 where absent.
std::int64_t status_bytes(const std::string& key) {
    std::ifstream in("/proc/self/status");
    std::string word;
    while (in >> word)
        if (word == key) {
            std::int64_t kib = 0;
            in >> kib;
            return kib * 1024;
        }
    return 0;
}

// Resets VmHWM to the current resident set (Linux ≥ 4.0); false where it cannot.
bool reset_peak_rss() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return static_cast<bool>(out);
}

std::vector<CurvilinearBlock> all_blocks(const BenchDataset& d) {
    std::vector<CurvilinearBlock> blocks;
    for (const auto& g : d.blocks) blocks.push_back({g.get(), std::nullopt});
    return blocks;
}

VolumeStyle bench_style(const BenchDataset& d) {
    VolumeStyle style;
    style.transfer = TransferFunction::paper(d.field_min, d.field_max, d.opacity_unit);
    style.colors_field = d.field;
    return style;
}

// Every row's frame but for what the row varies: R's 128² view, one ray per
// pixel, every pixel traced unless the row refines adaptively.
Scene bench_scene(const BenchDataset& d, int size) {
    Scene scene;
    scene.image.width = scene.image.height = size;
    scene.camera = d.camera;
    scene.lights = default_lights(scene.camera);
    scene.default_lights = true;
    scene.render.adaptive_tolerance = 0.0;
    return scene;
}

std::string dims_text(GridDims g) {
    return std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" + std::to_string(g.nz);
}

// A representation made ready to render, and how to ask it for a value.
struct Prepared {
    std::vector<std::unique_ptr<Renderable>> objects;
    std::function<std::optional<double>(const glm::dvec3&, LocatorHint&)> value;
    std::shared_ptr<const RectilinearGrid> rectilinear;  // resampled and splatted rows
    std::unique_ptr<RectilinearSampler> rectilinear_sampler;
    std::unique_ptr<CurvilinearSampler> curvilinear_sampler;
    std::shared_ptr<const Octree> octree;  // octree rows
    std::shared_ptr<const CurvilinearSampler> octree_sampler;
    double value_min = 0.0, value_max = 0.0;
    std::string dims;
    std::uint64_t nodes = 0;
};

void prepare_direct(const BenchDataset& d, const BenchRow& row, Prepared& p) {
    CurvilinearVolumeSettings settings;
    settings.field = d.field;
    settings.interpolation = row.method;
    settings.strategy = row.strategy;
    const VolumeStyle style = bench_style(d);
    std::uint32_t group = 0;
    for (std::size_t b = 0; b < d.blocks.size(); ++b) {
        auto volume = std::make_unique<CurvilinearVolume>(d.blocks[b], settings, style);
        if (b == 0) group = volume->volume_group();
        else volume->set_volume_group(group);
        p.objects.push_back(std::move(volume));
        p.nodes += d.blocks[b]->node_count();
    }
    p.value_min = d.field_min, p.value_max = d.field_max;
    p.dims = d.blocks.size() == 1 ? dims_text(d.blocks.front()->dims()) : std::to_string(d.blocks.size()) + " blocks";
}

OutputBox interpolate_box(const BenchDataset& d, const CurvilinearSampler& sampler, double scale) {
    return sampled_bounds_box(sampler.bounds_min(), sampler.bounds_max(), scaled_dims(own_dims(all_blocks(d)), scale),
                              d.name);
}

RectilinearGrid resampled(const BenchDataset& d, const BenchRow& row) {
    const CurvilinearSampler sampler(all_blocks(d), d.field, row.method);
    const double scale = row.representation == BenchRepresentation::interpolate1 ? 1.0 : 2.0;
    return resample_grid(interpolate_box(d, sampler, scale), d.field,
                         [&](const glm::dvec3& q, LocatorHint& h) { return sampler.value(q, h); });
}

// M's Gaussian A-buffer (σ = r/2, r the mean of the smallest and largest
// output cell: M §4.5's multiplier 1) onto Interpolate-2's planes; with
// `adaptive_radius` each point's r is its own grid spacing (M §6, `hexray
// splat --adaptive-radius`).
RectilinearGrid splatted(const BenchDataset& d, bool adaptive_radius) {
    SplatPoints points;
    std::vector<double> spacing;
    for (const auto& g : d.blocks)
        append_structured_points(*g, d.field, all_cells(g->dims()), points, adaptive_radius ? &spacing : nullptr);
    const CurvilinearSampler bounds(all_blocks(d), d.field, Interpolation::nearest);
    const OutputBox box = interpolate_box(d, bounds, 2.0);
    std::array<std::vector<double>, 3> planes{box.planes(0), box.planes(1), box.planes(2)};
    SplatSettings settings;
    settings.filter = SplatFilter::gaussian;
    settings.radius = grid_filter_radius(planes, 1.0, d.name);
    if (adaptive_radius) points.radii = adaptive_radii(spacing, 1.0, settings.radius);
    return splat_points(points, std::move(planes), settings, d.field).grid;
}

void prepare_rectilinear(const BenchDataset& d, const BenchRow& row, Prepared& p) {
    p.rectilinear = std::make_shared<const RectilinearGrid>(
        row.representation == BenchRepresentation::splatted ? splatted(d, row.adaptive_radius) : resampled(d, row));
    RectilinearVolumeSettings settings;
    settings.field = d.field;
    settings.interpolation = row.method;
    p.objects.push_back(std::make_unique<RectilinearVolume>(p.rectilinear, settings, Transform{}, bench_style(d)));
    const RectilinearGrid& g = *p.rectilinear;
    const auto& values = g.field(d.field).values;
    p.value_min = std::numeric_limits<double>::infinity(), p.value_max = -p.value_min;
    for (std::size_t n = 0; n < values.size(); ++n)
        if (g.is_valid(n) && std::isfinite(values[n])) {
            p.value_min = std::min(p.value_min, static_cast<double>(values[n]));
            p.value_max = std::max(p.value_max, static_cast<double>(values[n]));
        }
    p.dims = dims_text(g.dims());
    p.nodes = g.node_count();
}

// R §6: the grid's nodes inserted one by one, a node split past
// kBenchOctreeMaxSamples (scenes/octree.toml's 8), each leaf's corners from
// the isoparametric sampler. Its isoparametric row is `sampling =
// "original"`: the tree only finds the cell, the grid gives the value.
constexpr std::size_t kBenchOctreeMaxSamples = 8;

void prepare_octree(const BenchDataset& d, const BenchRow& row, Prepared& p) {
    p.octree_sampler = std::make_shared<const CurvilinearSampler>(all_blocks(d), d.field, Interpolation::isoparametric);
    std::vector<const CurvilinearGrid*> grids;
    for (const auto& g : d.blocks) grids.push_back(g.get());
    p.octree = std::make_shared<const Octree>(build_octree(grids, *p.octree_sampler, kBenchOctreeMaxSamples));
    OctreeVolumeSettings settings;
    settings.sampling = row.method == Interpolation::isoparametric ? OctreeSampling::original : OctreeSampling::leaf;
    settings.boundary = row.empty_boundary ? OctreeBoundary::empty : OctreeBoundary::grid;
    p.objects.push_back(std::make_unique<OctreeVolume>(p.octree, p.octree_sampler, settings, bench_style(d)));
    p.value_min = std::numeric_limits<double>::infinity(), p.value_max = -p.value_min;
    for (const OctreeLeaf& leaf : p.octree->leaves)
        for (double v : leaf.corners)
            if (std::isfinite(v)) p.value_min = std::min(p.value_min, v), p.value_max = std::max(p.value_max, v);
    p.dims = std::to_string(p.octree->leaves.size()) + " leaves, depth " + std::to_string(p.octree->depth);
    p.nodes = p.octree->nodes.size();
}

// The leaf holding p (the upper child on a splitting plane, as the build
// files samples), trilinear in its corners; none outside the root; in a
// leaf with a corner outside the grid, the grid's value (`grid`, null for
// boundary = "empty": none).
std::optional<double> octree_leaf_value(const Octree& tree, const CurvilinearSampler* grid, const glm::dvec3& q,
                                        LocatorHint& hint) {
    const OctreeNode* node = &tree.root();
    if (glm::any(glm::lessThan(q, node->lo)) || glm::any(glm::greaterThan(q, node->hi))) return std::nullopt;
    while (!node->is_leaf()) {
        const glm::dvec3 mid = 0.5 * (node->lo + node->hi);
        const std::uint32_t octant = (q.x >= mid.x ? 1u : 0u) | (q.y >= mid.y ? 2u : 0u) | (q.z >= mid.z ? 4u : 0u);
        node = &tree.nodes[node->first_child + octant];
    }
    const OctreeLeaf& leaf = tree.leaves[node->leaf];
    if (!leaf.is_complete()) return grid ? grid->value(q, hint) : std::nullopt;
    return octree_trilinear(leaf.corners, (q - node->lo) / (node->hi - node->lo));
}

Prepared prepare(const BenchDataset& d, const BenchRow& row) {
    Prepared p;
    switch (row.representation) {
        case BenchRepresentation::direct: prepare_direct(d, row, p); break;
        case BenchRepresentation::interpolate1:
        case BenchRepresentation::interpolate2:
        case BenchRepresentation::splatted: prepare_rectilinear(d, row, p); break;
        case BenchRepresentation::octree: prepare_octree(d, row, p); break;
    }
    return p;
}

// Outside the timed preparation: what answers the value probes.
void attach_value_query(const BenchDataset& d, const BenchRow& row, Prepared& p) {
    if (p.rectilinear) {
        p.rectilinear_sampler = std::make_unique<RectilinearSampler>(*p.rectilinear);
        const NamedField* field = &p.rectilinear->field(d.field);
        const RectilinearSampler* s = p.rectilinear_sampler.get();
        const Interpolation method = row.method;
        p.value = [s, field, method](const glm::dvec3& q, LocatorHint&) { return s->value(*field, q, method); };
        return;
    }
    if (p.octree && row.method != Interpolation::isoparametric) {
        const Octree* tree = p.octree.get();
        const CurvilinearSampler* grid = row.empty_boundary ? nullptr : p.octree_sampler.get();
        p.value = [tree, grid](const glm::dvec3& q, LocatorHint& h) { return octree_leaf_value(*tree, grid, q, h); };
        return;
    }
    p.curvilinear_sampler = std::make_unique<CurvilinearSampler>(all_blocks(d), d.field, row.method);
    const CurvilinearSampler* s = p.curvilinear_sampler.get();
    p.value = [s](const glm::dvec3& q, LocatorHint& h) { return s->value(q, h); };
}

ValueError value_error(const Prepared& p, const ValueProbes& probes) {
    ValueError e;
    double sum = 0.0;
    std::size_t answered = 0;
    LocatorHint hint;
    for (std::size_t i = 0; i < probes.points.size(); ++i) {
        const std::optional<double> v = p.value(probes.points[i], hint);
        if (!v || !std::isfinite(*v)) continue;
        const double d = *v - probes.truth[i];
        sum += d * d;
        e.max = std::max(e.max, std::abs(d));
        ++answered;
    }
    e.rmse = answered ? std::sqrt(sum / static_cast<double>(answered)) : 0.0;
    e.coverage = probes.points.empty() ? 0.0 : static_cast<double>(answered) / static_cast<double>(probes.points.size());
    return e;
}

// The median wall time of `frames` renders of the scene (the frame's own
// projection of the elements included); the last frame's image.
Image timed_frames(Scene& scene, int frames, double& median_ms) {
    std::vector<double> times;
    Image image;
    for (int f = 0; f < std::max(1, frames); ++f) {
        const auto start = Clock::now();
        image = render_frame(scene);
        times.push_back(ms_since(start));
    }
    std::sort(times.begin(), times.end());
    median_ms = times[times.size() / 2];
    add_background(image, glm::dvec3(0.0));
    return image;
}

}  // namespace

ImageError image_error(const Image& a, const Image& b) {
    if (a.width() != b.width() || a.height() != b.height())
        throw std::invalid_argument("image_error: the two images differ in size");
    ImageError e;
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < 4; ++c) {
                const double d = static_cast<double>(a.at(x, y)[c]) - static_cast<double>(b.at(x, y)[c]);
                sum += d * d;
                e.max = std::max(e.max, std::abs(d));
            }
    const double n = 4.0 * a.width() * a.height();
    e.rmse = n > 0.0 ? std::sqrt(sum / n) : 0.0;
    return e;
}

ValueProbes make_value_probes(const BenchDataset& d) {
    ValueProbes probes;
    if (!d.generator) return probes;
    const CurvilinearSampler sampler(all_blocks(d), d.field, Interpolation::isoparametric);
    const OutputBox box = interpolate_box(d, sampler, 2.0);
    const glm::dvec3 half = box.spacing() * 0.5;
    LocatorHint hint;
    for (std::size_t k = 0; k + 1 < box.dims.nz; ++k)
        for (std::size_t j = 0; j + 1 < box.dims.ny; ++j)
            for (std::size_t i = 0; i + 1 < box.dims.nx; ++i) {
                const glm::dvec3 q = box.node(i, j, k) + half;
                const double truth = curvilinear_analytic_value(*d.generator, q);
                if (!std::isfinite(truth) || !sampler.locate(q, hint)) continue;
                probes.points.push_back(q);
                probes.truth.push_back(truth);
            }
    return probes;
}

BenchReference render_reference(const BenchDataset& d, const BenchFrameSettings& settings) {
    BenchRow row;
    row.dataset = d.name;
    Prepared p = prepare(d, row);
    Scene scene = bench_scene(d, settings.size);
    scene.image.samples_per_pixel = 4;
    scene.render.step_scale = 1.0 / 16.0;
    scene.objects = std::move(p.objects);
    BenchReference reference;
    reference.frame = timed_frames(scene, 1, reference.frame_ms);
    return reference;
}

BenchMeasurement measure_row(const BenchDataset& d, const BenchRow& row, const BenchFrameSettings& settings,
                             const ValueProbes& probes, const Image& reference) {
    // What earlier rows freed goes back to the system first, so this row's
    // allocations raise the resident set again instead of reusing it unseen.
    malloc_trim(0);
    const bool peak_known = reset_peak_rss();
    const std::int64_t rss_before = status_bytes("VmRSS:");
    const auto start = Clock::now();
    Prepared p = prepare(d, row);
    BenchMeasurement m;
    m.prepare_ms = ms_since(start);

    Scene scene = bench_scene(d, settings.size);
    scene.render.integration = row.integration;
    if (row.adaptive) scene.render.adaptive_tolerance = RenderSettings{}.adaptive_tolerance;
    scene.objects = std::move(p.objects);
    m.frame = timed_frames(scene, settings.timed_frames, m.frame_ms);
    m.peak_bytes = peak_known ? std::max<std::int64_t>(0, status_bytes("VmHWM:") - rss_before) : 0;

    m.value_min = p.value_min, m.value_max = p.value_max;
    m.dims = p.dims;
    m.nodes = p.nodes;
    if (!probes.points.empty()) {
        attach_value_query(d, row, p);
        m.value_error = value_error(p, probes);
    }
    const ImageError e = image_error(m.frame, reference);
    m.image_rmse = e.rmse, m.image_max = e.max;
    return m;
}

}  // namespace hexray
