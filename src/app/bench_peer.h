#pragma once
// `hexray bench --peer vtk`: VTK 9.1's rows, measured in the same run by
// bench/vtk_bench_peer.py under /usr/bin/python3 (Debian's python3-vtk9),
// never required. The dataset goes to the script as raw arrays with a JSON
// description (the same view, transfer function, Interpolate-2 node counts);
// the script answers one JSON document with its times and writes its frames
// as PNG, which are read back here and compared with the same reference.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/bench_datasets.h"
#include "app/bench_measure.h"
#include "app/bench_report.h"
#include "core/image.h"

namespace hexray {

/// True where /usr/bin/python3 imports vtk (and a display or xvfb-run is
/// there for its offscreen window); otherwise false, with a line in `notes`.
bool vtk_peer_available(std::vector<std::string>& notes);

/// VTK's rows for `dataset`: vtkUnstructuredGridVolumeRayCastMapper on the
/// tetrahedralised grid, and vtkFixedPointVolumeRayCastMapper on
/// vtkResampleToImage's Interpolate-1 and -2. A failed run adds a note and no rows. Frames go
/// to `frames` (paths relative to the report).
std::vector<BenchResult> vtk_peer_rows(const BenchDataset& dataset, const BenchFrameSettings& settings,
                                       const Image& reference, std::vector<std::string>& notes,
                                       std::vector<std::pair<std::string, Image>>& frames);

}  // namespace hexray
