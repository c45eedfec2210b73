// [[object]] type = "octree_volume" (R §6): a curvilinear grid (any source
// io/grid_source_reader.h takes) turned into an octree of its nodes, drawn
// as a hierarchical rectilinear volume. Every block drawn goes into one
// octree. Keys of its own: field, interpolation (how the corners, or with
// sampling = "original" every value, come from the grid), max_samples,
// sampling, boundary, step, and the volume style's.

#include <algorithm>
#include <limits>

#include "grid/curvilinear_sampler.h"
#include "io/grid_source_reader.h"
#include "io/object_readers.h"
#include "primitives/octree_volume.h"
#include "resample/octree_build.h"

namespace hexray {
namespace {

constexpr std::int64_t kDefaultMaxSamples = 8;
constexpr std::int64_t kMaxMaxSamples = 1 << 20;

std::vector<std::string_view> kind_keys() {
    std::vector<std::string_view> keys{"type", "field", "interpolation", "max_samples", "sampling", "boundary", "step"};
    const auto style = volume_style_keys();
    keys.insert(keys.end(), style.begin(), style.end());
    return keys;
}

struct OctreeKeys {
    Interpolation interpolation = Interpolation::isoparametric;
    std::int64_t max_samples = kDefaultMaxSamples;
    OctreeVolumeSettings volume;
};

OctreeKeys read_keys(const TomlTable& object) {
    OctreeKeys k;
    const std::string method = object.string("interpolation", "isoparametric");
    const auto parsed = parse_interpolation(method);
    if (!parsed)
        object.fail("interpolation", "is '" + method + "'",
                    "\"nearest\", \"trilinear\", \"inverse_distance\" or \"isoparametric\"");
    k.interpolation = *parsed;
    k.max_samples = object.integer("max_samples", kDefaultMaxSamples);
    if (k.max_samples < 1 || k.max_samples > kMaxMaxSamples)
        object.fail("max_samples", "is " + std::to_string(k.max_samples),
                    "an integer from 1 to " + std::to_string(kMaxMaxSamples));
    const std::string sampling = object.string("sampling", "leaf");
    if (sampling != "leaf" && sampling != "original")
        object.fail("sampling", "is '" + sampling + "'", "\"leaf\" or \"original\"");
    k.volume.sampling = sampling == "leaf" ? OctreeSampling::leaf : OctreeSampling::original;
    const std::string boundary = object.string("boundary", "grid");
    if (boundary != "grid" && boundary != "empty") object.fail("boundary", "is '" + boundary + "'", "\"grid\" or \"empty\"");
    k.volume.boundary = boundary == "grid" ? OctreeBoundary::grid : OctreeBoundary::empty;
    k.volume.step = object.number("step", 0.0);
    if (object.has("step") && !(k.volume.step > 0.0)) object.fail("step", "is not positive", "a positive length");
    return k;
}

// The grids and the sampler over them, kept together: the sampler points into the grids.
struct SampledGrids {
    std::vector<CurvilinearGrid> grids;
    std::optional<CurvilinearSampler> sampler;
};

class OctreeVolumeDescription final : public ObjectDescription {
public:
    OctreeVolumeDescription(const TomlTable& object, const std::filesystem::path& folder)
        : keys_(object), source_(object, folder, kind_keys()) {
        field_ = object.has("field") ? std::optional(object.string("field")) : source_.default_field();
        settings_ = read_keys(object);
        style_ = read_volume_style(object, folder);
    }

    // The grid and its fields, the sampler's per-cell tables, and the tree
    // at its largest (max_octree_nodes).
    void estimate_memory(MemoryEstimate& estimate) const override {
        const std::uint64_t nodes = source_.estimate_memory(estimate);
        estimate.add("fields", saturating_multiply(nodes, 2 * kFieldBytesPerNode));
        estimate.add("per-cell tables", saturating_multiply(nodes, CurvilinearSampler::table_bytes_per_cell()));
        estimate.add("samples", saturating_multiply(nodes, sizeof(OctreeSample) + sizeof(std::uint32_t)));
        const auto max_samples = static_cast<std::uint64_t>(settings_.max_samples);
        estimate.add("octree", saturating_multiply(max_octree_nodes(nodes, max_samples), Octree::kBytesPerNode));
    }

