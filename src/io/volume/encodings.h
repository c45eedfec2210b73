#pragma once
// Byte-stream encodings the volume formats share: base64 (VTK XML inline
// data) and zlib/gzip (VTK XML compressed blocks, NRRD gzip, MetaImage).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hexray {

std::string base64_encode(std::span<const std::byte> bytes);
/// Decodes groups of four characters, skipping whitespace. Padding may end
/// any group, so several separately encoded streams laid end to end (as VTK
/// writes a block header and its data) decode to their bytes laid end to end.
/// Returns nullopt for a character outside the alphabet or a broken group.
std::optional<std::vector<std::byte>> base64_decode(std::string_view text);

enum class ZlibWrapper { Zlib, Gzip };

std::vector<std::byte> compress_bytes(std::span<const std::byte> bytes, ZlibWrapper wrapper);
/// Inflates a zlib or gzip stream (detected from its header) that must hold
/// exactly `expected_size` bytes; returns nullopt when the stream is corrupt,
/// ends early or holds more. The caller bounds `expected_size` first (see
/// largest_inflated_size) so a lying header cannot make us allocate wildly.
std::optional<std::vector<std::byte>> inflate_bytes(std::span<const std::byte> compressed,
                                                    std::size_t expected_size);
/// The most bytes `compressed_size` bytes of deflate data can inflate to
/// (deflate's ratio is at most 1032:1), plus slack for tiny streams.
std::size_t largest_inflated_size(std::size_t compressed_size);

}  // namespace hexray
