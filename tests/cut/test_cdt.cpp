// The CGAL constrained Delaunay backend of the caps stage: coverage and orientation, even-odd depth
// against point-in-polygon, the Delaunay property across unconstrained edges, Euler's triangle count,
// and the statuses for inputs that would make CGAL insert a vertex.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/cdt.h"

namespace freecut::detail {
namespace {

using Loop = std::vector<std::uint32_t>;  // point indices of one closed polygon
using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

/// Small multiples of 0.5 make every determinant below exact in double, so the
/// orientation and incircle checks of the grid tests need no tolerance.
constexpr double kExact = 0.0;
/// For random coordinates in [-2, 2]: far above the rounding of a 4x4 determinant of such values.
constexpr double kRandomIncircleTolerance = 1e-12;

// ---------------------------------------------------------------------------------------------
// Building inputs.

/// Appends the polygon to the input as points and a closed chain of segments; returns its indices.
Loop addLoop(CdtInput& input, const std::vector<glm::dvec2>& polygon) {
    Loop loop;
    for (const glm::dvec2& p : polygon) {
        loop.push_back(static_cast<std::uint32_t>(input.points.size()));
        input.points.push_back(p);
    }
    for (std::size_t i = 0; i < loop.size(); ++i) input.segments.push_back({loop[i], loop[(i + 1) % loop.size()]});
    return loop;
}

/// Axis-aligned square [low, high]^2, counter-clockwise, with `perSide` vertices on each side.
std::vector<glm::dvec2> squarePolygon(double low, double high, int perSide) {
    std::vector<glm::dvec2> polygon;
    const double step = (high - low) / perSide;
    for (int i = 0; i < perSide; ++i) polygon.emplace_back(low + i * step, low);
    for (int i = 0; i < perSide; ++i) polygon.emplace_back(high, low + i * step);
    for (int i = 0; i < perSide; ++i) polygon.emplace_back(high - i * step, high);
    for (int i = 0; i < perSide; ++i) polygon.emplace_back(low, high - i * step);
    return polygon;
}

/// Star with `spikes` tips on radius `outer` and notches on radius `inner`, centred at the origin.
std::vector<glm::dvec2> starPolygon(int spikes, double outer, double inner) {
    std::vector<glm::dvec2> polygon;
    for (int i = 0; i < 2 * spikes; ++i) {
        const double angle = std::numbers::pi * i / spikes;
        const double radius = i % 2 == 0 ? outer : inner;
        polygon.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
    }
    return polygon;
}

// ---------------------------------------------------------------------------------------------
// Geometry of the result.

double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double signedArea(const CdtInput& input, const std::array<std::uint32_t, 3>& t) {
    return 0.5 * cross(input.points[t[0]], input.points[t[1]], input.points[t[2]]);
}

double polygonArea(const std::vector<glm::dvec2>& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        twice += a.x * b.y - a.y * b.x;
    }
    return 0.5 * twice;
}

/// > 0 when d lies strictly inside the circle through the counter-clockwise a, b, c.
double incircle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const glm::dvec2 ad = a - d, bd = b - d, cd = c - d;
    const double la = ad.x * ad.x + ad.y * ad.y, lb = bd.x * bd.x + bd.y * bd.y, lc = cd.x * cd.x + cd.y * cd.y;
    return ad.x * (bd.y * lc - lb * cd.y) - ad.y * (bd.x * lc - lb * cd.x) + la * (bd.x * cd.y - bd.y * cd.x);
}

bool insideLoop(const CdtInput& input, const Loop& loop, glm::dvec2 p) {
    bool inside = false;  // even-odd ray cast towards +x
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const glm::dvec2 a = input.points[loop[i]], b = input.points[loop[(i + 1) % loop.size()]];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    return inside;
}

glm::dvec2 centroid(const CdtInput& input, const std::array<std::uint32_t, 3>& t) {
    return (input.points[t[0]] + input.points[t[1]] + input.points[t[2]]) / 3.0;
}

EdgeKey undirected(std::uint32_t a, std::uint32_t b) {
    return {std::min(a, b), std::max(a, b)};
}

