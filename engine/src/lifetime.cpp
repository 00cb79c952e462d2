#include "freecut/engine/lifetime.h"

#include <algorithm>
#include <cmath>

#include "freecut/engine/components.h"

namespace freecut::engine {

int lifetimeSystem(Registry& registry, double frameSeconds) {
    const float step = frameSeconds > 0.0 && std::isfinite(frameSeconds) ? static_cast<float>(frameSeconds) : 0.0f;
    int destroyed = 0;
    registry.each<FadeOut>([&](Entity entity, FadeOut& fade) {
        fade.elapsed += step;
        const float remaining =
            fade.duration > 0.0f ? std::clamp(1.0f - fade.elapsed / fade.duration, 0.0f, 1.0f) : 0.0f;
        if (MeshRenderer* renderer = registry.tryGet<MeshRenderer>(entity)) renderer->opacity = remaining;
        if (remaining <= 0.0f) {
            registry.destroy(entity);
            ++destroyed;
        }
    });
    return destroyed;
}

}  // namespace freecut::engine
