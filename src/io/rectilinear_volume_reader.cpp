// [[object]] type = "rectilinear_volume": a volume file or a generated field.

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "grid/analytic_volume.h"
#include "io/object_readers.h"
#include "io/volume_file.h"
#include "primitives/rectilinear_volume.h"

namespace hexray {
namespace {

// The keys, by source: every source's, a file's, a generated field's.
constexpr std::string_view kCommonKeys[] = {"type", "field", "color_field", "interpolation", "step", "skip_empty",
                                            "sharp_features", "transform"};
constexpr std::string_view kFileKeys[] = {"file"};
constexpr std::string_view kGeneratedKeys[] = {"source", "dims", "min", "max", "stretched"};

// Memory: a node is a float (4) plus the validity mask (1); a file holds a
// value in as little as one byte (uint8), so each file byte may become a
// node, and the file is read whole first.
constexpr std::uint64_t kVolumeBytesPerNode = 4 + 1;

std::vector<std::string_view> keys_for(std::span<const std::string_view> source_keys) {
    std::vector<std::string_view> keys(std::begin(kCommonKeys), std::end(kCommonKeys));
    keys.insert(keys.end(), source_keys.begin(), source_keys.end());
    const auto style = volume_style_keys();
    keys.insert(keys.end(), style.begin(), style.end());
    return keys;
}

AnalyticVolumeRequest read_request(const TomlTable& object) {
    const std::string source = object.string("source");
    const auto name = generator_name(source);
    if (!name) object.fail("source", "is '" + source + "'", "\"generate:NAME\", NAME one of the analytic volumes");
    AnalyticVolumeRequest request;
    request.name = *name;
    if (object.has("dims")) request.dims = read_grid_dims(object, "dims");
    request.min = object.vec3("min", request.min);
    request.max = object.vec3("max", request.max);
    request.stretched = object.boolean("stretched", false);
    for (int a = 0; a < 3; ++a)
        if (!(request.max[a] > request.min[a])) object.fail("max", "is not above min on every axis", "max > min");
    AnalyticVolumeRequest probe = request;  // the generator's own checks, on a few nodes
    probe.dims = GridDims{2, 2, 2};
    try {
        make_analytic_volume(probe);
    } catch (const std::invalid_argument& e) {
        object.fail("source", e.what());
    }
    return request;
}

std::pair<double, double> valid_range(const RectilinearGrid& grid, const NamedField& field) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t n = 0; n < field.values.size(); ++n) {
        if (!grid.is_valid(n) || !std::isfinite(field.values[n])) continue;
        lo = std::min(lo, static_cast<double>(field.values[n]));
        hi = std::max(hi, static_cast<double>(field.values[n]));
    }
    return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 1.0};
}

std::string field_name(const TomlTable& object, std::string_view key, const std::optional<std::string>& name,
                       const RectilinearGrid& grid) {
    if (!name) return key == "field" ? grid.fields().front().name : std::string();
    if (!grid.has_field(*name)) {
        std::string known;
        for (const auto& f : grid.field_names()) known += (known.empty() ? "" : ", ") + f;
        object.fail(key, "names no field of the volume: '" + *name + "'", "one of: " + known);
    }
    return *name;
}

RectilinearVolumeSettings read_settings(const TomlTable& object) {
    RectilinearVolumeSettings s;
    const std::string method = object.string("interpolation", "trilinear");
    const auto parsed = parse_interpolation(method);
    if (!parsed || *parsed == Interpolation::isoparametric)
        object.fail("interpolation", "is '" + method + "'", "\"nearest\", \"trilinear\" or \"inverse_distance\"");
    s.interpolation = *parsed;
    s.step = object.number("step", 0.0);
    if (object.has("step") && !(s.step > 0.0)) object.fail("step", "is not positive", "a positive length");
    s.skip_empty_space = object.boolean("skip_empty", true);
    if (object.has("sharp_features")) s.sharp_features = object.boolean("sharp_features", true);
    return s;
}

std::optional<std::string> optional_string(const TomlTable& object, std::string_view key) {
    if (!object.has(key)) return std::nullopt;
    return object.string(key);
}

