#include "polygon_triangulate.h"

#include <algorithm>
#include <cmath>

#include "ring_index.h"

namespace freecut::detail {

namespace {

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double squaredLength(const glm::dvec2& a, const glm::dvec2& b) {
    const glm::dvec2 d = b - a;
    return d.x * d.x + d.y * d.y;
}

// 1 for an equilateral triangle, 0 for a degenerate one.
double shapeQuality(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const double edges = squaredLength(a, b) + squaredLength(b, c) + squaredLength(c, a);
    return edges > 0.0 ? 2.0 * std::sqrt(3.0) * cross(a, b, c) / edges : 0.0;
}

// A point within this fraction of the ear's size outside one of its edges
// counts as on that edge: a corner and the crossings on its edge are
// collinear only up to rounding, and an ear that leaves them behind would
// leave a zero-area triangle for the end.
constexpr double kOnEdgeRelative = 1e-12;

// An ear a, b, c with its edges' lengths and the slack of insideOrOn, found
// once per ear (not per point tested against it).
struct Ear {
    glm::dvec2 a, b, c;
    double slackAB, slackBC, slackCA;
    Ear(const glm::dvec2& a_, const glm::dvec2& b_, const glm::dvec2& c_) : a(a_), b(b_), c(c_) {
        const double ab = squaredLength(a, b), bc = squaredLength(b, c), ca = squaredLength(c, a);
        const double slack = kOnEdgeRelative * std::sqrt(std::max({ab, bc, ca}));
        slackAB = -slack * std::sqrt(ab);
        slackBC = -slack * std::sqrt(bc);
        slackCA = -slack * std::sqrt(ca);
    }
    [[nodiscard]] bool insideOrOn(const glm::dvec2& p) const {
        return cross(a, b, p) >= slackAB && cross(b, c, p) >= slackBC && cross(c, a, p) >= slackCA;
    }
};

double signedArea(const glm::dvec2* points, const std::vector<int>& polygon) {
    double area = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = points[polygon[i]];
        const glm::dvec2& b = points[polygon[nextInRing(i, polygon.size())]];
        area += a.x * b.y - a.y * b.x;
    }
    return 0.5 * area;
}

// An ear whose shape quality is below this is (nearly) three collinear points,
// e.g. two crossings and a corner on one edge: never the first choice.
constexpr double kMinEarQuality = 1e-8;

// Quality is at most 1, so this puts every avoided ear behind every other.
constexpr double kAvoidedEarPenalty = 2.0;

}  // namespace

bool triangulatePolygon(const std::vector<glm::dvec2>& points, const std::vector<int>& polygon,
                        std::vector<std::array<int, 3>>& triangles, const std::vector<bool>& avoid) {
    const std::vector<std::uint8_t> flags(avoid.begin(), avoid.end());
    std::vector<int> ring;
    return triangulatePolygon(points.data(), polygon.data(), polygon.size(), triangles, ring,
                              flags.empty() ? nullptr : flags.data());
}

bool triangulatePolygon(const glm::dvec2* points, const int* polygon, std::size_t count,
                        std::vector<std::array<int, 3>>& triangles, std::vector<int>& ring, const std::uint8_t* avoid) {
    ring.clear();
    for (std::size_t i = 0; i < count; ++i) {
        if (ring.empty() || ring.back() != polygon[i]) ring.push_back(polygon[i]);
    }
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3 || !(signedArea(points, ring) > 0.0)) return false;

    while (ring.size() > 3) {
        const std::size_t n = ring.size();
        std::size_t best = n;
        double bestQuality = 0.0;
        std::size_t fallback = 0;
        double fallbackArea = -1.0;
        for (std::size_t i = 0; i < n; ++i) {
            const int prev = ring[previousInRing(i, n)], cur = ring[i], next = ring[nextInRing(i, n)];
            const glm::dvec2 &a = points[prev], &b = points[cur], &c = points[next];
            const double area = cross(a, b, c);
            if (area > fallbackArea) {
                fallbackArea = area;
                fallback = i;
            }
            if (!(area > 0.0)) continue;
            double quality = shapeQuality(a, b, c);
            if (quality < kMinEarQuality) continue;
            if (avoid != nullptr && avoid[prev] && avoid[next]) quality -= kAvoidedEarPenalty;
            // An ear that could not beat the best so far is not worth the test against every other point.
            if (best != n && !(quality > bestQuality)) continue;
            const Ear ear(a, b, c);
            bool blocked = false;
            for (std::size_t j = 0; j < n && !blocked; ++j) {
                const int other = ring[j];
                if (other == prev || other == cur || other == next) continue;
                const glm::dvec2& p = points[other];
                if (p == a || p == b || p == c) continue;
                blocked = ear.insideOrOn(p);
            }
            if (blocked) continue;
            best = i;
            bestQuality = quality;
        }
        // No clean ear only happens through rounding on nearly degenerate
        // input; the largest convex corner keeps the fan going.
        const std::size_t ear = best < n ? best : fallback;
        triangles.push_back({ring[previousInRing(ear, n)], ring[ear], ring[nextInRing(ear, n)]});
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(ear));
    }
    triangles.push_back({ring[0], ring[1], ring[2]});
    return true;
}

}  // namespace freecut::detail
