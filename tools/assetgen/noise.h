#pragma once
// Deterministic pseudo-randomness for procedural assets. std::mt19937 is
// portable but the std distributions are not (their algorithms are
// implementation-defined), so assets hash integers themselves: the same
// bytes on every standard library.

#include <cmath>
#include <cstdint>

namespace freecut::assetgen {

/// splitmix64 finaliser: a well-mixed 64-bit hash of `x`.
[[nodiscard]] constexpr std::uint64_t hash64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// Uniform in [0, 1) from the hash of (seed, a, b).
[[nodiscard]] constexpr double unitHash(std::uint64_t seed, std::int64_t a, std::int64_t b = 0) {
    const std::uint64_t h = hash64(seed ^ hash64(static_cast<std::uint64_t>(a) ^ hash64(static_cast<std::uint64_t>(b))));
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(h >> 11) * kTwoToMinus53;
}

/// Smooth 2D value noise in [0, 1): hashed lattice values, smoothstep-blended.
[[nodiscard]] inline double valueNoise(std::uint64_t seed, double x, double y) {
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
    const auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
    const double sx = smooth(x - fx), sy = smooth(y - fy);
    const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double top = lerp(unitHash(seed, ix, iy), unitHash(seed, ix + 1, iy), sx);
    const double bottom = lerp(unitHash(seed, ix, iy + 1), unitHash(seed, ix + 1, iy + 1), sx);
    return lerp(top, bottom, sy);
}

}  // namespace freecut::assetgen