    void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>& warnings) const override;

    toml::table to_toml() const override {
        toml::table out{{"type", "octree_volume"}};
        source_.print(out);
        if (field_) out.insert("field", *field_);
        out.insert("interpolation", std::string(to_string(settings_.interpolation)));
        out.insert("max_samples", settings_.max_samples);
        out.insert("sampling", settings_.volume.sampling == OctreeSampling::leaf ? "leaf" : "original");
        out.insert("boundary", settings_.volume.boundary == OctreeBoundary::grid ? "grid" : "empty");
        if (settings_.volume.step > 0.0) out.insert("step", settings_.volume.step);
        style_.print(out);
        return out;
    }

private:
    TomlTable keys_;
    GridSourceDescription source_;
    std::optional<std::string> field_;  // none: the VTK grid's first field
    OctreeKeys settings_;
    VolumeStyleDescription style_;
};

std::pair<double, double> valid_range(const std::vector<CurvilinearGrid>& grids, const std::string& field) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const CurvilinearGrid& grid : grids) {
        const NamedField& f = grid.field(field);
        for (std::size_t n = 0; n < f.values.size(); ++n)
            if (grid.is_valid(n) && std::isfinite(f.values[n])) {
                lo = std::min(lo, static_cast<double>(f.values[n]));
                hi = std::max(hi, static_cast<double>(f.values[n]));
            }
    }
    return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0};
}

void OctreeVolumeDescription::build(std::vector<std::unique_ptr<Renderable>>& objects,
                                    std::vector<std::string>& warnings) const {
    GridSourceDescription::Loaded loaded = source_.load();
    auto owned = std::make_shared<SampledGrids>();
    std::string field;
    for (std::size_t b = 0; b < loaded.blocks.size(); ++b) {
        if (!source_.selects(b)) continue;
        CurvilinearGrid& grid = loaded.blocks[b];
        field = field_.value_or(grid.fields().empty() ? "density" : grid.fields().front().name);
        source_.provide_field("field", field, grid, loaded.solutions.empty() ? nullptr : &loaded.solutions[b], warnings);
        owned->grids.push_back(std::move(grid));
    }
    std::vector<CurvilinearBlock> blocks;
    std::vector<const CurvilinearGrid*> grids;
    for (const CurvilinearGrid& g : owned->grids) {
        blocks.push_back({&g, std::nullopt});
        grids.push_back(&g);
    }
    owned->sampler.emplace(std::move(blocks), field, settings_.interpolation);
    std::size_t usable = 0;
    for (std::uint32_t b = 0; b < owned->sampler->block_count(); ++b) usable += owned->sampler->cells(b).usable_cell_count();
    if (usable == 0)
        keys_.fail(source_.grid_key(),
                   "has no cell to draw: every cell touches a blanked node, a non-finite coordinate or a "
                   "non-finite value of '" + field + "'",
                   "at least one cell whose 8 corners are valid");
    auto tree = std::make_shared<const Octree>(
        build_octree(grids, *owned->sampler, static_cast<std::size_t>(settings_.max_samples)));
    const auto [lo, hi] = valid_range(owned->grids, field);
    const VolumeStyle style = style_.build(StyleFields{field, lo, hi, "", 0.0, 1.0});
    // Leaf sampling asks the grid too, in the leaves across its boundary
    // (primitives/octree_volume.h), unless those are left empty: then the grids go once the tree is built.
    std::shared_ptr<const CurvilinearSampler> sampler;
    if (settings_.volume.sampling == OctreeSampling::original || settings_.volume.boundary == OctreeBoundary::grid)
        sampler = {owned, &*owned->sampler};
    objects.push_back(std::make_unique<OctreeVolume>(std::move(tree), std::move(sampler), settings_.volume, style));
}

}  // namespace

std::unique_ptr<ObjectDescription> parse_octree_volume_object(const TomlTable& object,
                                                              const std::filesystem::path& scene_folder) {
    return std::make_unique<OctreeVolumeDescription>(object, scene_folder);
}

}  // namespace hexray