/// Undirected edge -> the triangles that have it.
std::map<EdgeKey, std::vector<std::size_t>> edgeTriangles(const CdtResult& result) {
    std::map<EdgeKey, std::vector<std::size_t>> incident;
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        const auto& tri = result.triangles[t];
        for (int k = 0; k < 3; ++k) incident[undirected(tri[k], tri[(k + 1) % 3])].push_back(t);
    }
    return incident;
}

std::set<EdgeKey> constrainedEdges(const CdtInput& input) {
    std::set<EdgeKey> edges;
    for (const auto& [a, b] : input.segments) edges.insert(undirected(a, b));
    return edges;
}

std::uint32_t oppositeVertex(const std::array<std::uint32_t, 3>& t, const EdgeKey& edge) {
    for (const std::uint32_t v : t)
        if (v != edge.first && v != edge.second) return v;
    return std::numeric_limits<std::uint32_t>::max();
}

// ---------------------------------------------------------------------------------------------
// Invariants every successful result must satisfy.

void expectWellFormed(const CdtInput& input, const CdtResult& result) {
    ASSERT_EQ(result.status, CdtStatus::Ok) << result.message;
    ASSERT_EQ(result.triangles.size(), result.depth.size());
    std::vector<bool> used(input.points.size(), false);
    for (const auto& t : result.triangles) {
        for (const std::uint32_t v : t) {
            ASSERT_LT(v, input.points.size());
            used[v] = true;
        }
        EXPECT_GT(signedArea(input, t), 0.0) << "triangle not counter-clockwise";
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "an input point is no vertex of the result";
}

void expectConstraintsBoundOddRegion(const CdtInput& input, const CdtResult& result) {
    const auto incident = edgeTriangles(result);
    for (const auto& [a, b] : input.segments) {
        const auto found = incident.find(undirected(a, b));
        ASSERT_NE(found, incident.end()) << "segment " << a << "-" << b << " is not an edge";
        const auto odd = std::count_if(found->second.begin(), found->second.end(),
                                       [&](std::size_t t) { return result.depth[t] % 2 == 1; });
        EXPECT_EQ(odd, 1) << "segment " << a << "-" << b;
    }
}

void expectDelaunayAcrossUnconstrainedEdges(const CdtInput& input, const CdtResult& result, double tolerance) {
    const std::set<EdgeKey> constrained = constrainedEdges(input);
    int checked = 0;
    for (const auto& [edge, triangles] : edgeTriangles(result)) {
        if (constrained.count(edge) != 0 || triangles.size() != 2) continue;
        const auto& near = result.triangles[triangles[0]];
        const std::uint32_t far = oppositeVertex(result.triangles[triangles[1]], edge);
        const double inside =
            incircle(input.points[near[0]], input.points[near[1]], input.points[near[2]], input.points[far]);
        EXPECT_LE(inside, tolerance) << "point " << far << " inside the circumcircle across edge " << edge.first << "-"
                                     << edge.second;
        ++checked;
    }
    EXPECT_GT(checked, 0);
}

/// Depth must be the number of (nested, non-touching) loops around each triangle.
void expectDepthCountsEnclosingLoops(const CdtInput& input, const CdtResult& result, const std::vector<Loop>& loops) {
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        const glm::dvec2 c = centroid(input, result.triangles[t]);
        const auto enclosing =
            std::count_if(loops.begin(), loops.end(), [&](const Loop& loop) { return insideLoop(input, loop, c); });
        EXPECT_EQ(result.depth[t], static_cast<std::uint32_t>(enclosing)) << "triangle " << t;
    }
}

std::map<std::uint32_t, double> areaByDepth(const CdtInput& input, const CdtResult& result) {
    std::map<std::uint32_t, double> area;
    for (std::size_t t = 0; t < result.triangles.size(); ++t)
        area[result.depth[t]] += signedArea(input, result.triangles[t]);
    return area;
}

double oddDepthArea(const CdtInput& input, const CdtResult& result) {
    double area = 0.0;
    for (const auto& [depth, a] : areaByDepth(input, result))
        if (depth % 2 == 1) area += a;
    return area;
}

