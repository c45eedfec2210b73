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
    const GridDims dims = box.dims;
    std::vector<float> values(box.node_count(), std::numeric_limits<float>::quiet_NaN());
    std::vector<std::uint8_t> valid(box.node_count(), 0);
    const glm::dvec3 step = box.spacing();
    std::atomic<std::size_t> planes_done{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dims.nz), [&](const tbb::blocked_range<std::size_t>& slab) {
        LocatorHint hint;  // this slab's own: each walk starts where the previous point was found
        auto visit = [&](std::size_t i, std::size_t j, std::size_t k) {
            // OutputBox::node's arithmetic, so nodes and the grid's planes agree bit for bit.
            const glm::dvec3 p(box.min.x + static_cast<double>(i) * step.x,
                               box.min.y + static_cast<double>(j) * step.y,
                               box.min.z + static_cast<double>(k) * step.z);
            const std::optional<double> v = sample(p, hint);
            if (!v || !std::isfinite(*v)) return;
            const std::size_t n = i + dims.nx * (j + dims.ny * k);
            values[n] = static_cast<float>(*v);
            valid[n] = 1;
        };
        for (std::size_t k = slab.begin(); k < slab.end(); ++k) {
            for_each_node_serpentine(dims, k, k + 1, visit);
            if (progress) progress(++planes_done, dims.nz);
        }
    });
    RectilinearGrid grid(box.planes(0), box.planes(1), box.planes(2));
    grid.add_field(field_name, std::move(values));
    grid.set_validity(std::move(valid));
    return grid;
}

}  // namespace hexray
