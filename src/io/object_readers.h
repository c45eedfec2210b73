#pragma once
// Builders for the [[object]] tables of a scene file, one per object type,
// and the pieces they share.

#include <filesystem>
#include <memory>
#include <vector>

#include "composite/volume_style.h"
#include "core/transform.h"
#include "grid/rectilinear_grid.h"
#include "io/toml_table.h"
#include "primitives/renderable.h"

namespace hexray {

/// `type = "mesh"`: a file, a built-in shape or inline arrays.
std::unique_ptr<Renderable> read_mesh_object(const TomlTable& object, const std::filesystem::path& scene_folder);

/// `type = "rectilinear_volume"`: a volume file or a generated analytic field.
std::unique_ptr<Renderable> read_rectilinear_volume_object(const TomlTable& object,
                                                           const std::filesystem::path& scene_folder);

/// `type = "curvilinear_volume"`: PLOT3D or VTK structured grids, or a
/// generated one; one volume per block.
std::vector<std::unique_ptr<Renderable>> read_curvilinear_volume_objects(const TomlTable& object,
                                                                         const std::filesystem::path& scene_folder);

/// The keys read_volume_style reads, for the volume readers' allow_only.
std::span<const std::string_view> volume_style_keys();
/// `integration = "preintegrated" | "sampled"` (composite/integration.h) of
/// an object or of [render]; the key must be present.
Integration read_integration(const TomlTable& table);

/// The fields a volume's look depends on, with their ranges over every
/// block drawn: the defaults of the transfer functions' ranges.
struct StyleFields {
    std::string field;
    double field_min = 0.0, field_max = 1.0;
    std::string color_field;  // empty: none
    double color_min = 0.0, color_max = 1.0;
};

/// A volume's look: `transfer`, `color_transfer` (with a colour field),
/// `isosurfaces`, `shading`, `gradient_threshold` and `material`.
VolumeStyle read_volume_style(const TomlTable& object, const StyleFields& fields,
                              const std::filesystem::path& scene_folder);

/// The object's `transform` key (identity when absent): a table
/// { scale, rotate = { axis, angle }, translate } applied in that order, or an
/// array of one-key tables applied in the order written.
Transform read_transform(const TomlTable& object);

/// Three node counts from 2 to 1024 under `key`, which must be present.
GridDims read_grid_dims(const TomlTable& object, std::string_view key);

/// The file named by `key`, resolved against the scene's folder; an error at
/// the key when it does not exist.
std::filesystem::path resolve_existing_file(const TomlTable& object, std::string_view key,
                                            const std::filesystem::path& scene_folder);

}  // namespace hexray
