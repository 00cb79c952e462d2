#pragma once
// One hash of a point's exact position, for the tables that find equal
// positions among a cut's vertices (the merge's coincident triangles, the
// seam check's welding).

#include <cstdint>
#include <cstring>

#include <glm/vec3.hpp>

namespace freecut::detail {

/// Of the coordinates' bits, -0 counted as +0 (they compare equal): the three
/// words multiplied independently (no chain of multiplies from one to the
/// next), the high half folded onto the low one, which table slots use.
inline std::uint64_t positionHash(const glm::dvec3& p) {
    const glm::dvec3 zeroed = p + 0.0;  // -0 + 0 = +0: one bit pattern for zero
    std::uint64_t x = 0, y = 0, z = 0;
    std::memcpy(&x, &zeroed.x, sizeof x);
    std::memcpy(&y, &zeroed.y, sizeof y);
    std::memcpy(&z, &zeroed.z, sizeof z);
    const std::uint64_t h = x * 0x9e3779b97f4a7c15ULL ^ y * 0xc2b2ae3d27d4eb4fULL ^ z * 0x165667b19e3779f9ULL;
    return h ^ (h >> 32);
}

}  // namespace freecut::detail
