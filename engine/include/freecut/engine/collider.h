#pragma once
// Convex hull colliders: a piece's vertices reduced to at most kMaxHullPoints
// points of its convex hull, or, for a strongly concave piece, a compound of
// such hulls over groups of its triangles.

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace freecut::engine {

/// Bullet's convex hull shape stays fast up to a few dozen points; the issue asks for <= 64.
inline constexpr std::size_t kMaxHullPoints = 64;
/// A piece whose convex hull exceeds its volume by this factor gets a compound collider: a torus
/// or a knot resting on its hull would float over the ground, a cut box (ratio 1) never does.
inline constexpr double kConcaveHullVolumeRatio = 1.6;
/// Hulls of a compound collider at most (each up to kMaxHullPoints points).
inline constexpr std::size_t kMaxCompoundHulls = 12;

/// Points of the convex hull of `points`, at most maxPoints of them: the
/// support points (farthest along a direction) over maxPoints directions
/// (the six axes, then a Fibonacci lattice on the sphere), without
/// duplicates. Every returned point is an input point and a hull vertex; the
/// hull of the result lies inside the input's. Empty input: empty.
/// Precondition: maxPoints >= 6.
[[nodiscard]] std::vector<glm::dvec3> simplifiedHull(const std::vector<glm::dvec3>& points,
                                                     std::size_t maxPoints = kMaxHullPoints);

/// Volume of the convex hull of `points` (0 for fewer than four points or a flat set).
[[nodiscard]] double convexHullVolume(const std::vector<glm::dvec3>& points);

/// The hulls of a collider for a closed mesh (positions + indices, `volume`
/// its enclosed volume): one simplified hull of all positions, or, when that
/// hull's volume exceeds kConcaveHullVolumeRatio * volume, one simplified
/// hull per group of triangles (k-means on the triangle centroids, up to
/// kMaxCompoundHulls groups). Empty mesh: no hull.
[[nodiscard]] std::vector<std::vector<glm::dvec3>> colliderHulls(const std::vector<glm::dvec3>& positions,
                                                                 const std::vector<std::uint32_t>& indices,
                                                                 double volume);

}  // namespace freecut::engine
