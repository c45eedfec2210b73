#include "resample/resample_grid.h"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace hexray {

RectilinearGrid resample_grid(const OutputBox& box, const std::string& field_name, const PointSample& sample,
                              const PlaneProgress& progress) {
    const RowSample by_points = [&sample](const SampleRow& row, LocatorHint& hint, std::span<float> values,
                                          std::span<std::uint8_t> valid) {
        for (std::size_t n = 0; n < row.count; ++n) {
            const std::size_t i = row.forward ? n : row.count - 1 - n;
            const std::optional<double> v = sample({row.x0 + static_cast<double>(i) * row.dx, row.y, row.z}, hint);
            if (!v || !std::isfinite(*v)) continue;
            values[i] = static_cast<float>(*v);
            valid[i] = 1;
        }
    };
    return resample_grid(box, field_name, by_points, progress);
}

namespace {

// The slab loop both resample_grid and resample_planes_to run: output
// z-planes split into slabs on oneTBB, each slab's rows in the serpentine
// order with one LocatorHint carried through them. `plane(k)` gives the
// spans plane k's nodes go to (filled NaN and 0 already), `done(k, values,
// valid)` is called once the plane is sampled.
template <class PlaneSpans, class PlaneDone>
void sample_slabs(const OutputBox& box, const RowSample& sample, const PlaneProgress& progress, PlaneSpans&& plane,
                  PlaneDone&& done) {
    const GridDims dims = box.dims;
    const glm::dvec3 step = box.spacing();
    std::atomic<std::size_t> planes_done{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dims.nz), [&](const tbb::blocked_range<std::size_t>& slab) {
        LocatorHint hint;  // this slab's own: each walk starts where the previous point was found
        for (std::size_t k = slab.begin(); k < slab.end(); ++k) {
            // Named, not a structured binding: clang 14 (the fuzz build's)
            // cannot capture a binding in the lambda below.
            const auto spans = plane(k);
            const auto values = spans.first;
            const auto valid = spans.second;
            for_each_row_serpentine(dims, k, k + 1, [&](std::size_t j, std::size_t kk, bool forward) {
                // OutputBox::node's arithmetic, so nodes and the grid's planes agree bit for bit.
                const SampleRow row{box.min.x, step.x, box.min.y + static_cast<double>(j) * step.y,
                                    box.min.z + static_cast<double>(kk) * step.z, dims.nx, forward};
                sample(row, hint, values.subspan(dims.nx * j, dims.nx), valid.subspan(dims.nx * j, dims.nx));
            });
            done(k, values, valid);
            if (progress) progress(++planes_done, dims.nz);
        }
    });
}

// One thread's plane, reused for every plane it samples.
struct PlaneBuffer {
    std::vector<float> values;
    std::vector<std::uint8_t> valid;
};

}  // namespace

RectilinearGrid resample_grid(const OutputBox& box, const std::string& field_name, const RowSample& sample,
                              const PlaneProgress& progress) {
    const GridDims dims = box.dims;
    const std::size_t plane_nodes = dims.nx * dims.ny;
    std::vector<float> values(box.node_count(), std::numeric_limits<float>::quiet_NaN());
    std::vector<std::uint8_t> valid(box.node_count(), 0);
    sample_slabs(
        box, sample, progress,
        [&](std::size_t k) {
            return std::pair(std::span(values).subspan(plane_nodes * k, plane_nodes),
                             std::span(valid).subspan(plane_nodes * k, plane_nodes));
        },
        [](std::size_t, std::span<float>, std::span<std::uint8_t>) {});
    RectilinearGrid grid(box.planes(0), box.planes(1), box.planes(2));
    grid.add_field(field_name, std::move(values));
    grid.set_validity(std::move(valid));
    return grid;
}

std::size_t resample_planes_to(const OutputBox& box, const RowSample& sample, const ResampledPlaneSink& sink,
                               const PlaneProgress& progress) {
    const std::size_t plane_nodes = box.dims.nx * box.dims.ny;
    tbb::enumerable_thread_specific<PlaneBuffer> buffers;
    std::atomic<std::size_t> valid_nodes{0};
    sample_slabs(
        box, sample, progress,
        [&](std::size_t) {
            PlaneBuffer& b = buffers.local();
            b.values.assign(plane_nodes, std::numeric_limits<float>::quiet_NaN());
            b.valid.assign(plane_nodes, 0);
            return std::pair(std::span(b.values), std::span(b.valid));
        },
        [&](std::size_t k, std::span<float> values, std::span<std::uint8_t> valid) {
            sink({k, values, valid});
            std::size_t n = 0;
            for (std::uint8_t v : valid) n += v;
            valid_nodes.fetch_add(n, std::memory_order_relaxed);
        });
    return valid_nodes.load();
}

}  // namespace hexray
