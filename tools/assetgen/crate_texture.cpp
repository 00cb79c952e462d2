#include "assetgen/crate_texture.h"

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "assetgen/noise.h"

namespace freecut::assetgen {

namespace {

// Proportions of a crate side, as fractions of the cell.
constexpr double kFrameWidth = 0.12;
constexpr double kBraceHalfWidth = 0.06;
constexpr int kInnerPlanks = 4;
constexpr double kGapTexels = 1.5;      ///< dark seam between boards
constexpr double kNailRadius = 0.018;

const glm::dvec3 kLightWood{0.80, 0.60, 0.38};
const glm::dvec3 kDarkWood{0.52, 0.34, 0.18};
const glm::dvec3 kNail{0.22, 0.22, 0.24};

/// Where a texel lies on one board: along and across its grain, in texels.
struct BoardPoint {
    double along = 0.0;
    double across = 0.0;
    double edgeDistance = 0.0;  ///< texels to the board's nearest edge
    int board = 0;              ///< which board, for its own grain and tint
};

glm::dvec3 woodColour(const BoardPoint& p, std::uint64_t seed) {
    const auto boardSeed = seed + static_cast<std::uint64_t>(p.board) * 7919;
    const double warp = valueNoise(boardSeed, p.along * 0.03, p.across * 0.08);
    const double rings = 0.5 + 0.5 * std::sin((p.across + 9.0 * warp) * 0.9);
    const double fleck = valueNoise(boardSeed + 1, p.along * 0.5, p.across * 0.5);
    const double tint = 0.9 + 0.2 * unitHash(seed, p.board);
    glm::dvec3 colour = kLightWood + (kDarkWood - kLightWood) * (0.65 * rings + 0.25 * fleck);
    colour *= tint;
    if (p.edgeDistance < kGapTexels) colour *= 0.45;  // the gap between boards
    return colour;
}

/// The board under texel (x, y) of a cell of `size` texels.
BoardPoint boardAt(double x, double y, double size) {
    const double frame = kFrameWidth * size;
    const bool leftOrRight = x < frame || x >= size - frame;
    const bool topOrBottom = y < frame || y >= size - frame;
    if (leftOrRight) {  // vertical frame boards run the full height
        const double across = x < frame ? x : x - (size - frame);
        return {y, across, std::min({across, frame - across, y, size - y}), x < frame ? 0 : 1};
    }
    if (topOrBottom) {
        const double across = y < frame ? y : y - (size - frame);
        return {x, across, std::min({across, frame - across, x - frame, size - frame - x}), y < frame ? 2 : 3};
    }
    const double inner = size - 2.0 * frame;
    const double u = x - frame, v = y - frame;
    const double braceOffset = (u - v) / std::sqrt(2.0);  // signed distance to the diagonal
    const double braceHalf = kBraceHalfWidth * size;
    if (std::abs(braceOffset) < braceHalf) {
        return {(u + v) / std::sqrt(2.0), braceOffset + braceHalf, braceHalf - std::abs(braceOffset), 4};
    }
    const double plank = inner / kInnerPlanks;
    const int index = std::min(kInnerPlanks - 1, static_cast<int>(v / plank));
    const double across = v - index * plank;
    return {u, across, std::min({across, plank - across, std::abs(std::abs(braceOffset) - braceHalf)}), 5 + index};
}

bool onNail(double x, double y, double size) {
    const double centre = 0.5 * kFrameWidth * size;
    for (const double cx : {centre, size - centre}) {
        for (const double cy : {centre, size - centre}) {
            if (std::hypot(x - cx, y - cy) < kNailRadius * size) return true;
        }
    }
    return false;
}

unsigned char toByte(double channel) {
    return static_cast<unsigned char>(std::lround(255.0 * std::clamp(channel, 0.0, 1.0)));
}

}  // namespace

RgbImage makeCrateAtlas(int cellSize, std::uint64_t seed) {
    RgbImage image{kAtlasColumns * cellSize, kAtlasRows * cellSize, {}};
    image.pixels.reserve(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
    const auto size = static_cast<double>(cellSize);
    for (int py = 0; py < image.height; ++py) {
        for (int px = 0; px < image.width; ++px) {
            const int cell = (py / cellSize) * kAtlasColumns + px / cellSize;
            const double x = (px % cellSize) + 0.5, y = (py % cellSize) + 0.5;
            const glm::dvec3 colour = onNail(x, y, size)
                                          ? kNail
                                          : woodColour(boardAt(x, y, size), seed + static_cast<std::uint64_t>(cell) * 104729);
            for (int c = 0; c < 3; ++c) image.pixels.push_back(toByte(colour[c]));
        }
    }
    return image;
}

glm::dvec2 crateAtlasUv(const FacePoint& point, int cellSize) {
    const double inset = 0.5 / cellSize;  // half a texel, in cell units
    const double s = inset + (1.0 - 2.0 * inset) * point.s;
    const double t = inset + (1.0 - 2.0 * inset) * (1.0 - point.t);  // v runs down the image
    const int column = point.face % kAtlasColumns, row = point.face / kAtlasColumns;
    return {(column + s) / kAtlasColumns, (row + t) / kAtlasRows};
}

}  // namespace freecut::assetgen
