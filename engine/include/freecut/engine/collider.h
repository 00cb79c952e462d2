#pragma once
// Convex hull colliders: a piece's vertices reduced to at most kMaxHullPoints
// points of its convex hull.

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

namespace freecut::engine {

/// Bullet's convex hull shape stays fast up to a few dozen points; the issue asks for <= 64.
inline constexpr std::size_t kMaxHullPoints = 64;

/// Points of the convex hull of `points`, at most maxPoints of them: the
/// support points (farthest along a direction) over maxPoints directions
/// spread evenly on the sphere (a Fibonacci lattice) plus the six axis
/// directions' first, without duplicates. Every returned point is an input
/// point and a hull vertex; the hull of the result lies inside the input's.
/// Empty input: empty. Precondition: maxPoints >= 6.
[[nodiscard]] std::vector<glm::dvec3> simplifiedHull(const std::vector<glm::dvec3>& points,
                                                     std::size_t maxPoints = kMaxHullPoints);

}  // namespace freecut::engine
