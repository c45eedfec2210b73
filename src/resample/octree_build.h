#pragma once
// Building R §6's octree (resample/octree.h): "sample points in the original
// curvilinear grid are added one by one to the (originally empty) octree.
// Whenever a particular partition of the octree contains more than some
// user-specified number of curvilinear data samples, that node is split into
// eight subnodes. When all the curvilinear samples are added ..., an
// interpolation step calculates the estimated data value at the eight
// corners of each octree partition." The corners' values come from the
// curvilinear sampler (grid/curvilinear_sampler.h), so they are exactly the
// values a curvilinear render or a resampling takes there.

#include <span>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/curvilinear_sampler.h"
#include "grid/octree.h"

namespace hexray {

/// A grid node to insert, and a cell it is a corner of (the locator's start).
struct OctreeSample {
    glm::dvec3 p{0.0};
    OctreeCellHint cell;
};

/// The valid nodes of `grid` (block `block` of a sampler) inside [lo, hi].
std::vector<OctreeSample> octree_samples(const CurvilinearGrid& grid, std::uint32_t block, const glm::dvec3& lo,
                                         const glm::dvec3& hi);

/// The tree over [lo, hi] after inserting `samples` in order: a node splits
/// when it holds more than `max_samples` (at least 1), its samples moving to
/// the child octant they lie in (a sample on a splitting plane goes to the
/// upper side), until kMaxOctreeDepth. Corners are left NaN.
Octree insert_octree_samples(std::span<const OctreeSample> samples, const glm::dvec3& lo, const glm::dvec3& hi,
                             std::size_t max_samples);

/// Every leaf's corners from `sampler`'s field 0 (NaN where it has none).
void fill_octree_corners(Octree& tree, const CurvilinearSampler& sampler);

/// The octree of `blocks` (the sampler's, in its order) with their corner
/// values: samples over the sampler's bounds, inserted, then interpolated;
/// its build_time measured.
Octree build_octree(std::span<const CurvilinearGrid* const> blocks, const CurvilinearSampler& sampler,
                         std::size_t max_samples);

/// An upper bound on the nodes a tree of `samples` can have: every split node
/// holds more than `max_samples`, the nodes of one depth are disjoint, so at
/// most samples / (max_samples + 1) split at each of kMaxOctreeDepth depths.
std::uint64_t max_octree_nodes(std::uint64_t samples, std::uint64_t max_samples);

}  // namespace hexray
