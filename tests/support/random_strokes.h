#pragma once
// Seeded random strokes that cross a mesh's whole silhouette: straight, wavy
// and zigzag; world (cylinder), perspective (cone) and orthographic screen strokes.

#include <cstdint>
#include <random>

#include "freecut/cut/stroke.h"
#include "freecut/cut/validate.h"

namespace freecut::test {

enum class StrokeShape { Straight, Wavy, Zigzag };
enum class StrokeView { World, Perspective, Orthographic };

struct RandomStrokeSpec {
    StrokeShape shape = StrokeShape::Wavy;
    StrokeView view = StrokeView::World;
};

/// A stroke whose two ends lie well outside the mesh's silhouette.
Stroke randomStroke(const BoundingBox& box, std::mt19937_64& rng, const RandomStrokeSpec& spec);

}  // namespace freecut::test