class RectilinearVolumeDescription final : public ObjectDescription {
public:
    RectilinearVolumeDescription(const TomlTable& object, const std::filesystem::path& folder) : keys_(object) {
        if (object.has("file") == object.has("source"))
            throw InputError(object.location(), object.name() + " needs exactly one of 'file' and 'source'",
                             "file = \"volume.vti\" or source = \"generate:NAME\"");
        const auto all = keys_for(kGeneratedKeys);
        if (object.has("file")) {
            check_keys(object, keys_for(kFileKeys), all, "a volume file");
            file_ = resolve_existing_file(object, "file", folder);
        } else {
            check_keys(object, keys_for(kGeneratedKeys), keys_for(kFileKeys), "a generated volume");
            request_ = read_request(object);
        }
        field_ = optional_string(object, "field");
        if (!field_ && request_) field_ = "value";
        color_field_ = optional_string(object, "color_field");
        settings_ = read_settings(object);
        placement_ = read_transform(object);
        style_ = read_volume_style(object, folder);
    }

    void estimate_memory(MemoryEstimate& estimate) const override {
        if (request_) {
            estimate.add("generated volume " + request_->name,
                         saturating_multiply(node_count(request_->dims), kVolumeBytesPerNode));
        } else {
            estimate.add("volume file " + file_->string(), saturating_multiply(size_of_file(*file_), 1 + kVolumeBytesPerNode));
        }
    }

    void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>&) const override {
        auto grid = std::make_shared<RectilinearGrid>(request_ ? generate(keys_, *request_) : read_volume(*file_));
        if (grid->fields().empty())
            throw InputError(keys_.location_of("file"), "the volume holds no field", "a scalar field");
        RectilinearVolumeSettings settings = settings_;
        settings.field = field_name(keys_, "field", field_, *grid);
        settings.color_field = field_name(keys_, "color_field", color_field_, *grid);
        StyleFields fields;
        fields.field = settings.field;
        std::tie(fields.field_min, fields.field_max) = valid_range(*grid, grid->field(settings.field));
        if (!settings.color_field.empty()) {
            fields.color_field = settings.color_field;
            std::tie(fields.color_min, fields.color_max) = valid_range(*grid, grid->field(settings.color_field));
        }
        objects.push_back(std::make_unique<RectilinearVolume>(std::move(grid), settings, placement_, style_.build(fields)));
    }

    toml::table to_toml() const override {
        toml::table out{{"type", "rectilinear_volume"}};
        if (file_) out.insert("file", file_->string());
        if (request_) {
            out.insert("source", std::string(kGeneratePrefix) + request_->name);
            out.insert("dims", toml_dims(request_->dims));
            out.insert("min", toml_vec3(request_->min));
            out.insert("max", toml_vec3(request_->max));
            out.insert("stretched", request_->stretched);
        }
        if (field_) out.insert("field", *field_);
        if (color_field_) out.insert("color_field", *color_field_);
        out.insert("interpolation", std::string(to_string(settings_.interpolation)));
        if (settings_.step > 0.0) out.insert("step", settings_.step);
        out.insert("skip_empty", settings_.skip_empty_space);
        if (settings_.sharp_features) out.insert("sharp_features", *settings_.sharp_features);
        print_transform(keys_, out);
        style_.print(out);
        return out;
    }

private:
    static RectilinearGrid generate(const TomlTable& object, const AnalyticVolumeRequest& request) {
        try {
            return make_analytic_volume(request);
        } catch (const std::invalid_argument& e) {
            object.fail("source", e.what());
        }
    }

    TomlTable keys_;
    std::optional<std::filesystem::path> file_;
    std::optional<AnalyticVolumeRequest> request_;
    std::optional<std::string> field_, color_field_;
    RectilinearVolumeSettings settings_;
    Transform placement_;
    VolumeStyleDescription style_;
};

}  // namespace

std::unique_ptr<ObjectDescription> parse_rectilinear_volume_object(const TomlTable& object,
                                                                   const std::filesystem::path& scene_folder) {
    return std::make_unique<RectilinearVolumeDescription>(object, scene_folder);
}

}  // namespace hexray
