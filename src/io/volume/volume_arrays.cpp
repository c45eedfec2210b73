#include "io/volume/volume_arrays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexray {

namespace {

std::vector<std::uint8_t> mask_from(const VolumeArray& array) {
    std::vector<std::uint8_t> mask(array.values.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = array.values[i] != 0.0f ? 1 : 0;
    return mask;
}

void check_planes(const std::array<std::vector<double>, 3>& planes, const SourceLocation& where) {
    static constexpr const char* kAxisNames[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
        if (auto problem = RectilinearGrid::planes_problem(planes[axis])) {
            throw InputError(where, std::string(kAxisNames[axis]) + " coordinates: " + *problem,
                             "finite, strictly increasing plane positions");
        }
    }
}

std::vector<const NamedField*> chosen_fields(const RectilinearGrid& grid, const VolumeWriteOptions& options,
                                             const SourceLocation& target) {
    std::vector<const NamedField*> chosen;
    if (options.fields.empty()) {
        for (const auto& f : grid.fields()) chosen.push_back(&f);
    }
    for (const auto& name : options.fields) {
        try {
            chosen.push_back(&grid.field(name));
        } catch (const InputError& e) {
            throw InputError(target, std::string("cannot write: ") + e.what());
        }
    }
    if (chosen.empty()) throw InputError(target, "the grid has no field to write", "a field");
    for (const auto* f : chosen) {
        if (f->name == kValidityArrayName) {
            throw InputError(target, "a field is named 'valid', the name of the validity mask",
                             "another field name");
        }
    }
    return chosen;
}

}  // namespace

void add_vector_arrays(std::vector<VolumeArray>& arrays, const std::string& name, const std::vector<float>& xyz) {
    const std::size_t nodes = xyz.size() / 3;
    VolumeArray magnitude{name + "_magnitude", std::vector<float>(nodes)};
    std::array<VolumeArray, 3> components{VolumeArray{name + "_x", std::vector<float>(nodes)},
                                          VolumeArray{name + "_y", std::vector<float>(nodes)},
                                          VolumeArray{name + "_z", std::vector<float>(nodes)}};
    for (std::size_t n = 0; n < nodes; ++n) {
        double sum = 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
            components[c].values[n] = xyz[3 * n + c];
            sum += double(xyz[3 * n + c]) * double(xyz[3 * n + c]);
        }
        magnitude.values[n] = static_cast<float>(std::sqrt(sum));
    }
    arrays.push_back(std::move(magnitude));
    for (VolumeArray& c : components) arrays.push_back(std::move(c));
}

std::vector<double> uniform_planes(std::size_t count, double origin, double spacing) {
    std::vector<double> planes(count);
    for (std::size_t i = 0; i < count; ++i) planes[i] = origin + spacing * double(i);
    return planes;
}

RectilinearGrid assemble_grid(std::array<std::vector<double>, 3> planes, std::vector<VolumeArray> arrays,
                              const SourceLocation& where) {
    check_planes(planes, where);
    RectilinearGrid grid(std::move(planes[0]), std::move(planes[1]), std::move(planes[2]));
    std::vector<std::uint8_t> mask(grid.node_count(), 1);
    for (auto& array : arrays) {
        if (array.values.size() != grid.node_count()) {
            throw InputError(
                where, "array '" + array.name + "' has " + std::to_string(array.values.size()) + " values",
                std::to_string(grid.node_count()) + ", one per node");
        }
        if (array.name == kValidityArrayName) {
            mask = mask_from(array);
            continue;
        }
        if (grid.has_field(array.name)) {
            throw InputError(where, "two arrays are named '" + array.name + "'", "one array per name");
        }
        grid.add_field(array.name, std::move(array.values));
    }
    if (grid.fields().empty()) throw InputError(where, "the file holds no scalar field");
    for (const auto& f : grid.fields()) {
        for (std::size_t i = 0; i < f.values.size(); ++i) {
            if (!std::isfinite(f.values[i])) mask[i] = 0;  // NaN or infinite: an empty node
        }
    }
    grid.set_validity(std::move(mask));
    return grid;
}

std::vector<OutputArray> arrays_for_writing(const RectilinearGrid& grid, const VolumeWriteOptions& options,
                                            bool with_mask, const SourceLocation& target) {
    if (!with_mask && !grid.all_valid() && is_integer(options.value_type)) {
        throw InputError(target, "the grid has empty nodes, which this format can mark only as NaN",
                         "a float value type (f32 or f64)");
    }
    const float empty_value = is_integer(options.value_type) ? 0.0f : std::numeric_limits<float>::quiet_NaN();
    std::vector<OutputArray> out;
    for (const NamedField* f : chosen_fields(grid, options, target)) {
        OutputArray array{f->name, options.value_type, f->values};
        for (std::size_t i = 0; i < array.values.size(); ++i) {
            if (!grid.is_valid(i)) array.values[i] = empty_value;
        }
        out.push_back(std::move(array));
    }
    if (with_mask && (options.always_write_mask || !grid.all_valid())) {
        std::vector<float> mask(grid.validity().begin(), grid.validity().end());
        out.push_back({std::string(kValidityArrayName), ValueType::UInt8, std::move(mask)});
    }
    return out;
}

std::optional<std::vector<OutputArrayView>> array_views_for_writing(const RectilinearGrid& grid,
                                                                     const VolumeWriteOptions& options, bool with_mask,
                                                                     const SourceLocation& target) {
    if (options.value_type != ValueType::Float32) return std::nullopt;
    const auto& valid = grid.validity();
    std::vector<OutputArrayView> out;
    for (const NamedField* f : chosen_fields(grid, options, target)) {
        for (std::size_t i = 0; i < f->values.size(); ++i)
            if (!grid.is_valid(i) && !std::isnan(f->values[i])) return std::nullopt;
        out.push_back({f->name, ValueType::Float32, std::as_bytes(std::span<const float>(f->values))});
    }
    if (with_mask && (options.always_write_mask || !grid.all_valid())) {
        if (std::any_of(valid.begin(), valid.end(), [](std::uint8_t v) { return v > 1; })) return std::nullopt;
        out.push_back({std::string(kValidityArrayName), ValueType::UInt8,
                       std::as_bytes(std::span<const std::uint8_t>(valid))});
    }
    return out;
}

glm::dvec3 require_uniform_spacing(const RectilinearGrid& grid, const SourceLocation& target,
                                   std::string_view format) {
    if (!grid.is_uniform()) {
        throw InputError(target, std::string(format) + " holds only evenly spaced planes",
                         "a uniform grid, or a rectilinear format such as .vtr");
    }
    return grid.uniform_spacing();
}

}  // namespace hexray