/// Hull vertices by Andrew's monotone chain (strict turns only: random points have no collinear triples).
std::size_t hullSize(std::vector<glm::dvec2> points) {
    std::sort(points.begin(), points.end(),
              [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<glm::dvec2> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
        hull[k++] = points[i];
    }
    return k - 1;
}

// ---------------------------------------------------------------------------------------------
// Scenes.

struct Scene {
    CdtInput input;
    std::vector<Loop> loops;
};

/// Square [0, 10]^2 with the hole [3, 7]^2 and a half-unit grid of Steiner points strictly inside the annulus.
Scene annulusScene() {
    Scene scene;
    scene.loops.push_back(addLoop(scene.input, squarePolygon(0.0, 10.0, 5)));
    std::vector<glm::dvec2> hole = squarePolygon(3.0, 7.0, 4);
    std::reverse(hole.begin(), hole.end());  // a hole runs clockwise, as a cap's inner loop would
    scene.loops.push_back(addLoop(scene.input, hole));
    for (double x = 0.5; x < 10.0; x += 0.5) {
        for (double y = 0.5; y < 10.0; y += 0.5) {
            const bool onOrInHole = x >= 3.0 && x <= 7.0 && y >= 3.0 && y <= 7.0;
            if (!onOrInHole) scene.input.points.emplace_back(x, y);
        }
    }
    return scene;
}

/// Points uniform in [-2, 2]^2 plus a 40-spike star loop inside them.
Scene randomStarScene(unsigned seed, int randomPoints) {
    Scene scene;
    scene.loops.push_back(addLoop(scene.input, starPolygon(40, 1.5, 0.7)));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
    for (int i = 0; i < randomPoints; ++i) scene.input.points.emplace_back(coordinate(rng), coordinate(rng));
    return scene;
}

/// A cap-like input: a circular loop and a square grid of Steiner points inside it, about `total` points.
CdtInput capLikeInput(int total) {
    constexpr double kRadius = 1.0;
    const int loopVertices = std::max(16, static_cast<int>(std::sqrt(total) * 4.0));
    CdtInput input;
    std::vector<glm::dvec2> circle;
    for (int i = 0; i < loopVertices; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / loopVertices;
        circle.emplace_back(kRadius * std::cos(angle), kRadius * std::sin(angle));
    }
    addLoop(input, circle);
    // Grid spacing that puts (total - loopVertices) points inside the disc (area pi r^2).
    const double spacing = std::sqrt(std::numbers::pi * kRadius * kRadius / (total - loopVertices));
    const double margin = 0.5 * spacing;  // keeps Steiner points off the loop's chords
    for (double x = -kRadius; x <= kRadius; x += spacing)
        for (double y = -kRadius; y <= kRadius; y += spacing)
            if (std::hypot(x, y) < kRadius - margin) input.points.emplace_back(x, y);
    return input;
}

// ---------------------------------------------------------------------------------------------
// Tests.

TEST(Cdt, AnnulusWithGridSteinerPointsCoversExactlyTheAnnulus) {
    const Scene scene = annulusScene();
    const CdtResult result = triangulateConstrained(scene.input);
    expectWellFormed(scene.input, result);
    EXPECT_DOUBLE_EQ(oddDepthArea(scene.input, result), 100.0 - 16.0);
    const auto area = areaByDepth(scene.input, result);
    EXPECT_DOUBLE_EQ(area.at(2), 16.0) << "the hole";
    EXPECT_EQ(area.count(0), 0u) << "the convex hull is the outer loop";
    expectConstraintsBoundOddRegion(scene.input, result);
    expectDelaunayAcrossUnconstrainedEdges(scene.input, result, kExact);
    expectDepthCountsEnclosingLoops(scene.input, result, scene.loops);
}

TEST(Cdt, NestedLoopsGetDepthsOneTwoThree) {
    Scene scene;
    scene.loops.push_back(addLoop(scene.input, squarePolygon(0.0, 12.0, 3)));
    scene.loops.push_back(addLoop(scene.input, squarePolygon(2.0, 10.0, 2)));
    scene.loops.push_back(addLoop(scene.input, squarePolygon(4.0, 8.0, 2)));
    for (const glm::dvec2 corner : {glm::dvec2(-2, -2), glm::dvec2(14, -2), glm::dvec2(14, 14), glm::dvec2(-2, 14)})
        scene.input.points.push_back(corner);   // outside everything: a depth-0 ring
    scene.input.points.emplace_back(6.0, 6.5);  // a Steiner point in the innermost square
    const CdtResult result = triangulateConstrained(scene.input);
    expectWellFormed(scene.input, result);
    const auto area = areaByDepth(scene.input, result);
    ASSERT_EQ(area.size(), 4u);
    EXPECT_DOUBLE_EQ(area.at(0), 256.0 - 144.0);
    EXPECT_DOUBLE_EQ(area.at(1), 144.0 - 64.0);
    EXPECT_DOUBLE_EQ(area.at(2), 64.0 - 16.0);
    EXPECT_DOUBLE_EQ(area.at(3), 16.0);
    expectConstraintsBoundOddRegion(scene.input, result);
    expectDelaunayAcrossUnconstrainedEdges(scene.input, result, kExact);
    expectDepthCountsEnclosingLoops(scene.input, result, scene.loops);
}

TEST(Cdt, RandomPointsAndStarObeyEulerAndEvenOdd) {
    constexpr int kRandomPoints = 1500;
    for (const unsigned seed : {1u, 2u, 3u}) {
        const Scene scene = randomStarScene(seed, kRandomPoints);
        const CdtResult result = triangulateConstrained(scene.input);
        expectWellFormed(scene.input, result);
        const std::size_t n = scene.input.points.size();
        EXPECT_EQ(result.triangles.size(), 2 * n - hullSize(scene.input.points) - 2) << "seed " << seed;
        EXPECT_NEAR(oddDepthArea(scene.input, result), polygonArea(starPolygon(40, 1.5, 0.7)), 1e-12);
        expectConstraintsBoundOddRegion(scene.input, result);
        expectDelaunayAcrossUnconstrainedEdges(scene.input, result, kRandomIncircleTolerance);
        expectDepthCountsEnclosingLoops(scene.input, result, scene.loops);
    }
}

TEST(Cdt, DuplicatePointIsReportedWithBothIndices) {
    CdtInput input;
    addLoop(input, squarePolygon(0.0, 4.0, 1));
    input.points.emplace_back(1.0, 1.0);
    input.points.emplace_back(2.0, 2.0);
    input.points.emplace_back(1.0, 1.0);  // index 6 repeats index 4
    const CdtResult result = triangulateConstrained(input);
    EXPECT_EQ(result.status, CdtStatus::DuplicatePoint);
    EXPECT_NE(result.message.find("points 4 and 6"), std::string::npos) << result.message;
    EXPECT_TRUE(result.triangles.empty());
}

TEST(Cdt, SignedZeroesAreTheSamePosition) {
    CdtInput input;
    input.points = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {-0.0, 0.0}};
    EXPECT_EQ(triangulateConstrained(input).status, CdtStatus::DuplicatePoint);
}

