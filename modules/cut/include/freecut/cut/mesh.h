#pragma once
// The indexed triangle mesh every stage of freecut reads and writes.
//
// Geometry is double precision. Attributes are per vertex but a vertex is a
// *corner record*: glTF-style meshes split one position into several vertices
// at UV or normal seams. Topology (closed, manifold, adjacency, cutting) is
// therefore always computed on *welded positions*: vertices with bit-identical
// positions are the same point. See weldByPosition().

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace freecut {

/// Material slot of a triangle. Caps made by the cutter use Interior.
enum class MaterialSlot : std::uint8_t { Surface = 0, Interior = 1 };

struct Mesh {
    std::vector<glm::dvec3> positions;        ///< one per vertex, world or model units
    std::vector<std::uint32_t> indices;       ///< 3 per triangle, counter-clockwise seen from outside

    // Optional attributes: each is empty or has exactly positions.size() entries.
    std::vector<glm::vec3> normals;           ///< unit length
    std::vector<glm::vec2> uvs;               ///< texture coordinates (glTF convention, v down)
    std::vector<glm::vec4> tangents;          ///< xyz unit tangent, w = handedness (+1/-1)
    std::vector<glm::vec4> colors;            ///< linear RGBA in [0,1]

    /// Optional per-triangle material slot: empty (all Surface) or triangleCount() entries.
    std::vector<MaterialSlot> materials;

    [[nodiscard]] std::size_t vertexCount() const { return positions.size(); }
    [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
    [[nodiscard]] bool empty() const { return indices.empty(); }
    [[nodiscard]] bool hasNormals() const { return !normals.empty(); }
    [[nodiscard]] bool hasUVs() const { return !uvs.empty(); }
    [[nodiscard]] bool hasTangents() const { return !tangents.empty(); }
    [[nodiscard]] bool hasColors() const { return !colors.empty(); }
    [[nodiscard]] MaterialSlot material(std::size_t triangle) const {
        return materials.empty() ? MaterialSlot::Surface : materials[triangle];
    }
};

/// Structural problems that make a Mesh unusable (not geometric properties).
enum class MeshDataError : std::uint8_t {
    None,
    IndexCountNotMultipleOfThree,
    IndexOutOfRange,
    NonFinitePosition,
    AttributeSizeMismatch,
};

/// Checks the structural invariants above. Empty meshes are structurally valid.
[[nodiscard]] MeshDataError checkMeshData(const Mesh& mesh);
[[nodiscard]] const char* toString(MeshDataError error);

/// Appends `other` to `mesh` (indices offset). Attributes present in only one
/// of the two are filled with defaults (normal 0, uv 0, tangent (1,0,0,1), colour 1).
void appendMesh(Mesh& mesh, const Mesh& other);

/// Maps each vertex to a canonical id: vertices with bit-identical positions
/// (−0 and +0 are the same) share the id of the first of them. Ids are
/// compact: 0..weldedCount-1, in first-occurrence order.
struct Welding {
    std::vector<std::uint32_t> canonical;  ///< vertex -> welded id
    std::uint32_t weldedCount = 0;
};
[[nodiscard]] Welding weldByPosition(const std::vector<glm::dvec3>& positions);

}  // namespace freecut
