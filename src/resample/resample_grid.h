#pragma once
// The resampling loop (R §4–5, M §4.4–4.6): one value per node of an output
// box, from whatever answers a point. It knows no grid type and no pixels:
// the point sampling is a parameter, in practice CurvilinearSampler::value.
//
// Output z-planes are split into slabs run on oneTBB; each slab walks its
// points in a serpentine order — i back and forth along each row, j back and
// forth from plane to plane — so every point is the previous one's
// neighbour, and carries one LocatorHint through it, so the greedy walk
// (R §5) starts next to its answer. Each slab writes only its own nodes: no
// lock in the inner loop.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "grid/curvilinear_sampler.h"  // LocatorHint
#include "grid/rectilinear_grid.h"
#include "resample/output_box.h"

namespace hexray {

/// The field at p, or nullopt where p lies in no usable cell. Called from
/// several threads at once, each with its own hint.
using PointSample = std::function<std::optional<double>(const glm::dvec3& p, LocatorHint& hint)>;

/// The samples along one output row, in the row's order, each hint carried
/// on from the row before: where a node's sample exists and is finite,
/// values[i] and valid[i] = 1 (CurvilinearSampler::sample_row).
using RowSample = std::function<void(const SampleRow& row, LocatorHint& hint, std::span<float> values,
                                     std::span<std::uint8_t> valid)>;

/// Called after each output plane, from the thread that finished it, with
/// the number of planes done so far; must be thread-safe.
using PlaneProgress = std::function<void(std::size_t planes_done, std::size_t planes_total)>;

/// The box's grid with one field `field_name`: the sample at each node, NaN
/// and validity 0 where the sample is nullopt or not finite (M §4.6's empty
/// nodes; the validity mask, not a flag value, is what marks them).
RectilinearGrid resample_grid(const OutputBox& box, const std::string& field_name, const PointSample& sample,
                              const PlaneProgress& progress = {});

/// The same, a row at a time: the rows in the serpentine order below.
RectilinearGrid resample_grid(const OutputBox& box, const std::string& field_name, const RowSample& sample,
                              const PlaneProgress& progress = {});

/// One finished output plane k: its nodes' values (NaN where empty) and
/// validity, i fastest, then j.
struct ResampledPlane {
    std::size_t k = 0;
    std::span<const float> values;
    std::span<const std::uint8_t> valid;
};

/// Receives each finished plane, from the thread that finished it, planes
/// in any order; must be thread-safe.
using ResampledPlaneSink = std::function<void(const ResampledPlane& plane)>;

/// The row-at-a-time resample_grid, but each plane is handed to `sink` as
/// it is finished instead of kept, so the output is never in memory whole
/// and its writing overlaps the sampling (a streamed file,
/// io/streamed_vtk_xml.h): each thread fills one plane's buffer at a time.
/// The same values and validity as resample_grid bit for bit. Returns the
/// number of valid nodes.
std::size_t resample_planes_to(const OutputBox& box, const RowSample& sample, const ResampledPlaneSink& sink,
                               const PlaneProgress& progress = {});

/// The rows of planes [k0, k1) in resample_grid's order: calls
/// visit(j, k, forward) for every row once, i ascending along it where
/// `forward`, descending otherwise, so that each row's first node is a
/// neighbour of the last row's last. The directions follow from k and the
/// row alone, so consecutive calls for planes k and k + 1 continue the same
/// path.
template <class Visit>
void for_each_row_serpentine(GridDims dims, std::size_t k0, std::size_t k1, Visit&& visit) {
    for (std::size_t k = k0; k < k1; ++k) {
        const bool j_forward = k % 2 == 0;
        for (std::size_t jj = 0; jj < dims.ny; ++jj) visit(j_forward ? jj : dims.ny - 1 - jj, k, (k * dims.ny + jj) % 2 == 0);
    }
}

/// The order resample_grid visits planes [k0, k1) in, node by node: calls
/// visit(i, j, k) for every node once, each a neighbour of the one before
/// (one index differs by 1).
template <class Visit>
void for_each_node_serpentine(GridDims dims, std::size_t k0, std::size_t k1, Visit&& visit) {
    for_each_row_serpentine(dims, k0, k1, [&](std::size_t j, std::size_t k, bool forward) {
        if (forward)
            for (std::size_t i = 0; i < dims.nx; ++i) visit(i, j, k);
        else
            for (std::size_t i = dims.nx; i-- > 0;) visit(i, j, k);
    });
}

}  // namespace hexray
