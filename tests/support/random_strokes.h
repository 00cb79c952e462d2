#pragma once
// Seeded random strokes that cross a mesh's whole silhouette: straight, wavy
// and zigzag; world (cylinder), perspective (cone) and orthographic screen strokes.

#include <cstdint>
#include <random>

#include "freecut/cut/stroke.h"
#include "freecut/cut/validate.h"

namespace freecut::test {

/// Crossings: a sine wide enough to leave and re-enter the silhouette, so one
/// stroke makes several cut loops.
enum class StrokeShape { Straight, Wavy, Zigzag, Crossings };
inline constexpr int kStrokeShapes = 4;
inline constexpr int kStrokeViews = 3;
enum class StrokeView { World, Perspective, Orthographic };

struct RandomStrokeSpec {
    StrokeShape shape = StrokeShape::Wavy;
    StrokeView view = StrokeView::World;
};

/// A stroke whose two ends lie well outside the mesh's silhouette.
Stroke randomStroke(const BoundingBox& box, std::mt19937_64& rng, const RandomStrokeSpec& spec);

/// Every shape with every view in turn: index i and i + 12 give the same spec.
RandomStrokeSpec cycledSpec(std::uint64_t index);

/// The stroke of one seed (an rng of its own): what a failure report names to replay it.
Stroke seededStroke(const BoundingBox& box, std::uint64_t seed);

}  // namespace freecut::test
