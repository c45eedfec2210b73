#pragma once
// A scene file parsed once into plain descriptions (after pbrt-v4's and
// Mitsuba's scene parsing): every key is read, checked and given its default
// here, before anything the scene names is loaded. Each [[object]] kind owns
// its keys — which apply to which of its sources, their defaults and limits —
// in its reader (io/*_reader.cpp); a key that does not apply to the chosen
// source is an error by construction. A description then
//   - estimates its own memory (`--max-memory` asks the descriptions),
//   - builds its renderables (loading its files), and
//   - prints itself back with every default filled in (`--print-scene`).
//
// Where a new key goes:
//   [image], [camera], [render], [[light]]: the settings structs in
//     scanline/scene.h / core/camera.h, read in scene_file.cpp's
//     read_image_settings / read_camera / ... and printed by the print_* beside them.
//   a key of every volume's look (transfer, isosurfaces, ...): VolumeStyleDescription
//     (io/object_readers.h), read and printed in volume_style_reader.cpp.
//   a key of one object kind: its description class in its reader (the kind's
//     key list at the top of the file says which sources it applies to).
//   a new object kind: a parse_*_object in io/object_readers.h and a line in
//     scene_file.cpp's parse_object.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/memory_estimate.h"
#include "io/scene_overrides.h"
#include "scanline/scene.h"

namespace hexray {

/// One [[object]] table, read and checked, not yet loaded.
class ObjectDescription {
public:
    virtual ~ObjectDescription() = default;
    /// Adds an upper bound of what building and rendering it holds at its peak.
    virtual void estimate_memory(MemoryEstimate& estimate) const = 0;
    /// Loads what it names and appends its renderables (one per block of a
    /// multi-block grid). Mistakes only the data shows (a field the file lacks,
    /// a block past the last) are InputErrors at the key in the scene file;
    /// what is only worth a word (a constant derived field) goes to `warnings`.
    virtual void build(std::vector<std::unique_ptr<Renderable>>& objects, std::vector<std::string>& warnings) const = 0;
    /// Its keys with every default filled in. A default that only the data
    /// knows (a volume file's first field) is left out.
    virtual toml::table to_toml() const = 0;
    /// The legend its own `legend` key asks for (`object` is build_scene's
    /// to fill in: the index of its first renderable).
    virtual std::optional<ObjectLegend> legend() const { return std::nullopt; }
};

struct SceneDescription {
    std::filesystem::path source;  // the scene file
    // The parsed document, kept for the located messages of build(); the
    // descriptions point into it, so it stays where it is.
    std::unique_ptr<toml::table> document;
    ImageSettings image;
    CameraSettings camera;
    std::optional<CameraFraming> framing;  // no eye given: frame the scene's bounds (Scene::framing)
    RenderSettings render;
    std::vector<Light> lights;
    bool default_lights = false;  // no [[light]]: the headlight follows the camera
    std::vector<std::unique_ptr<ObjectDescription>> objects;
};

/// Reads and checks the scene file, `overrides` (`--set`) applied first.
/// Loads nothing the scene names (small colour-map files aside).
SceneDescription parse_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {});

/// Loads every object.
Scene build_scene(const SceneDescription& description);

/// The scene as TOML, every default filled in (`hexray render --print-scene`).
std::string print_scene(const SceneDescription& description);

/// The objects' memory (the image's is the command's: it knows --width).
void estimate_objects_memory(const SceneDescription& description, MemoryEstimate& estimate);

}  // namespace hexray
