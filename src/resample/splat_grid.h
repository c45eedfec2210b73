#pragma once
// Splatting (M §4.5–4.6): scattered points distributed onto the nodes of a
// rectangular grid with an A-buffer filter (Σ w·v / Σ w, weights from
// resample/splat_filter.h) or the Z-buffer, nodes no point reached left
// empty (NaN and validity 0). Knows no file and no pixel.
//
// Parallel without locks: the output's z-planes are the tasks (oneTBB), and
// the points are first filed, in input order, under every plane their
// footprint crosses (and copied, packed, in the order of their first plane,
// so that a plane's points lie together in memory). A task alone writes its plane's nodes and visits its
// points in input order, so each node's sum is added up, and each Z-buffer
// tie decided, in the same order for any number of threads: the output is
// bit for bit the same. Sums are kept in double, one plane at a time per
// thread, and rounded to float once, so a constant field comes out exactly
// constant.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "grid/rectilinear_grid.h"
#include "resample/splat_filter.h"
#include "resample/splat_points.h"

namespace hexray {

struct SplatSettings {
    SplatFilter filter = SplatFilter::gaussian;
    /// The radius of every point whose SplatPoints::radii is empty.
    double radius = 1.0;
    /// The Gaussian's standard deviations in one radius (M's n, --sigmas).
    double sigmas = 2.0;
    /// Fill SplatResult::weights (a double per node; tests look at it).
    bool keep_weights = false;
};

/// Called after each output plane, from the thread that finished it, with
/// the number of planes done so far; must be thread-safe.
using SplatProgress = std::function<void(std::size_t planes_done, std::size_t planes_total)>;

struct SplatResult {
    /// The planes given, one field `field_name`, the validity mask.
    RectilinearGrid grid;
    /// With keep_weights, per node, x fastest: the A-buffer's Σ w, or for the
    /// Z-buffer the distance to the point that assigned the node (+∞ where
    /// none did); empty otherwise.
    std::vector<double> weights;
};

/// One finished z-plane of a splat, x fastest: NaN and validity 0 at the
/// nodes no point reached, everywhere outside rows [rows_begin, rows_end)
/// (y indices) among them. The spans live only for the call.
struct SplatPlane {
    std::size_t k = 0;
    std::span<const float> values;
    std::span<const std::uint8_t> valid;
    std::size_t rows_begin = 0, rows_end = 0;
};

/// Receives each finished plane, from the thread that finished it, planes
/// in any order; must be thread-safe.
using SplatPlaneSink = std::function<void(const SplatPlane& plane)>;

/// splat_points, but each plane is handed to `sink` as it is finished
/// instead of kept: a large output need never be in memory whole (a
/// streamed file). Returns the number of nodes filled. The planes' values
/// are splat_points' bit for bit.
std::size_t splat_points_to(const SplatPoints& points, const std::array<std::vector<double>, 3>& planes,
                            const SplatSettings& settings, const SplatPlaneSink& sink,
                            const SplatProgress& progress = {});

/// Splats `points` onto the grid of `planes` (each strictly increasing).
/// A-buffer: every node within a point's radius (d ≤ r) gets w·v and w.
/// Z-buffer: each point inside the grid's box assigns the corners of the
/// cell holding it (the upper cell where it lies on a plane; the last cell
/// on the last plane) that lie within r, where strictly closer than the
/// point that assigned them before: ties go to the earlier point.
SplatResult splat_points(const SplatPoints& points, std::array<std::vector<double>, 3> planes,
                         const SplatSettings& settings, const std::string& field_name,
                         const SplatProgress& progress = {});

}  // namespace hexray
