#pragma once
// Heap bytes in use, counted by the replacement global operator new/delete in
// memory_meter.cpp. Linked into the benchmark executable only: the library
// and the tests keep the standard allocator.

#include <cstddef>

namespace freecut::bench {

/// Bytes currently allocated through operator new (usable sizes, so a little
/// more than requested).
[[nodiscard]] std::size_t liveHeapBytes();
/// The most bytes in use at once since the last resetPeakHeapBytes().
[[nodiscard]] std::size_t peakHeapBytes();
/// Starts a new peak from the bytes in use now.
void resetPeakHeapBytes();

}  // namespace freecut::bench
