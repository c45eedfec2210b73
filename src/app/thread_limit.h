#pragma once
// The `--threads N` option every parallel command takes: oneTBB's global
// limit on parallelism, held for as long as the returned object lives.

#include <cstddef>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

namespace hexray {

/// No limit (oneTBB's default: every core) when `threads` is empty.
inline std::unique_ptr<tbb::global_control> limit_threads(std::optional<int> threads) {
    if (!threads) return nullptr;
    return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                 static_cast<std::size_t>(*threads));
}

}  // namespace hexray