TEST(Cdt, CrossingSegmentsAreReportedWithBothSegments) {
    CdtInput input;
    input.points = {{0, 0}, {4, 4}, {0, 4}, {4, 0}, {-1, 2}};
    input.segments = {{0, 1}, {2, 3}};
    const CdtResult result = triangulateConstrained(input);
    EXPECT_EQ(result.status, CdtStatus::CrossingSegments);
    EXPECT_NE(result.message.find("segment 0"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("segment 1"), std::string::npos) << result.message;
}

TEST(Cdt, SelfIntersectingLoopIsCrossing) {
    CdtInput input;
    addLoop(input, {{0, 0}, {4, 4}, {4, 0}, {0, 4}});  // a bow tie
    EXPECT_EQ(triangulateConstrained(input).status, CdtStatus::CrossingSegments);
}

TEST(Cdt, SteinerPointOnALoopEdgeIsCrossing) {
    CdtInput input;
    addLoop(input, squarePolygon(0.0, 4.0, 1));
    input.points.emplace_back(2.0, 0.0);  // on the bottom edge 0-1
    const CdtResult result = triangulateConstrained(input);
    EXPECT_EQ(result.status, CdtStatus::CrossingSegments);
    EXPECT_NE(result.message.find("point 4"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("segment 0"), std::string::npos) << result.message;
}

TEST(Cdt, LoopTouchingAnotherLoopsEdgeIsCrossing) {
    CdtInput input;
    addLoop(input, squarePolygon(0.0, 4.0, 1));
    addLoop(input, {{4, 2}, {6, 1}, {6, 3}});  // vertex 4 on the right edge of the square
    EXPECT_EQ(triangulateConstrained(input).status, CdtStatus::CrossingSegments);
}

TEST(Cdt, CollinearOverlapAndRepeatedSegmentsAreCrossing) {
    CdtInput overlap;
    overlap.points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1, 2}};
    overlap.segments = {{0, 2}, {1, 3}};
    EXPECT_EQ(triangulateConstrained(overlap).status, CdtStatus::CrossingSegments);

    CdtInput repeated;
    addLoop(repeated, squarePolygon(0.0, 4.0, 1));
    repeated.segments.push_back({1, 0});  // the first edge again, reversed
    const CdtResult result = triangulateConstrained(repeated);
    EXPECT_EQ(result.status, CdtStatus::CrossingSegments);
    EXPECT_NE(result.message.find("segment 4"), std::string::npos) << result.message;
}

