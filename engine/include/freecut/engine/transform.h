#pragma once
// Transform math and the propagation system.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"

namespace freecut::engine {

/// T * R * S of the transform's local fields (its parent ignored).
[[nodiscard]] glm::mat4 localMatrix(const Transform& transform);

/// Writes Transform::world for every entity with a Transform: parent world *
/// local, each parent computed before its children. A parent that is stale,
/// destroyed or has no Transform counts as none (the entity is a root); a
/// parent cycle is broken where it is found (that entity is a root).
void transformSystem(Registry& registry);

/// World -> local map of a transform's current world matrix, in double
/// (non-uniform scale allowed). Precondition: non-zero scale.
[[nodiscard]] glm::dmat4 worldToLocal(const Transform& transform);

/// p mapped by an affine matrix.
[[nodiscard]] inline glm::dvec3 transformPoint(const glm::dmat4& affine, const glm::dvec3& p) {
    return glm::dvec3(affine * glm::dvec4(p, 1.0));
}

}  // namespace freecut::engine
