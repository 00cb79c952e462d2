#include "freecut/engine/collider.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "freecut/cut/assert.h"

namespace freecut::engine {

namespace {

/// n unit directions: the six axes first (boxes keep their corners' extremes), then a Fibonacci lattice.
std::vector<glm::dvec3> sphereDirections(std::size_t n) {
    std::vector<glm::dvec3> directions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const std::size_t lattice = n - directions.size();
    const double goldenAngle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (std::size_t i = 0; i < lattice; ++i) {
        const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(lattice);
        const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double angle = goldenAngle * static_cast<double>(i);
        directions.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
    return directions;
}

/// Ties (a face orthogonal to the direction) go to the point farthest along a generic second direction,
/// so the support is always a vertex of the hull, never a point inside a face or an edge.
const glm::dvec3 kTieBreak = glm::normalize(glm::dvec3(0.5773, 0.3141, 0.2718));

std::size_t supportIndex(const std::vector<glm::dvec3>& points, const glm::dvec3& direction) {
    std::size_t best = 0;
    double bestDot = glm::dot(points[0], direction);
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double d = glm::dot(points[i], direction);
        if (d > bestDot || (d == bestDot && glm::dot(points[i], kTieBreak) > glm::dot(points[best], kTieBreak))) {
            bestDot = d;
            best = i;
        }
    }
    return best;
}

}  // namespace

std::vector<glm::dvec3> simplifiedHull(const std::vector<glm::dvec3>& points, std::size_t maxPoints) {
    FREECUT_ASSERT(maxPoints >= 6, "simplifiedHull needs at least the six axis directions");
    std::vector<glm::dvec3> hull;
    if (points.empty()) return hull;
    std::vector<std::size_t> chosen;
    for (const glm::dvec3& direction : sphereDirections(maxPoints)) {
        const std::size_t index = supportIndex(points, direction);
        const bool seen =
            std::any_of(chosen.begin(), chosen.end(), [&](std::size_t c) { return points[c] == points[index]; });
        if (!seen) chosen.push_back(index);
    }
    for (std::size_t index : chosen) hull.push_back(points[index]);
    return hull;
}

}  // namespace freecut::engine
