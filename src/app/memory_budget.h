#pragma once
// `--max-memory`: before `hexray render` or `hexray info` loads anything, the
// memory the work will need is estimated from the sizes of the files it names
// (and the dims it asks generators for), and work that would not fit is
// refused (exit 2) with the estimate and the limit.
//
// The estimate is an upper bound on purpose: every buffer a reader or a
// renderable holds at its peak is counted as if all were alive at once (each
// scene object kind counts its own, from its description:
// io/scene_description.h; the factors it shares are in io/memory_estimate.h), and a file is taken to be in its densest layout (the most
// nodes per byte). It does not see inside compressed files (a gzip'd NRRD, a
// zlib'd VTK XML volume): those are counted at their stored size.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/memory_estimate.h"
#include "io/scene_description.h"

namespace hexray {

/// "512M", "2G", "1.5GiB", "4096" (bytes); K, M, G, T are powers of 1024, an
/// optional trailing "B" or "iB" is allowed, case does not matter. InputError
/// naming --max-memory otherwise (zero included).
std::uint64_t parse_memory_size(std::string_view text);

/// `MemAvailable` from /proc/meminfo; UINT64_MAX when it cannot be read (so
/// nothing is refused on a system without it).
std::uint64_t available_memory();

/// The limit the options ask for: --max-memory when given, else available_memory().
std::uint64_t memory_limit(const std::optional<std::string>& max_memory);

/// "1.5 GiB", "512 MiB", "100 bytes".
std::string memory_text(std::uint64_t bytes);

/// `hexray info`: the grid file, the solution file and the fields asked for.
MemoryEstimate estimate_info_memory(const std::filesystem::path& grid, const std::optional<std::filesystem::path>& solution,
                                    std::size_t field_count);

/// `hexray render`: the image (width × height × 16 bytes) and every object,
/// as its description estimates it.
MemoryEstimate estimate_render_memory(const SceneDescription& scene, int width, int height);

/// InputError at `where` when `estimate` is above `limit`:
/// "WHERE: the work needs an estimated N bytes (X GiB) of memory, more than the limit of M bytes (Y MiB)
///  (expected a smaller input, or a larger --max-memory)".
void check_memory_budget(const MemoryEstimate& estimate, std::uint64_t limit, const std::filesystem::path& where);

}  // namespace hexray
