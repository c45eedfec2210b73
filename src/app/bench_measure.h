#pragma once
// Measuring one `hexray bench` row: the representation prepared (resampled,
// splatted, its cell tables built — loading is not counted), its frame
// rendered and timed, and its errors against the reference frame and, where
// the dataset has one, the analytic field.
//
// Peak memory is the process's resident-set high-water mark (Linux VmHWM,
// reset through /proc/self/clear_refs before the row) minus the resident set
// before it: what preparing and rendering the row made the process touch
// beyond what it held. Pages the allocator kept from earlier rows and reuses
// are not counted again, so it is a lower bound; 0 where /proc cannot say.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/bench_datasets.h"
#include "app/bench_rows.h"
#include "core/image.h"

namespace hexray {

struct BenchFrameSettings {
    int size = 128;       // square frames, pixels
    int timed_frames = 3;  // the frame time is their median
};

/// Where the value error is measured: the cell centres of the dataset's
/// Interpolate-2 lattice that lie in a usable cell, with the analytic field there.
struct ValueProbes {
    std::vector<glm::dvec3> points;
    std::vector<double> truth;
};
/// Empty for a dataset without an analytic field.
ValueProbes make_value_probes(const BenchDataset& dataset);

/// The reference frame (isoparametric direct, 1/16 of the default step, 4
/// samples per pixel, every pixel traced) and the time it took.
struct BenchReference {
    Image frame;
    double frame_ms = 0.0;
};
BenchReference render_reference(const BenchDataset& dataset, const BenchFrameSettings& settings);

struct ValueError {
    double rmse = 0.0, max = 0.0;
    double coverage = 0.0;  // the fraction of probes the representation has a value at
};

struct BenchMeasurement {
    double prepare_ms = 0.0;
    double frame_ms = 0.0;
    std::int64_t peak_bytes = 0;
    double value_min = 0.0, value_max = 0.0;  // the volume's own nodes (R's Table 1)
    std::string dims;                         // the volume's node counts
    std::uint64_t nodes = 0;
    std::optional<ValueError> value_error;
    double image_rmse = 0.0, image_max = 0.0;
    Image frame;  // with a black background, as written
};

/// Prepares, renders and measures `row` on `dataset`.
BenchMeasurement measure_row(const BenchDataset& dataset, const BenchRow& row, const BenchFrameSettings& settings,
                             const ValueProbes& probes, const Image& reference);

/// RMSE and largest difference over every pixel's RGBA, full scale 1.
struct ImageError {
    double rmse = 0.0, max = 0.0;
};
/// Throws std::invalid_argument where the two sizes differ.
ImageError image_error(const Image& a, const Image& b);

}  // namespace hexray
