#pragma once
// Which entity is under the cursor: the first surface the pixel's view ray
// hits, tested against the exact triangles (a click selects a piece to export).

#include <glm/vec2.hpp>

#include "freecut/engine/camera.h"
#include "freecut/engine/registry.h"

namespace freecut::demo {

/// The entity with Transform + MeshData whose mesh the view ray through
/// `pixel` hits nearest the eye; kNullEntity when the ray hits nothing.
[[nodiscard]] engine::Entity pickEntity(engine::Registry& registry, const engine::CameraView& camera,
                                        const glm::dvec2& pixel);

}  // namespace freecut::demo
