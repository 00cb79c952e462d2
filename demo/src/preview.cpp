#include "preview.h"

#include "freecut/cut/candidates.h"
#include "freecut/cut/cut.h"
#include "freecut/engine/components.h"
#include "freecut/engine/slice.h"
#include "freecut/engine/transform.h"

namespace freecut::demo {
namespace {

glm::vec3 toWorld(const glm::mat4& world, const glm::dvec3& local) {
    return glm::vec3(world * glm::vec4(glm::vec3(local), 1.0f));
}

void addCandidates(const Mesh& mesh, const RuledSurface& local, const glm::mat4& world, CutPreview& preview) {
    const CandidateResult candidates = findCandidates(mesh, SurfaceImage(local));
    for (std::uint32_t t : candidates.triangles) {
        for (int corner = 0; corner < 3; ++corner) {
            preview.candidateTriangles.push_back(toWorld(world, mesh.positions[mesh.indices[3 * t + corner]]));
        }
    }
}

}  // namespace

CutPreview previewCut(engine::Registry& registry, const RuledSurface& worldSurface, bool candidates) {
    CutPreview preview;
    registry.each<engine::Transform, engine::MeshData, engine::Sliceable>(
        [&](engine::Entity, const engine::Transform& transform, const engine::MeshData& data,
            const engine::Sliceable& sliceable) {
            if (!data.mesh || !data.prepared) return;
            const RuledSurface local = transformRuledSurface(worldSurface, engine::worldToLocal(transform));
            if (!engine::surfaceMayTouchBox(local, data.boundsMin, data.boundsMax)) return;
            CutOptions options = sliceable.cut;
            options.caps = false;
            const CutResult cut = cutMesh(*data.mesh, *data.prepared, local, options);
            if (!cut.loopPoints.empty()) ++preview.objectsTouched;
            for (const std::vector<glm::dvec3>& loop : cut.loopPoints) {
                std::vector<glm::vec3> worldLoop;
                worldLoop.reserve(loop.size());
                for (const glm::dvec3& p : loop) worldLoop.push_back(toWorld(transform.world, p));
                preview.loops.push_back(std::move(worldLoop));
            }
            if (candidates) addCandidates(*data.mesh, local, transform.world, preview);
        });
    return preview;
}

std::vector<glm::vec3> surfaceStrip(const RuledSurface& surface, int segments, double nearV, double farV) {
    std::vector<glm::vec3> triangles;
    if (segments < 1) return triangles;
    const auto at = [&](double u, double v) {
        const glm::dvec3 c = surface.curvePoint(u);
        return glm::vec3(surface.generatorOrigin(c) + v * surface.generatorDirection(c));
    };
    for (int i = 0; i < segments; ++i) {
        const double u0 = double(i) / segments;
        const double u1 = double(i + 1) / segments;
        const glm::vec3 a = at(u0, nearV), b = at(u1, nearV), c = at(u1, farV), d = at(u0, farV);
        triangles.insert(triangles.end(), {a, b, c, a, c, d});
    }
    return triangles;
}

}  // namespace freecut::demo
