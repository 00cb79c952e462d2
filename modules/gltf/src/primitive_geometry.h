#pragma once
// The geometry of one exported primitive (one material slot of one node's
// mesh), shared by the plain and the Draco encoders of gltf_write.cpp.

#include <cstdint>
#include <vector>

namespace freecut::gltf::detail {

/// One material slot of one mesh, vertices compacted, attributes as stored floats.
struct PrimitiveGeometry {
    std::vector<float> positions;  ///< xyz per vertex
    std::vector<float> normals;    ///< xyz, unit, or empty
    std::vector<float> uvs;        ///< uv, or empty
    std::vector<float> tangents;   ///< xyzw, unit xyz and w = +-1, or empty
    std::vector<float> colors;     ///< rgba in [0,1], or empty
    std::vector<std::uint32_t> indices;
    [[nodiscard]] std::size_t vertexCount() const { return positions.size() / 3; }
};

}  // namespace freecut::gltf::detail
