#pragma once
// Small helpers for the engine tests: world-space measurements of entities.

#include <algorithm>
#include <glm/geometric.hpp>
#include <limits>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"
#include "freecut/engine/transform.h"

namespace freecut::engine::test {

/// Lowest world y of an entity's mesh (current Transform, recomputed here from position/rotation/scale).
inline double lowestWorldY(const Registry& registry, Entity entity) {
    const glm::dmat4 world(localMatrix(registry.get<Transform>(entity)));
    double lowest = std::numeric_limits<double>::infinity();
    for (const glm::dvec3& p : registry.get<MeshData>(entity).mesh->positions) {
        lowest = std::min(lowest, transformPoint(world, p).y);
    }
    return lowest;
}

/// World-space size of an entity's mesh: its scaled bounding-box diagonal.
inline double worldSize(const Registry& registry, Entity entity) {
    const MeshData& data = registry.get<MeshData>(entity);
    return glm::length((data.boundsMax - data.boundsMin) * glm::dvec3(registry.get<Transform>(entity).scale));
}

inline double totalMass(Registry& registry) {
    double mass = 0.0;
    registry.each<RigidBody>([&](Entity, const RigidBody& body) { mass += body.mass; });
    return mass;
}

inline glm::dvec3 totalMomentum(Registry& registry) {
    glm::dvec3 momentum(0.0);
    registry.each<RigidBody>(
        [&](Entity, const RigidBody& body) { momentum += body.mass * glm::dvec3(body.linearVelocity); });
    return momentum;
}

}  // namespace freecut::engine::test
