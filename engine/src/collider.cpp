#include "freecut/engine/collider.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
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

double convexHullVolume(const std::vector<glm::dvec3>& points) {
    if (points.size() < 4) return 0.0;
    btConvexHullComputer hull;
    hull.compute(&points[0].x, static_cast<int>(sizeof(glm::dvec3)), static_cast<int>(points.size()), 0, 0);
    double sixVolume = 0.0;
    for (int f = 0; f < hull.faces.size(); ++f) {
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        const btVector3& a = hull.vertices[first->getSourceVertex()];
        // Fan over the face's edges that do not touch its first vertex.
        for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
             e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace()) {
            const btVector3& b = hull.vertices[e->getSourceVertex()];
            const btVector3& c = hull.vertices[e->getTargetVertex()];
            sixVolume += double(a.dot(b.cross(c)));
        }
    }
    return std::abs(sixVolume) / 6.0;
}

namespace {

std::size_t nearestCentre(const glm::dvec3& p, const std::vector<glm::dvec3>& centres) {
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < centres.size(); ++c) {
        const glm::dvec3 d = p - centres[c];
        const double squared = glm::dot(d, d);
        if (squared < best) {
            best = squared;
            nearest = c;
        }
    }
    return nearest;
}

/// k-means centres over (a regular subsample of) the points, seeded by farthest-point sampling: deterministic.
std::vector<glm::dvec3> kMeansCentres(const std::vector<glm::dvec3>& points, std::size_t k) {
    constexpr std::size_t kMaxSamples = 2048;  // enough to place a dozen centres; keeps big pieces cheap
    constexpr int kIterations = 10;            // k-means on a few thousand points settles well within this
    const std::size_t stride = (points.size() + kMaxSamples - 1) / kMaxSamples;
    std::vector<glm::dvec3> samples;
    for (std::size_t i = 0; i < points.size(); i += stride) samples.push_back(points[i]);
    std::vector<glm::dvec3> centres = {samples.front()};
    std::vector<double> distance(samples.size(), std::numeric_limits<double>::infinity());
    while (centres.size() < k) {
        std::size_t farthest = 0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            distance[i] = std::min(distance[i], glm::distance(samples[i], centres.back()));
            if (distance[i] > distance[farthest]) farthest = i;
        }
        centres.push_back(samples[farthest]);
    }
    for (int iteration = 0; iteration < kIterations; ++iteration) {
        std::vector<glm::dvec3> sum(centres.size(), glm::dvec3(0.0));
        std::vector<std::size_t> count(centres.size(), 0);
        for (const glm::dvec3& p : samples) {
            const std::size_t c = nearestCentre(p, centres);
            sum[c] += p;
            ++count[c];
        }
        for (std::size_t c = 0; c < centres.size(); ++c) {
            if (count[c] > 0) centres[c] = sum[c] / static_cast<double>(count[c]);
        }
    }
    return centres;
}

}  // namespace

std::vector<std::vector<glm::dvec3>> colliderHulls(const std::vector<glm::dvec3>& positions,
                                                   const std::vector<std::uint32_t>& indices, double volume) {
    std::vector<std::vector<glm::dvec3>> hulls;
    if (indices.empty()) return hulls;
    hulls.push_back(simplifiedHull(positions));
    const std::size_t triangles = indices.size() / 3;
    if (!(convexHullVolume(hulls.front()) > kConcaveHullVolumeRatio * volume) || triangles < kMaxCompoundHulls) {
        return hulls;
    }
    std::vector<glm::dvec3> centroids(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        centroids[t] =
            (positions[indices[3 * t]] + positions[indices[3 * t + 1]] + positions[indices[3 * t + 2]]) / 3.0;
    }
    const std::vector<glm::dvec3> centres = kMeansCentres(centroids, kMaxCompoundHulls);
    // Each vertex once per group (a vertex of several groups' triangles belongs to each of them).
    std::vector<std::vector<glm::dvec3>> groups(centres.size());
    std::vector<std::size_t> lastGroup(positions.size(), centres.size());
    std::vector<std::vector<std::uint32_t>> members(centres.size());
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::size_t g = nearestCentre(centroids[t], centres);
        for (int corner = 0; corner < 3; ++corner) members[g].push_back(indices[3 * t + corner]);
    }
    for (std::size_t g = 0; g < centres.size(); ++g) {
        for (std::uint32_t v : members[g]) {
            if (lastGroup[v] == g) continue;
            lastGroup[v] = g;
            groups[g].push_back(positions[v]);
        }
    }
    hulls.clear();
    for (const std::vector<glm::dvec3>& group : groups) {
        if (group.size() >= 4) hulls.push_back(simplifiedHull(group));
    }
    return hulls;
}

}  // namespace freecut::engine
