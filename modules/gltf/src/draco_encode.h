#pragma once
// KHR_draco_mesh_compression encoding of one primitive through Draco's
// ExpertEncoder. Positions use an explicit quantization grid given by the
// caller, so that every primitive of one node shares it and vertices that
// coincide before encoding (a cap's rim and the surface's cut edge) still
// coincide, bit for bit, after decoding. Failures throw detail::FormatError.

#include <array>
#include <cstddef>
#include <vector>

#include "primitive_geometry.h"

namespace freecut::gltf::detail {

/// The cube positions are quantized in: [origin, origin + range] on every axis.
struct PositionGrid {
    std::array<float, 3> origin{0.0f, 0.0f, 0.0f};
    float range = 1.0f;
};

/// The smallest grid holding every position of `primitives` (one node's), with
/// the range rounded up so the largest coordinate stays inside it in float.
[[nodiscard]] PositionGrid enclosingGrid(const std::vector<PrimitiveGeometry>& primitives);

/// Moves every position onto its grid point (the value a decoder will return,
/// to float precision) and drops the triangles with two corners on one grid
/// point: features smaller than a quantization step (cut slivers) would
/// otherwise decode as zero-area triangles over an edge used three or four
/// times. Dropping every triangle that holds both ends of a collapsed edge is
/// an edge collapse, which keeps the node closed. Returns how many were dropped.
std::size_t snapToGrid(PrimitiveGeometry& geometry, const PositionGrid& grid, int positionBits);

struct DracoSettings {
    int positionBits = 14;
    int normalBits = 10;
    int uvBits = 12;
    int compressionLevel = 7;  ///< 0..10; higher is smaller and slower to encode
};

/// An encoded primitive with what its glTF accessors must declare, read back
/// from the decoded stream (Draco may split vertices, so counts can grow).
struct DracoPrimitive {
    std::vector<char> bytes;
    int positionId = -1;  ///< Draco attribute unique ids; -1 when absent
    int normalId = -1;
    int uvId = -1;
    int tangentId = -1;
    int colorId = -1;
    std::size_t vertexCount = 0;
    std::size_t indexCount = 0;
    std::array<double, 3> positionMin{};  ///< of the dequantized positions, as decoders produce them
    std::array<double, 3> positionMax{};
};

[[nodiscard]] DracoPrimitive encodeDracoPrimitive(const PrimitiveGeometry& geometry, const PositionGrid& grid,
                                                  const DracoSettings& settings);

}  // namespace freecut::gltf::detail
