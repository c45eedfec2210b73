#include "grid/curvilinear_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace hexray {

CurvilinearGrid::CurvilinearGrid(GridDims dims, std::vector<glm::dvec3> points)
    : dims_(dims), points_(std::move(points)) {
    if (dims.nx == 0 || dims.ny == 0 || dims.nz == 0) throw std::invalid_argument("a grid dimension is zero");
    if (points_.size() != dims.nx * dims.ny * dims.nz)
        throw std::invalid_argument("the point count is not nx * ny * nz");
    valid_.assign(points_.size(), 1);
    bool any = false;
    for (std::size_t n = 0; n < points_.size(); ++n) {
        const glm::dvec3& p = points_[n];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            valid_[n] = 0;
            ++non_finite_;
            continue;
        }
        bounds_min_ = any ? glm::min(bounds_min_, p) : p;
        bounds_max_ = any ? glm::max(bounds_max_, p) : p;
        any = true;
    }
}

std::size_t CurvilinearGrid::cell_count() const {
    auto cells = [](std::size_t n) { return n > 1 ? n - 1 : 0; };
    return cells(dims_.nx) * cells(dims_.ny) * cells(dims_.nz);
}

void CurvilinearGrid::set_iblank(std::vector<std::int32_t> iblank) {
    if (iblank.size() != points_.size()) throw std::invalid_argument("iblank has the wrong size");
    iblank_ = std::move(iblank);
    for (std::size_t n = 0; n < iblank_.size(); ++n)
        if (iblank_[n] == 0) valid_[n] = 0;
}

std::size_t CurvilinearGrid::blanked_node_count() const {
    return static_cast<std::size_t>(std::count(iblank_.begin(), iblank_.end(), 0));
}

NamedField& CurvilinearGrid::add_field(std::string name, std::vector<float> values) {
    if (name.empty() || has_field(name)) throw std::invalid_argument("a field name is empty or repeated");
    if (values.size() != points_.size()) throw std::invalid_argument("field '" + name + "' has the wrong size");
    fields_.push_back({std::move(name), std::move(values)});
    return fields_.back();
}

bool CurvilinearGrid::has_field(std::string_view name) const {
    return std::any_of(fields_.begin(), fields_.end(), [&](const NamedField& f) { return f.name == name; });
}

const NamedField& CurvilinearGrid::field(std::string_view name) const {
    for (const NamedField& f : fields_)
        if (f.name == name) return f;
    std::string known;
    for (const NamedField& f : fields_) known += (known.empty() ? "" : ", ") + f.name;
    throw InputError("the grid has no field '" + std::string(name) + "'" +
                     (known.empty() ? std::string(" (it has none)") : " (expected one of: " + known + ")"));
}

}  // namespace hexray
