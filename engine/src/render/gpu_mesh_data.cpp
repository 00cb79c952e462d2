#include "freecut/engine/render/gpu_mesh_data.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace freecut::engine {
namespace {

// Below this squared length a summed normal is treated as absent (degenerate
// or cancelling faces) and left zero instead of being normalised to noise.
constexpr float kMinNormalLengthSquared = 1e-24f;

glm::vec3 safeNormalize(const glm::vec3& v) {
    const float lengthSquared = glm::dot(v, v);
    return lengthSquared > kMinNormalLengthSquared ? v / std::sqrt(lengthSquared) : glm::vec3(0.0f);
}

// Unnormalised: its length is twice the triangle's area, the weight Smooth wants.
glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle) {
    const glm::dvec3& a = mesh.positions[mesh.indices[3 * triangle]];
    const glm::dvec3& b = mesh.positions[mesh.indices[3 * triangle + 1]];
    const glm::dvec3& c = mesh.positions[mesh.indices[3 * triangle + 2]];
    return glm::vec3(glm::cross(b - a, c - a));
}

GpuVertex makeVertex(const Mesh& mesh, std::uint32_t v, const glm::vec3& normal) {
    GpuVertex out{};
    const glm::vec3 position(mesh.positions[v]);
    const glm::vec2 uv = mesh.hasUVs() ? mesh.uvs[v] : glm::vec2(0.0f);
    const glm::vec4 color = mesh.hasColors() ? mesh.colors[v] : glm::vec4(1.0f);
    for (int i = 0; i < 3; ++i) out.position[i] = position[i];
    for (int i = 0; i < 3; ++i) out.normal[i] = normal[i];
    for (int i = 0; i < 2; ++i) out.uv[i] = uv[i];
    for (int i = 0; i < 4; ++i) out.color[i] = color[i];
    return out;
}

// Triangles of slot Surface first, then Interior, keeping their order.
std::vector<std::size_t> trianglesBySlot(const Mesh& mesh, std::size_t& surfaceCount) {
    std::vector<std::size_t> order;
    order.reserve(mesh.triangleCount());
    for (MaterialSlot slot : {MaterialSlot::Surface, MaterialSlot::Interior}) {
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            if (mesh.material(t) == slot) order.push_back(t);
        }
        if (slot == MaterialSlot::Surface) surfaceCount = order.size();
    }
    return order;
}

std::vector<glm::vec3> vertexNormals(const Mesh& mesh) {
    if (mesh.hasNormals()) return mesh.normals;
    std::vector<glm::vec3> sums(mesh.vertexCount(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec3 n = faceNormal(mesh, t);
        for (int corner = 0; corner < 3; ++corner) sums[mesh.indices[3 * t + corner]] += n;
    }
    for (glm::vec3& n : sums) n = safeNormalize(n);
    return sums;
}

}  // namespace

GpuMeshData buildGpuMeshData(const Mesh& mesh, const GpuMeshOptions& options) {
    GpuMeshData data;
    if (mesh.empty() || checkMeshData(mesh) != MeshDataError::None) return data;
    std::size_t surfaceTriangles = 0;
    const std::vector<std::size_t> order = trianglesBySlot(mesh, surfaceTriangles);
    const bool flat = !mesh.hasNormals() && options.missingNormals == MissingNormals::Flat;
    if (flat) {
        data.vertices.reserve(3 * order.size());
        for (std::size_t t : order) {
            const glm::vec3 n = safeNormalize(faceNormal(mesh, t));
            for (int corner = 0; corner < 3; ++corner) {
                data.indices.push_back(static_cast<std::uint32_t>(data.vertices.size()));
                data.vertices.push_back(makeVertex(mesh, mesh.indices[3 * t + corner], n));
            }
        }
    } else {
        const std::vector<glm::vec3> normals = vertexNormals(mesh);
        data.vertices.reserve(mesh.vertexCount());
        for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) data.vertices.push_back(makeVertex(mesh, v, normals[v]));
        data.indices.reserve(mesh.indices.size());
        for (std::size_t t : order) {
            for (int corner = 0; corner < 3; ++corner) data.indices.push_back(mesh.indices[3 * t + corner]);
        }
    }
    const auto surfaceIndices = static_cast<std::uint32_t>(3 * surfaceTriangles);
    data.surface = {0, surfaceIndices};
    data.interior = {surfaceIndices, static_cast<std::uint32_t>(data.indices.size()) - surfaceIndices};
    return data;
}

}  // namespace freecut::engine
