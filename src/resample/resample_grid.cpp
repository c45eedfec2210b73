#include "resample/resample_grid.h"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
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

RectilinearGrid resample_grid(const OutputBox& box, const std::string& field_name, const RowSample& sample,
                              const PlaneProgress& progress) {
    const GridDims dims = box.dims;
    std::vector<float> values(box.node_count(), std::numeric_limits<float>::quiet_NaN());
    std::vector<std::uint8_t> valid(box.node_count(), 0);
    const glm::dvec3 step = box.spacing();
    std::atomic<std::size_t> planes_done{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dims.nz), [&](const tbb::blocked_range<std::size_t>& slab) {
        LocatorHint hint;  // this slab's own: each walk starts where the previous point was found
        for (std::size_t k = slab.begin(); k < slab.end(); ++k) {
            for_each_row_serpentine(dims, k, k + 1, [&](std::size_t j, std::size_t kk, bool forward) {
                // OutputBox::node's arithmetic, so nodes and the grid's planes agree bit for bit.
                const SampleRow row{box.min.x, step.x, box.min.y + static_cast<double>(j) * step.y,
                                    box.min.z + static_cast<double>(kk) * step.z, dims.nx, forward};
                const std::size_t first = dims.nx * (j + dims.ny * kk);
                sample(row, hint, std::span(values).subspan(first, dims.nx), std::span(valid).subspan(first, dims.nx));
            });
            if (progress) progress(++planes_done, dims.nz);
        }
    });
    RectilinearGrid grid(box.planes(0), box.planes(1), box.planes(2));
    grid.add_field(field_name, std::move(values));
    grid.set_validity(std::move(valid));
    return grid;
}

}  // namespace hexray
