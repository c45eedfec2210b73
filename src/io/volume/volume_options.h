#pragma once
// How a volume file is to be written. One struct for every format: each
// writer reads the members that apply to it and rejects a choice it cannot
// honour (InputError), rather than quietly writing something else.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/volume/value_codec.h"

namespace hexray {

enum class VolumeEncoding {
    Default,   ///< the format's usual: XML inline base64, legacy binary, NRRD raw
    Ascii,     ///< numbers as text (XML format="ascii", legacy ASCII, NRRD text)
    Binary,    ///< XML inline base64, legacy BINARY, NRRD raw
    Appended,  ///< XML only: raw bytes in the AppendedData section
    Gzip,      ///< NRRD only: gzip-compressed data
};

/// Integer type of the byte counts in front of VTK XML binary blocks.
enum class VtkHeaderType { UInt32, UInt64 };

struct VolumeWriteOptions {
    ValueType value_type = ValueType::Float32;
    /// nullopt: the format's own order (big-endian for legacy VTK, which
    /// allows nothing else; the machine's order elsewhere).
    std::optional<ByteOrder> byte_order;
    VolumeEncoding encoding = VolumeEncoding::Default;
    VtkHeaderType header_type = VtkHeaderType::UInt64;
    /// VTK XML only: zlib-compress binary blocks (vtkZLibDataCompressor).
    bool compress = false;
    /// Fields to write, in order; empty means all. NRRD and VIPER hold exactly one.
    std::vector<std::string> fields;
    /// Formats with a `valid` array (VTK XML, legacy VTK) write it even when
    /// every node is valid, so readers of a resample always find it.
    bool always_write_mask = false;
};

}  // namespace hexray
