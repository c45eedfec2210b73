#pragma once
// The data `hexray bench` measures on, each with its view and transfer
// function: the generated O-grid and M's concentric spherical shells always
// (their fields are known in closed form, so the value error is measured),
// and NASA's blunt fin, R's own data set, where its files are found.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.h"
#include "grid/curvilinear_grid.h"

namespace hexray {

struct BenchDataset {
    std::string name;         // "o_grid", "spheres", "bluntfin": rows and file names
    std::string description;  // for the report
    std::vector<std::shared_ptr<const CurvilinearGrid>> blocks;
    std::string field;
    std::optional<std::string> generator;  // its curvilinear_analytic_value name; none: no analytic field
    CameraSettings camera;                 // for a square image
    double field_min = 0.0, field_max = 1.0;  // over the valid nodes
    double opacity_unit = 1.0;
};

struct BenchDataRequest {
    std::filesystem::path data;  // the folder with bluntfinxyz.bin and bluntfinq.bin
    bool quick = false;          // tiny generated grids, no blunt fin
};

/// The generated datasets, and the blunt fin where `data` holds both its
/// files (quick runs leave it out). `skipped` gets a line for a dataset left out.
std::vector<BenchDataset> load_bench_datasets(const BenchDataRequest& request, std::vector<std::string>& skipped);

/// The field's value range over every block's valid nodes.
std::pair<double, double> field_range(const std::vector<std::shared_ptr<const CurvilinearGrid>>& blocks,
                                      const std::string& field);

}  // namespace hexray
