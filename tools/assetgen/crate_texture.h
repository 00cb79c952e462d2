#pragma once
// The crate's texture: a 3x2 atlas, one cell per box face, each a wooden
// crate side (frame, planks, diagonal brace, nails), drawn procedurally.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "assetgen/shapes.h"

namespace freecut::assetgen {

inline constexpr int kAtlasColumns = 3;
inline constexpr int kAtlasRows = 2;

struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> pixels;  ///< RGB, rows top to bottom
};

/// The atlas, `cellSize` pixels square per face. Deterministic for a given seed.
[[nodiscard]] RgbImage makeCrateAtlas(int cellSize, std::uint64_t seed);

/// UV of a box face point in its atlas cell (face f in column f % 3, row f / 3),
/// inset half a texel so that filtering never reads the neighbouring cell.
[[nodiscard]] glm::dvec2 crateAtlasUv(const FacePoint& point, int cellSize);

}  // namespace freecut::assetgen
