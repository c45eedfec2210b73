#pragma once
// A command that fills large fresh arrays (a resample: the grid read, the
// output field and mask, the file's bytes) pays for every 4 KiB page the
// first time it is touched. On the paravirtualised machines hexray is
// measured on a page fault costs 20–40 µs, so the page faults of a 13 MB
// output cost more than sampling it (bench/README.md). This makes large
// allocations come from the heap, keeps what is freed there for the next
// array, and advises the heap for transparent huge pages: one fault per
// 2 MiB. Linux with glibc only; elsewhere it does nothing.

#include <cstddef>
#include <cstdint>

namespace hexray {

/// The part of the heap advised for huge pages: [begin, end), both on
/// 2 MiB boundaries; empty where no advice was taken.
struct HugePageRange {
    std::uintptr_t begin = 0, end = 0;
    bool empty() const { return begin >= end; }
};

/// Call once, early, from the main thread: reserves `bytes` of address
/// space at the top of the heap (touched only as used) for huge pages, and
/// makes the heap's next allocations start inside the advised range (the
/// 2 MiB piece of heap below it, only part of which is free, would be
/// faulted in 4 KiB pages). Returns the advised range: empty elsewhere, or
/// where the kernel has transparent huge pages off.
HugePageRange prepare_heap_for_large_arrays(std::size_t bytes);

/// What the commands that fill large output grids (resample, splat) reserve:
/// address space (not memory) for the input, the output arrays and the
/// file's bytes in huge pages; larger runs grow the heap past it as usual.
inline constexpr std::size_t kLargeArrayHeapReserve = std::size_t{1} << 30;

}  // namespace hexray
