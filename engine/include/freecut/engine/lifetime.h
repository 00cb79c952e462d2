#pragma once
// Lifetime: entities with FadeOut (pieces below their minimum volume) fade out and despawn.

#include "freecut/engine/registry.h"

namespace freecut::engine {

/// Advances every FadeOut by frameSeconds, writes MeshRenderer::opacity
/// (1 -> 0 linearly) and destroys the entity (deferred) once it has faded.
/// Returns the number of entities destroyed. frameSeconds <= 0: nothing advances.
int lifetimeSystem(Registry& registry, double frameSeconds);

}  // namespace freecut::engine
