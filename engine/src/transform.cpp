#include "freecut/engine/transform.h"

#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace freecut::engine {

glm::mat4 localMatrix(const Transform& transform) {
    const glm::mat4 translation = glm::translate(glm::mat4(1.0f), transform.position);
    return translation * glm::mat4_cast(transform.rotation) * glm::scale(glm::mat4(1.0f), transform.scale);
}

namespace {

enum class Visit : std::uint8_t { Pending, InProgress, Done };

/// Depth-first: the parent's world matrix first. `visits` is per slot index.
const glm::mat4& resolveWorld(Registry& registry, Entity entity, Transform& transform, std::vector<Visit>& visits) {
    Visit& visit = visits[entity.index];
    if (visit == Visit::Done) return transform.world;
    visit = Visit::InProgress;
    glm::mat4 parentWorld(1.0f);
    Transform* parent = registry.alive(transform.parent) ? registry.tryGet<Transform>(transform.parent) : nullptr;
    if (parent != nullptr && visits[transform.parent.index] != Visit::InProgress) {
        parentWorld = resolveWorld(registry, transform.parent, *parent, visits);
    }
    transform.world = parentWorld * localMatrix(transform);
    visits[entity.index] = Visit::Done;
    return transform.world;
}

}  // namespace

void transformSystem(Registry& registry) {
    const std::vector<Entity> entities = registry.entitiesWith<Transform>();
    std::uint32_t slots = 0;
    for (Entity entity : entities) slots = std::max(slots, entity.index + 1);
    std::vector<Visit> visits(slots, Visit::Pending);
    for (Entity entity : entities) {
        resolveWorld(registry, entity, registry.get<Transform>(entity), visits);
    }
}

glm::dmat4 worldToLocal(const Transform& transform) {
    FREECUT_ASSERT(transform.scale.x != 0.0f && transform.scale.y != 0.0f && transform.scale.z != 0.0f,
                   "a zero scale has no inverse");
    // Inverted as an affine map (linear part, then translation) so that the
    // last row is exactly (0, 0, 0, 1): a general 4x4 inverse leaves rounding
    // there for rotated frames, which transformRuledSurface rejects.
    const glm::dmat4 world(transform.world);
    const glm::dmat3 inverseLinear = glm::inverse(glm::dmat3(world));
    glm::dmat4 local(inverseLinear);
    local[3] = glm::dvec4(-(inverseLinear * glm::dvec3(world[3])), 1.0);
    return local;
}

}  // namespace freecut::engine
