#pragma once
// The [[object]] kinds of a scene file, one reader file each
// (mesh_object_reader.cpp, rectilinear_volume_reader.cpp,
// curvilinear_volume_reader.cpp, octree_volume_reader.cpp, grid_surface_reader.cpp), and the pieces
// they share. Each parse_* reads and checks its table into an
// ObjectDescription (io/scene_description.h) without loading anything.

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "composite/volume_style.h"
#include "core/transform.h"
#include "grid/rectilinear_grid.h"
#include "io/scene_description.h"
#include "io/toml_table.h"

namespace hexray {

/// `type = "mesh"`: a file, a built-in shape or inline arrays.
std::unique_ptr<ObjectDescription> parse_mesh_object(const TomlTable& object, const std::filesystem::path& scene_folder);

/// `type = "rectilinear_volume"`: a volume file or a generated analytic field.
std::unique_ptr<ObjectDescription> parse_rectilinear_volume_object(const TomlTable& object,
                                                                   const std::filesystem::path& scene_folder);

/// `type = "curvilinear_volume"`: PLOT3D or VTK structured grids, or a
/// generated one; one volume per block.
std::unique_ptr<ObjectDescription> parse_curvilinear_volume_object(const TomlTable& object,
                                                                   const std::filesystem::path& scene_folder);

/// `type = "octree_volume"` (R §6): a curvilinear grid from any grid source,
/// drawn through an octree of its nodes; one volume for every block drawn.
std::unique_ptr<ObjectDescription> parse_octree_volume_object(const TomlTable& object,
                                                              const std::filesystem::path& scene_folder);

/// A `legend` key: `true | false` or a table `{ position, size, title }`
/// (which shows it), read into the placement given (its defaults); false
/// where it asks for no legend.
bool read_legend_key(const TomlTable& t, std::string& title, std::string& position, double& size);

/// `type = "grid_surface"`: faces of a structured grid picked by index.
std::unique_ptr<ObjectDescription> parse_grid_surface_object(const TomlTable& object,
                                                             const std::filesystem::path& scene_folder);

/// A `transfer` table, read before the field's range is known: the forms
/// that need no range (points, shells, colormap) are built when read; the
/// preset waits for the range (its own `range`, else the field's).
struct TransferDescription {
    std::optional<TransferFunction> fixed;  // points, shells: in the field's own values
    // A colour map (a built-in preset, or a ParaView preset file's RGBPoints):
    // sRGB points on their own range, stretched over `range` (or the field's)
    // and decoded to linear when built, as ParaView applies a preset.
    std::string preset = "paper";
    std::vector<ColorPoint> colors;
    bool colors_srgb = true;  // false for "paper", whose colours are linear
    std::optional<std::vector<OpacityPoint>> opacity;  // in the field's values; none: a ramp over the range
    std::optional<std::pair<double, double>> range;
    double opacity_unit = 1.0;
    toml::table keys;  // as written, with its defaults, for printing

    TransferFunction build(double field_min, double field_max) const;
};

/// The object's table `key` (`transfer`); the default, the paper preset over
/// the field's range, when absent.
TransferDescription read_transfer(const TomlTable& object, std::string_view key, const std::filesystem::path& scene_folder);

/// A volume's look: `transfer`, `isosurfaces`, `shading`, `gradient_threshold`,
/// `material` and `integration`, read before the field's range is known.
/// The fields a volume's look depends on, with their ranges over every
/// block drawn: the defaults of the transfer functions' ranges.
struct StyleFields {
    std::string field;
    double field_min = 0.0, field_max = 1.0;
    std::string color_field;  // empty: none
    double color_min = 0.0, color_max = 1.0;
};

struct VolumeStyleDescription {
    TransferDescription transfer;
    // The colour field's map (only its colours count); none: the transfer
    // function's colour map stretched over the colour field's range.
    std::optional<TransferDescription> color_transfer;
    std::vector<Isosurface> isosurfaces;
    bool shading = false;
    double gradient_threshold = 0.0;
    Material material;
    std::optional<Integration> integration;  // none: [render]'s

    /// The style over the fields' ranges and, where there is one, a colour
    /// field's colours: the object must have said `color_field` exactly when
    /// fields.color_field is not empty (read_volume_style checks
    /// color_transfer against it).
    VolumeStyle build(const StyleFields& fields) const;
    /// Adds its keys to an object's table.
    void print(toml::table& object) const;
};

/// The keys read_volume_style reads, for the volume kinds' key lists.
std::span<const std::string_view> volume_style_keys();
/// `integration = "preintegrated" | "sampled"` (composite/integration.h) of
/// an object or of [render]; the key must be present.
Integration read_integration(const TomlTable& table);
std::string_view integration_name(Integration integration);

/// The object's volume style keys; `color_transfer` needs the object's `color_field`.
VolumeStyleDescription read_volume_style(const TomlTable& object, const std::filesystem::path& scene_folder);

/// The object's `transform` key (identity when absent): a table
/// { scale, rotate = { axis, angle }, translate } applied in that order, or an
/// array of one-key tables applied in the order written.
Transform read_transform(const TomlTable& object);
/// Copies the object's `transform` into `out` as written (`{}` when absent).
void print_transform(const TomlTable& object, toml::table& out);

/// Three node counts from 2 to 1024 under `key`, which must be present.
GridDims read_grid_dims(const TomlTable& object, std::string_view key);

/// The file named by `key`, resolved against the scene's folder (or, for a
/// value given with --set, the current directory); an error at the key when
/// it does not exist.
std::filesystem::path resolve_existing_file(const TomlTable& object, std::string_view key,
                                            const std::filesystem::path& scene_folder);

/// "generate:NAME": NAME; nullopt for anything else.
std::optional<std::string> generator_name(std::string_view source);
inline constexpr std::string_view kGeneratePrefix = "generate:";

/// A kind's keys by source: `applicable` are this source's; a key of
/// `kind_keys` that is not among them is an error saying it does not apply to
/// `source_name`; any other key is unknown (the message lists `applicable`).
void check_keys(const TomlTable& object, std::span<const std::string_view> applicable,
                std::span<const std::string_view> kind_keys, std::string_view source_name);

/// TOML values for printing.
toml::array toml_vec3(const glm::dvec3& v);
toml::array toml_dims(const GridDims& dims);

}  // namespace hexray
