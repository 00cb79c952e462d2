#include "export_pieces.h"

#include <chrono>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>

#include "freecut/engine/components.h"

namespace freecut::demo {
namespace {

// The piece's mesh in world orientation and scale, relative to its entity origin.
Mesh orientedMesh(const Mesh& local, const engine::Transform& transform) {
    Mesh mesh = local;
    glm::dmat4 linear = glm::dmat4(transform.world);
    linear[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    for (glm::dvec3& p : mesh.positions) p = glm::dvec3(linear * glm::dvec4(p, 1.0));
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform.world));
    for (glm::vec3& n : mesh.normals) n = glm::normalize(normalMatrix * n);
    mesh.tangents.clear();  // would need re-deriving under non-uniform scale; the writer does without
    return mesh;
}

gltf::ExportNode nodeOf(const engine::Transform& transform, const engine::MeshData& data, std::size_t index) {
    gltf::ExportNode node;
    node.name = "piece_" + std::to_string(index);
    node.mesh = orientedMesh(*data.mesh, transform);
    node.translation = glm::dvec3(transform.world[3]);
    return node;
}

ExportOutcome writeNodes(const std::vector<gltf::ExportNode>& nodes, const std::string& path,
                         const gltf::WriteOptions& options, std::chrono::steady_clock::time_point start) {
    ExportOutcome outcome;
    const gltf::WriteResult written = gltf::writeGlb(path, nodes, options);
    outcome.ok = written.ok;
    outcome.error = written.error;
    outcome.bytes = written.bytes;
    outcome.pieces = nodes.size();
    outcome.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return outcome;
}

}  // namespace

ExportOutcome exportEntity(engine::Registry& registry, engine::Entity entity, const std::string& path,
                           const gltf::WriteOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const engine::Transform* transform = registry.alive(entity) ? registry.tryGet<engine::Transform>(entity) : nullptr;
    const engine::MeshData* data = transform ? registry.tryGet<engine::MeshData>(entity) : nullptr;
    if (!data || !data->mesh || data->mesh->empty()) {
        ExportOutcome outcome;
        outcome.error = path + ": nothing selected (click a piece first)";
        return outcome;
    }
    return writeNodes({nodeOf(*transform, *data, 0)}, path, options, start);
}

ExportOutcome exportPieces(engine::Registry& registry, const std::string& path, const gltf::WriteOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<gltf::ExportNode> nodes;
    registry.each<engine::Piece, engine::Transform, engine::MeshData>(
        [&](engine::Entity, const engine::Piece&, const engine::Transform& transform, const engine::MeshData& data) {
            if (!data.mesh || data.mesh->empty()) return;
            nodes.push_back(nodeOf(transform, data, nodes.size()));
        });
    if (nodes.empty()) {
        ExportOutcome outcome;
        outcome.error = path + ": there are no pieces to export (nothing was cut)";
        return outcome;
    }
    return writeNodes(nodes, path, options, start);
}

}  // namespace freecut::demo
