#include "grid/rectilinear_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/error.h"

namespace hexray {

namespace {

constexpr double kUniformTolerance = 1e-9;

std::size_t checked_node_count(const std::array<std::vector<double>, 3>& planes) {
    std::size_t count = 1;
    for (const auto& axis : planes) {
        if (count > std::numeric_limits<std::size_t>::max() / axis.size()) {
            throw std::invalid_argument("rectilinear grid: node count overflows");
        }
        count *= axis.size();
    }
    return count;
}

bool axis_is_uniform(const std::vector<double>& planes) {
    if (planes.size() < 2) return true;
    const double step = (planes.back() - planes.front()) / double(planes.size() - 1);
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const double expected = planes.front() + step * double(i);
        if (std::abs(planes[i] - expected) > kUniformTolerance * step) return false;
    }
    return true;
}

}  // namespace

std::optional<std::string> RectilinearGrid::planes_problem(const std::vector<double>& planes) {
    if (planes.empty()) return "an axis has no planes (expected at least one)";
    for (std::size_t i = 0; i < planes.size(); ++i) {
        if (!std::isfinite(planes[i])) {
            return "plane " + std::to_string(i) + " is not a finite number";
        }
        if (i > 0 && !(planes[i] > planes[i - 1])) {
            return "plane " + std::to_string(i) + " (" + std::to_string(planes[i]) +
                   ") does not lie past plane " + std::to_string(i - 1) + " (" +
                   std::to_string(planes[i - 1]) + "); planes must strictly increase";
        }
    }
    return std::nullopt;
}

RectilinearGrid::RectilinearGrid(std::vector<double> x_planes, std::vector<double> y_planes,
                                 std::vector<double> z_planes)
    : planes_{std::move(x_planes), std::move(y_planes), std::move(z_planes)} {
    static constexpr const char* kAxisNames[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
        if (auto problem = planes_problem(planes_[axis])) {
            throw std::invalid_argument(std::string("rectilinear grid, ") + kAxisNames[axis] +
                                        " axis: " + *problem);
        }
    }
    dims_ = {planes_[0].size(), planes_[1].size(), planes_[2].size()};
    valid_.assign(checked_node_count(planes_), 1);
}

RectilinearGrid RectilinearGrid::uniform(GridDims dims, glm::dvec3 origin, glm::dvec3 spacing) {
    const std::size_t counts[] = {dims.nx, dims.ny, dims.nz};
    std::array<std::vector<double>, 3> planes;
    for (int axis = 0; axis < 3; ++axis) {
        if (counts[axis] == 0) throw std::invalid_argument("rectilinear grid: zero dimension");
        if (!(spacing[axis] > 0.0)) throw std::invalid_argument("rectilinear grid: spacing <= 0");
        planes[axis].resize(counts[axis]);
        for (std::size_t i = 0; i < counts[axis]; ++i) {
            planes[axis][i] = origin[axis] + spacing[axis] * double(i);
        }
    }
    return RectilinearGrid(std::move(planes[0]), std::move(planes[1]), std::move(planes[2]));
}

const std::vector<double>& RectilinearGrid::planes(int axis) const {
    if (axis < 0 || axis > 2) throw std::out_of_range("rectilinear grid: axis must be 0, 1 or 2");
    return planes_[axis];
}

glm::dvec3 RectilinearGrid::node_position(std::size_t i, std::size_t j, std::size_t k) const {
    return {planes_[0].at(i), planes_[1].at(j), planes_[2].at(k)};
}

glm::dvec3 RectilinearGrid::bounds_min() const {
    return {planes_[0].front(), planes_[1].front(), planes_[2].front()};
}

glm::dvec3 RectilinearGrid::bounds_max() const {
    return {planes_[0].back(), planes_[1].back(), planes_[2].back()};
}

bool RectilinearGrid::is_uniform() const {
    return std::all_of(planes_.begin(), planes_.end(), axis_is_uniform);
}

glm::dvec3 RectilinearGrid::uniform_spacing() const {
    if (!is_uniform()) throw std::logic_error("rectilinear grid: planes are not evenly spaced");
    glm::dvec3 spacing(1.0);
    for (int axis = 0; axis < 3; ++axis) {
        const auto& p = planes_[axis];
        if (p.size() > 1) spacing[axis] = (p.back() - p.front()) / double(p.size() - 1);
    }
    return spacing;
}

NamedField& RectilinearGrid::add_field(std::string name, std::vector<float> values) {
    if (name.empty()) throw std::invalid_argument("rectilinear grid: a field needs a name");
    if (has_field(name)) {
        throw std::invalid_argument("rectilinear grid: field '" + name + "' already exists");
    }
    if (values.size() != node_count()) {
        throw std::invalid_argument("rectilinear grid: field '" + name + "' has " +
                                    std::to_string(values.size()) + " values for " +
                                    std::to_string(node_count()) + " nodes");
    }
    fields_.push_back({std::move(name), std::move(values)});
    return fields_.back();
}

NamedField& RectilinearGrid::add_field(std::string name) {
    return add_field(std::move(name), std::vector<float>(node_count(), 0.0f));
}

bool RectilinearGrid::has_field(std::string_view name) const {
    return std::any_of(fields_.begin(), fields_.end(), [&](const NamedField& f) { return f.name == name; });
}

const NamedField& RectilinearGrid::field(std::string_view name) const {
    for (const auto& f : fields_) {
        if (f.name == name) return f;
    }
    std::string known;
    for (const auto& f : fields_) known += (known.empty() ? "'" : ", '") + f.name + "'";
    throw InputError(
        "no field '" + std::string(name) + "' in the rectilinear grid" +
        (known.empty() ? std::string(" (it has no fields)") : " (expected one of " + known + ")"));
}

NamedField& RectilinearGrid::field(std::string_view name) {
    return const_cast<NamedField&>(std::as_const(*this).field(name));
}

std::vector<std::string> RectilinearGrid::field_names() const {
    std::vector<std::string> names;
    for (const auto& f : fields_) names.push_back(f.name);
    return names;
}

void RectilinearGrid::set_validity(std::vector<std::uint8_t> mask) {
    if (mask.size() != node_count()) {
        throw std::invalid_argument("rectilinear grid: validity mask has " + std::to_string(mask.size()) +
                                    " entries for " + std::to_string(node_count()) + " nodes");
    }
    valid_ = std::move(mask);
}

bool RectilinearGrid::all_valid() const {
    return std::all_of(valid_.begin(), valid_.end(), [](std::uint8_t v) { return v != 0; });
}

}  // namespace hexray