TEST(Cdt, MalformedSegmentsAndCoordinatesAreInvalid) {
    CdtInput outOfRange;
    outOfRange.points = {{0, 0}, {1, 0}, {0, 1}};
    outOfRange.segments = {{0, 3}};
    EXPECT_EQ(triangulateConstrained(outOfRange).status, CdtStatus::InvalidInput);

    CdtInput zeroLength = outOfRange;
    zeroLength.segments = {{1, 1}};
    EXPECT_EQ(triangulateConstrained(zeroLength).status, CdtStatus::InvalidInput);

    CdtInput notFinite = outOfRange;
    notFinite.segments.clear();
    notFinite.points[2].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(triangulateConstrained(notFinite).status, CdtStatus::InvalidInput);
}

TEST(Cdt, FewOrCollinearPointsGiveNoTriangles) {
    for (const std::vector<glm::dvec2>& points :
         {std::vector<glm::dvec2>{}, std::vector<glm::dvec2>{{1, 1}}, std::vector<glm::dvec2>{{0, 0}, {1, 1}},
          std::vector<glm::dvec2>{{0, 0}, {1, 1}, {2, 2}, {5, 5}}}) {
        CdtInput input;
        input.points = points;
        const CdtResult result = triangulateConstrained(input);
        EXPECT_EQ(result.status, CdtStatus::Ok) << result.message;
        EXPECT_TRUE(result.triangles.empty());
    }
    CdtInput collinearChain;
    collinearChain.points = {{0, 0}, {1, 1}, {2, 2}, {5, 5}};
    collinearChain.segments = {{0, 1}, {2, 3}};
    EXPECT_EQ(triangulateConstrained(collinearChain).status, CdtStatus::Ok);
    collinearChain.segments = {{0, 2}};  // through point 1
    EXPECT_EQ(triangulateConstrained(collinearChain).status, CdtStatus::CrossingSegments);
}

/// Printed, never asserted (CONVENTIONS: tests do not assert timings).
TEST(Cdt, TimingForCapSizedInputs) {
    constexpr int kRepetitions = 5;
    for (const int total : {2000, 10000}) {
        const CdtInput input = capLikeInput(total);
        double bestMs = std::numeric_limits<double>::infinity();
        CdtResult result;
        for (int r = 0; r < kRepetitions; ++r) {
            const auto start = std::chrono::steady_clock::now();
            result = triangulateConstrained(input);
            const auto stop = std::chrono::steady_clock::now();
            bestMs = std::min(bestMs, std::chrono::duration<double, std::milli>(stop - start).count());
        }
        ASSERT_EQ(result.status, CdtStatus::Ok) << result.message;
        std::cout << "[ timing   ] triangulateConstrained: " << input.points.size() << " points, "
                  << input.segments.size() << " segments, " << result.triangles.size() << " triangles: " << bestMs
                  << " ms (best of " << kRepetitions << ")\n";
    }
}

}  // namespace
}  // namespace freecut::detail
