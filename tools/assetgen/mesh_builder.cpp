#include "assetgen/mesh_builder.h"

#include <glm/geometric.hpp>

namespace freecut::assetgen {

std::uint32_t MeshBuilder::addVertex(const glm::dvec3& position, const glm::dvec3& normal, const glm::dvec2& uv) {
    mesh_.positions.push_back(position);
    mesh_.normals.emplace_back(glm::normalize(normal));
    mesh_.uvs.emplace_back(uv);
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
}

std::uint32_t MeshBuilder::duplicateVertex(std::uint32_t source, const glm::dvec2& uv) {
    const glm::dvec3 position = mesh_.positions[source];  // copies: push_back may reallocate
    const glm::vec3 normal = mesh_.normals[source];
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(normal);
    mesh_.uvs.emplace_back(uv);
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
}

void MeshBuilder::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
}

void MeshBuilder::addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    addTriangle(a, b, c);
    addTriangle(a, c, d);
}

}  // namespace freecut::assetgen
