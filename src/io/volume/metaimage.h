#pragma once
// MetaImage volumes (ITK's MetaIO): .mhd (header, data in ElementDataFile)
// and .mha (ElementDataFile = LOCAL: data right after the header), raw or
// zlib-compressed, one channel. Read only. Keys per the MetaIO documentation.

#include <filesystem>

#include "grid/rectilinear_grid.h"

namespace hexray {

/// The field is named "scalars": MetaImage names none.
RectilinearGrid read_metaimage(const std::filesystem::path& path);

}  // namespace hexray
