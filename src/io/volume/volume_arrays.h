#pragma once
// The meeting point of a grid and the arrays of a volume file, shared by
// every format: readers hand over named arrays and get a grid, writers get
// the arrays to write. This is where the rules for empty nodes live: the
// uint8 array `valid` is the mask (1 = valid), NaN or infinity in any field empties its
// node, and an empty node is written as NaN in float output.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "grid/rectilinear_grid.h"
#include "io/volume/value_codec.h"
#include "io/volume/volume_options.h"

namespace hexray {

inline constexpr std::string_view kValidityArrayName = "valid";
/// Field name for formats that name no field (MetaImage; NRRD without "content").
inline constexpr std::string_view kDefaultFieldName = "scalars";

struct VolumeArray {
    std::string name;
    std::vector<float> values;
};

/// A point array of 3-vectors (`xyz`, x y z per node; VTK's VECTORS, or a
/// DataArray or FIELD array of 3 components, e.g. Momentum) as four scalar
/// fields: NAME_magnitude, NAME_x, NAME_y and NAME_z.
void add_vector_arrays(std::vector<VolumeArray>& arrays, const std::string& name, const std::vector<float>& xyz);

/// Evenly spaced plane positions.
std::vector<double> uniform_planes(std::size_t count, double origin, double spacing);

/// Builds the grid from its planes and arrays. An array named `valid` becomes
/// the mask (non-zero = valid); a NaN or infinity in any field marks its node empty. Bad
/// planes or arrays of the wrong length throw InputError at `where`.
RectilinearGrid assemble_grid(std::array<std::vector<double>, 3> planes, std::vector<VolumeArray> arrays,
                              const SourceLocation& where);

struct OutputArray {
    std::string name;
    ValueType type;
    std::vector<float> values;
};

/// The fields `options.fields` names (all when empty), empty nodes as NaN
/// (float types) or 0 (integer types), then a u8 `valid` array when any node
/// is empty (or options.always_write_mask) and `with_mask`. Throws InputError at `target` for an unknown
/// field, a field named `valid`, or a grid without fields.
std::vector<OutputArray> arrays_for_writing(const RectilinearGrid& grid, const VolumeWriteOptions& options,
                                            bool with_mask, const SourceLocation& target);

/// An array as it goes to a file, still in the grid's own memory.
struct OutputArrayView {
    std::string name;
    ValueType type;
    std::span<const std::byte> bytes;  // native byte order
};

/// What arrays_for_writing gives, without copying a value: only where the
/// grid's arrays already hold those bytes (options.value_type f32, every
/// empty node of each field NaN, the mask all 0s and 1s, written as u8);
/// nullopt where anything would have to change, and the caller copies.
std::optional<std::vector<OutputArrayView>> array_views_for_writing(const RectilinearGrid& grid,
                                                                     const VolumeWriteOptions& options, bool with_mask,
                                                                     const SourceLocation& target);

/// The grid's spacing, or InputError at `target` saying which format needs it.
glm::dvec3 require_uniform_spacing(const RectilinearGrid& grid, const SourceLocation& target,
                                   std::string_view format);

}  // namespace hexray
