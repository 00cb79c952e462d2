#pragma once
// Heap bytes in use, counted by the replacement global operator new/delete in
// memory_meter.cpp. Linked into the benchmark and the memory test executable
// only: the library and the other tests keep the standard allocator.

#include <cstddef>

#include "freecut/cut/cut.h"

namespace freecut::bench {

/// Bytes currently allocated through operator new (usable sizes, so a little
/// more than requested).
[[nodiscard]] std::size_t liveHeapBytes();
/// The most bytes in use at once since the last resetPeakHeapBytes().
[[nodiscard]] std::size_t peakHeapBytes();
/// Starts a new peak from the bytes in use now.
void resetPeakHeapBytes();

/// What the mesh's arrays hold: positions, attributes, indices and materials.
[[nodiscard]] std::size_t meshBytes(const Mesh& mesh);

/// Heap bytes beyond those in use before the cut, at the cut's peak (its
/// result included; `prepared` is made beforehand, once per mesh, as a game does).
[[nodiscard]] std::size_t peakCutBytes(const Mesh& mesh, const PreparedMesh& prepared, const Stroke& stroke,
                                       const CutOptions& options = {});

}  // namespace freecut::bench
