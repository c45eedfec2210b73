#include "resample/local_spacing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <nanoflann.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexray {

double structured_node_spacing(const CurvilinearGrid& grid, const CellRange& cells, std::size_t i, std::size_t j,
                               std::size_t k) {
    const std::array<std::size_t, 3> at{i, j, k};
    const std::array<std::size_t, 3> lo{cells.i0, cells.j0, cells.k0}, hi{cells.i1, cells.j1, cells.k1};
    const glm::dvec3& p = grid.point(i, j, k);
    double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
    for (int axis = 0; axis < 3; ++axis)
        for (int side : {-1, 1}) {
            if ((side < 0 && at[axis] == lo[axis]) || (side > 0 && at[axis] == hi[axis])) continue;
            std::array<std::size_t, 3> n = at;
            n[axis] = side < 0 ? n[axis] - 1 : n[axis] + 1;
            const std::size_t node = grid.node_index(n[0], n[1], n[2]);
            if (!grid.is_valid(node)) continue;
            const double length = glm::length(grid.point(node) - p);
            if (!(length > 0.0)) continue;  // a collapsed edge says nothing of the spacing
            shortest = std::min(shortest, length);
            longest = std::max(longest, length);
        }
    return longest > 0.0 ? (shortest + longest) / 2.0 : 0.0;
}

namespace {

// nanoflann's dataset adaptor over the points.
struct CloudAdaptor {
    std::span<const glm::dvec3> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t p, std::size_t axis) const { return points[p][static_cast<int>(axis)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};

using CloudTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
                                                      CloudAdaptor, 3, std::uint32_t>;

}  // namespace

std::vector<double> cloud_point_spacing(std::span<const glm::dvec3> points, std::size_t k) {
    std::vector<double> spacing(points.size(), 0.0);
    if (points.size() <= k || k == 0) return spacing;
    const CloudAdaptor cloud{points};
    const CloudTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size()),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          std::vector<std::uint32_t> index(k + 1);
                          std::vector<double> d2(k + 1);
                          for (std::size_t p = range.begin(); p < range.end(); ++p) {
                              const double query[3] = {points[p].x, points[p].y, points[p].z};
                              // k + 1: the point finds itself first, at distance 0.
                              const std::size_t found = tree.knnSearch(query, k + 1, index.data(), d2.data());
                              if (found == k + 1) spacing[p] = std::sqrt(d2[k]);
                          }
                      });
    return spacing;
}

}  // namespace hexray
