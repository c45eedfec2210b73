#pragma once
// The value block of a volume file once its header has said where it lies
// and how it is stored: raw bytes, a zlib/gzip stream, or numbers as text.
// NRRD and MetaImage share it; both may keep it in a detached data file.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/volume/value_codec.h"

namespace hexray {

enum class BlockEncoding { Raw, Compressed, Text };

/// Decodes `count` values from the start of `stored`. Sizes are checked
/// against what `stored` can hold before anything is allocated; problems
/// throw InputError at `where`.
std::vector<float> decode_block(std::string_view stored, std::uint64_t count, ValueType type, ByteOrder order,
                                BlockEncoding encoding, const SourceLocation& where);

/// The bytes of `path` from `offset` on (the whole rest of the file). When
/// `offset` is negative the block is taken to end the file, `raw_size` bytes
/// long, as NRRD's "byte skip: -1" and MetaImage's "HeaderSize = -1" say.
std::string read_data_file(const std::filesystem::path& path, std::int64_t offset, std::uint64_t raw_size,
                           const SourceLocation& where);

}  // namespace hexray
