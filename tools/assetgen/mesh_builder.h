#pragma once
// Incremental construction of a freecut::Mesh with normals and UVs, the
// attributes every generated asset carries.

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/mesh.h"

namespace freecut::assetgen {

class MeshBuilder {
public:
    /// Adds a vertex (a corner record: seams add several with one position) and returns its index.
    std::uint32_t addVertex(const glm::dvec3& position, const glm::dvec3& normal, const glm::dvec2& uv);
    /// A seam copy of `source`: the same position (bit for bit) and normal, another UV.
    std::uint32_t duplicateVertex(std::uint32_t source, const glm::dvec2& uv);
    /// Counter-clockwise seen from outside.
    void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    /// Counter-clockwise quad a-b-c-d, split along the diagonal a-c.
    void addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);

    [[nodiscard]] std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(mesh_.positions.size()); }
    [[nodiscard]] const glm::dvec3& position(std::uint32_t vertex) const { return mesh_.positions[vertex]; }
    [[nodiscard]] Mesh take() { return std::move(mesh_); }

private:
    Mesh mesh_;
};

}  // namespace freecut::assetgen
