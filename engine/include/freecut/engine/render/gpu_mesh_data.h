#pragma once
// The CPU side of a GPU mesh: a freecut::Mesh flattened to interleaved float
// vertices and indices grouped by material slot, ready for one glBufferData
// each. Pure data, no GL: tested headless.

#include <cstdint>
#include <vector>

#include "freecut/cut/mesh.h"

namespace freecut::engine {

/// How normals are made for a mesh that has none.
enum class MissingNormals : std::uint8_t {
    Flat,    ///< every triangle gets its own three vertices with the face normal (always right, faceted)
    Smooth,  ///< area-weighted face normals summed per vertex record (seams stay split, as stored)
};

struct GpuMeshOptions {
    MissingNormals missingNormals = MissingNormals::Flat;  ///< used only when the mesh has no normals
};

/// One vertex as the shaders read it (locations 0..3).
struct GpuVertex {
    float position[3];
    float normal[3];
    float uv[2];
    float color[4];  ///< the mesh's vertex colour, 1 when it has none
};

/// A contiguous run of indices drawn with one material.
struct IndexRange {
    std::uint32_t first = 0;  ///< first index (not triangle)
    std::uint32_t count = 0;  ///< number of indices, a multiple of 3
};

struct GpuMeshData {
    std::vector<GpuVertex> vertices;
    std::vector<std::uint32_t> indices;  ///< Surface triangles first, then Interior
    IndexRange surface;                  ///< MaterialSlot::Surface triangles
    IndexRange interior;                 ///< MaterialSlot::Interior triangles (cut caps)
};

/// Flattens `mesh`. Preconditions: none; a mesh that fails checkMeshData()
/// or has no triangles gives empty data (no vertices, empty ranges).
/// Degenerate triangles keep a zero normal when normals are computed.
[[nodiscard]] GpuMeshData buildGpuMeshData(const Mesh& mesh, const GpuMeshOptions& options = {});

}  // namespace freecut::engine
