#pragma once
// The demo's arena: a ground, a table, and sliceable objects from assets/.

#include <string>
#include <vector>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"

namespace freecut::demo {

struct ArenaOptions {
    std::string assetsDir;    ///< folder with crate.glb, fruit.glb, ... (missing files are skipped with a warning)
    double density = 700.0;   ///< kg/m^3 of the objects (and their pieces)
    freecut::CutOptions cut;  ///< cut options of every object
};

struct ArenaResult {
    std::size_t objects = 0;            ///< sliceable objects spawned
    std::vector<std::string> warnings;  ///< objects that could not be loaded, and why
};

/// Table top height, metres (objects rest on it).
inline constexpr double kTableTop = 0.8;

/// Spawns the ground (drawn only; physics has its own plane), the table (a
/// static body) and the objects, resting on the table.
ArenaResult spawnArena(engine::Registry& registry, const ArenaOptions& options);

/// A texture decoded from PNG or JPEG bytes; null when the bytes do not decode.
[[nodiscard]] std::shared_ptr<const engine::TextureImage> decodeTexture(const std::vector<unsigned char>& bytes);

}  // namespace freecut::demo
