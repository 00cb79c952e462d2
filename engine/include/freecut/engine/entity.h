#pragma once
// Entity ids: an index into the registry's slots plus the generation of that
// slot, so that an id kept after its entity was destroyed never names the
// entity that later reuses the slot.

#include <cstdint>
#include <limits>

namespace freecut::engine {

struct Entity {
    static constexpr std::uint32_t kInvalidIndex = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t index = kInvalidIndex;  ///< slot in the registry
    std::uint32_t generation = 0;         ///< bumped each time the slot is freed

    friend bool operator==(Entity, Entity) = default;
};

/// The id no entity ever has (Transform::parent when there is none).
inline constexpr Entity kNullEntity{};

}  // namespace freecut::engine
