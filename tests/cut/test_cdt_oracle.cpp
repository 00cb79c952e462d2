// freecut's constrained Delaunay triangulation (cdt.cpp) against CGAL's (oracle/cdt_cgal_oracle.cpp) on
// random, degenerate (lattice, collinear, cocircular), constrained (random polygons, nested loops, loops
// touching at a vertex) and failing inputs (crossing segments, duplicate points, a point inside a
// segment, a segment listed twice). Both must give the same status; on Ok both must be valid constrained
// Delaunay triangulations, checked with the exact predicates (ccw, every segment an edge, every
// unconstrained interior edge locally Delaunay, 2n - h - 2 triangles tiling the hull), with the same
// odd-depth area, and, where no four points are cocircular, the same triangles with the same depths.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/cdt.h"
#include "../../modules/cut/src/exact_predicates.h"
#include "oracle/cdt_cgal_oracle.h"

namespace freecut::detail {
namespace {

using Triple = std::array<std::uint32_t, 3>;
using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

/// Odd-depth areas are sums of the same triangles' areas in different orders (or of different
/// triangulations of the same region): equal up to rounding, relative to the region's size.
constexpr double kAreaRelativeTolerance = 1e-12;

EdgeKey undirected(std::uint32_t a, std::uint32_t b) {
    return {std::min(a, b), std::max(a, b)};
}

/// Points on the boundary of the convex hull, collinear ones included (strict hull by monotone chain,
/// then every point on one of its edges).
std::size_t hullPointCount(const std::vector<glm::dvec2>& points) {
    std::vector<glm::dvec2> sorted = points;
    std::sort(sorted.begin(), sorted.end(),
              [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<glm::dvec2> hull(2 * sorted.size() + 1);
    std::size_t k = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        while (k >= 2 && orient2d(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
        hull[k++] = sorted[i];
    }
    for (std::size_t i = sorted.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && orient2d(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
        hull[k++] = sorted[i];
    }
    hull.resize(k - 1);
    std::size_t onHull = 0;
    for (const glm::dvec2& p : points) {
        for (std::size_t e = 0; e < hull.size(); ++e) {
            const glm::dvec2 a = hull[e], b = hull[(e + 1) % hull.size()];
            const bool between = std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
                                 std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
            if (orient2d(a, b, p) == 0 && between) {
                ++onHull;
                break;
            }
        }
    }
    return onHull;
}

/// Every property of a valid CDT of `input`, exactly (the unfiltered predicates: independent of the filters).
void expectValidCdt(const CdtInput& input, const CdtResult& result, const std::string& who) {
    ASSERT_EQ(result.status, CdtStatus::Ok) << who << ": " << result.message;
    ASSERT_EQ(result.triangles.size(), result.depth.size()) << who;
    const auto& p = input.points;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;  // edge -> its triangle
    std::vector<bool> used(p.size(), false);
    for (std::uint32_t t = 0; t < result.triangles.size(); ++t) {
        const Triple& tri = result.triangles[t];
        for (const std::uint32_t v : tri) {
            ASSERT_LT(v, p.size()) << who;
            used[v] = true;
        }
        ASSERT_EQ(orient2dExact(p[tri[0]], p[tri[1]], p[tri[2]]), 1) << who << ": triangle " << t << " not ccw";
        for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(directed.emplace(std::pair{tri[k], tri[(k + 1) % 3]}, t).second)
                << who << ": directed edge twice (overlap or fold)";
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << who << ": an input point is no vertex";
    EXPECT_EQ(result.triangles.size(), 2 * p.size() - hullPointCount(p) - 2) << who << ": not 2n - h - 2";
    std::set<EdgeKey> constrained;
    for (const auto& [a, b] : input.segments) {
        constrained.insert(undirected(a, b));
        EXPECT_TRUE(directed.count({a, b}) + directed.count({b, a}) > 0) << who << ": segment " << a << "-" << b
                                                                          << " is no edge";
    }
    for (const auto& [edge, t] : directed) {
        const auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end()) {
            // A hull edge: nothing beyond it.
            for (const glm::dvec2& q : p) ASSERT_GE(orient2dExact(p[edge.first], p[edge.second], q), 0) << who;
            continue;
        }
        if (constrained.count(undirected(edge.first, edge.second)) != 0) {
            // One more constraint to cross on one side, or (a segment that closes no loop) none.
            const std::uint32_t near = result.depth[t], far = result.depth[twin->second];
            EXPECT_LE(std::max(near, far) - std::min(near, far), 1u) << who << ": depth jumps across a segment";
            continue;
        }
        EXPECT_EQ(result.depth[t], result.depth[twin->second]) << who << ": depth jumps across a free edge";
        const Triple& near = result.triangles[t];
        const Triple& far = result.triangles[twin->second];
        std::uint32_t apex = far[0];
        for (const std::uint32_t v : far)
            if (v != edge.first && v != edge.second) apex = v;
        ASSERT_LE(incircleExact(p[near[0]], p[near[1]], p[near[2]], p[apex]), 0) << who << ": not locally Delaunay";
    }
}

double oddDepthArea(const CdtInput& input, const CdtResult& result) {
    double twice = 0.0;
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        if (result.depth[t] % 2 == 0) continue;
        const glm::dvec2 a = input.points[result.triangles[t][0]], b = input.points[result.triangles[t][1]],
                         c = input.points[result.triangles[t][2]];
        twice += (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    }
    return 0.5 * twice;
}

/// Triangle -> depth, each triangle rotated to start at its least index.
std::map<Triple, std::uint32_t> canonical(const CdtResult& result) {
    std::map<Triple, std::uint32_t> set;
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        Triple tri = result.triangles[t];
        std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
        set.emplace(tri, result.depth[t]);
    }
    return set;
}

enum class Cocircular { Maybe, Never };

/// Same status as CGAL; on Ok both valid, same count, same odd area, and (no cocircular four) the same
/// triangles with the same depths.
void expectAgreesWithOracle(const CdtInput& input, Cocircular cocircular, const std::string& name) {
    SCOPED_TRACE(name);
    const CdtResult ours = triangulateConstrained(input);
    const CdtResult oracle = triangulateConstrainedCgal(input);
    ASSERT_EQ(ours.status, oracle.status) << "ours: " << ours.message << " | CGAL: " << oracle.message;
    if (ours.status != CdtStatus::Ok) {
        EXPECT_FALSE(ours.message.empty());
        EXPECT_TRUE(ours.triangles.empty());
        return;
    }
    if (oracle.triangles.empty()) {
        EXPECT_TRUE(ours.triangles.empty()) << "CGAL found every point collinear";
        return;
    }
    expectValidCdt(input, ours, "ours");
    expectValidCdt(input, oracle, "CGAL");
    ASSERT_EQ(ours.triangles.size(), oracle.triangles.size());
    const double area = oddDepthArea(input, oracle);
    EXPECT_NEAR(oddDepthArea(input, ours), area, kAreaRelativeTolerance * (1.0 + std::fabs(area)));
    if (cocircular == Cocircular::Never) {
        EXPECT_EQ(canonical(ours), canonical(oracle));
    }
    const CdtResult again = triangulateConstrained(input);
    EXPECT_EQ(again.triangles, ours.triangles) << "not deterministic";
    EXPECT_EQ(again.depth, ours.depth) << "not deterministic";
}

// ---------------------------------------------------------------------------------------------
// Inputs.

void addLoop(CdtInput& input, const std::vector<glm::dvec2>& polygon) {
    const auto first = static_cast<std::uint32_t>(input.points.size());
    input.points.insert(input.points.end(), polygon.begin(), polygon.end());
    const auto n = static_cast<std::uint32_t>(polygon.size());
    for (std::uint32_t i = 0; i < n; ++i) input.segments.push_back({first + i, first + (i + 1) % n});
}

/// A simple polygon: random radii at sorted random angles around `centre` (star-shaped, so simple).
std::vector<glm::dvec2> randomStarPolygon(std::mt19937& rng, glm::dvec2 centre, double minRadius, double maxRadius,
                                          int vertices) {
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), radius(minRadius, maxRadius);
    std::vector<double> angles(static_cast<std::size_t>(vertices));
    for (double& a : angles) a = angle(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<glm::dvec2> polygon;
    for (const double a : angles) {
        const double r = radius(rng);
        polygon.push_back(centre + r * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return polygon;
}

void addRandomPoints(CdtInput& input, std::mt19937& rng, double low, double high, int count) {
    std::uniform_real_distribution<double> coordinate(low, high);
    for (int i = 0; i < count; ++i) input.points.emplace_back(coordinate(rng), coordinate(rng));
}

/// A CDT input as tests/data/cdt stores it: one "x y" line per point (17 digits: the doubles bit for
/// bit), a line "S", then one "a b" line per segment.
CdtInput readCdtInput(const std::string& path) {
    CdtInput input;
    std::ifstream file(path);
    std::string token;
    while (file >> token && token != "S") {
        double y = 0.0;
        file >> y;
        input.points.emplace_back(std::stod(token), y);
    }
    std::uint32_t a = 0, b = 0;
    while (file >> a >> b) input.segments.push_back({a, b});
    return input;
}

// ---------------------------------------------------------------------------------------------
// Tests.

TEST(CdtOracle, BenchCapInputs) {
    // The first cap triangulation of two bench cuts (slicebench --stroke freeform): bunny-8k's 303 loop
    // points and 149 grid cell centres (cocircular fours), dragon-100k's 1,162 loop points and 7 more.
    for (const auto& [name, points, segments] :
         {std::tuple{"bunny-8k", 452u, 303u}, std::tuple{"dragon-100k", 1169u, 1162u}}) {
        const CdtInput input = readCdtInput(std::string(FREECUT_TEST_DATA) + "/cdt/" + name + "-freeform-cap.txt");
        ASSERT_EQ(input.points.size(), points) << name;
        ASSERT_EQ(input.segments.size(), segments) << name;
        expectAgreesWithOracle(input, Cocircular::Maybe, name);
    }
}

TEST(CdtOracle, RandomPoints) {
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        CdtInput input;
        addRandomPoints(input, rng, -1.0, 1.0, 3 + static_cast<int>(seed * 13 % 400));
        expectAgreesWithOracle(input, Cocircular::Never, "random points seed " + std::to_string(seed));
    }
}

TEST(CdtOracle, LatticesCollinearAndCocircular) {
    for (unsigned seed = 1; seed <= 30; ++seed) {
        std::mt19937 rng(seed);
        // A random subset of a square lattice, far from the origin: collinear rows and cocircular cells.
        CdtInput lattice;
        const double offset = seed % 3 == 0 ? 1.0e6 : 0.0;
        const double spacing = seed % 2 == 0 ? 0.1 : 1.0;
        std::bernoulli_distribution keep(0.3 + 0.02 * seed);
        for (int i = 0; i < 18; ++i)
            for (int j = 0; j < 18; ++j)
                if (keep(rng)) lattice.points.emplace_back(offset + i * spacing, offset + j * spacing);
        expectAgreesWithOracle(lattice, Cocircular::Maybe, "lattice seed " + std::to_string(seed));
    }
    // Every point on one line, and all but one.
    CdtInput line;
    for (int i = 0; i < 30; ++i) line.points.emplace_back(0.25 * i, 3.0 - 0.5 * i);
    for (int i = 0; i + 1 < 30; i += 2) line.segments.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
    expectAgreesWithOracle(line, Cocircular::Maybe, "collinear");
    line.points.emplace_back(1.0, 1.0);
    expectAgreesWithOracle(line, Cocircular::Maybe, "collinear and one");
    line.points.emplace_back(-5.0, -3.0);
    expectAgreesWithOracle(line, Cocircular::Maybe, "collinear and two");
    // Twenty integer points on the circle of radius 25 (Pythagorean triples) and its centre.
    CdtInput circle;
    for (const auto& [x, y] : {std::pair{7, 24}, {15, 20}, {20, 15}, {24, 7}})
        for (const int sx : {-1, 1})
            for (const int sy : {-1, 1}) circle.points.emplace_back(sx * x, sy * y);
    for (const auto& [x, y] : {std::pair{25, 0}, {-25, 0}, {0, 25}, {0, -25}}) circle.points.emplace_back(x, y);
    expectAgreesWithOracle(circle, Cocircular::Maybe, "cocircular");
    circle.points.emplace_back(0.0, 0.0);
    expectAgreesWithOracle(circle, Cocircular::Maybe, "cocircular and centre");
}

TEST(CdtOracle, CapLikeLoopsWithGridSteinerPoints) {
    for (unsigned seed = 1; seed <= 30; ++seed) {
        std::mt19937 rng(seed);
        CdtInput input;
        const std::vector<glm::dvec2> outer = randomStarPolygon(rng, {0, 0}, 0.8, 1.0, 20 + static_cast<int>(seed * 7));
        addLoop(input, outer);
        // Square-grid cell centres well inside the loop (inside the inner radius), as the caps add them.
        const double spacing = 0.05 + 0.01 * (seed % 5);
        for (double x = -1.0 + 0.5 * spacing; x < 1.0; x += spacing)
            for (double y = -1.0 + 0.5 * spacing; y < 1.0; y += spacing)
                if (std::hypot(x, y) < 0.8 - spacing) input.points.emplace_back(x, y);
        expectAgreesWithOracle(input, Cocircular::Maybe, "cap-like seed " + std::to_string(seed));
    }
}

TEST(CdtOracle, RandomPolygonsNestedAndTouching) {
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        // Nested loops (radius bands apart) with random points, some outside everything.
        CdtInput nested;
        addLoop(nested, randomStarPolygon(rng, {0, 0}, 2.5, 3.0, 30));
        addLoop(nested, randomStarPolygon(rng, {0, 0}, 1.5, 2.0, 20));
        addLoop(nested, randomStarPolygon(rng, {0, 0}, 0.3, 1.0, 12));
        addRandomPoints(nested, rng, -3.5, 3.5, static_cast<int>(seed * 5));
        expectAgreesWithOracle(nested, Cocircular::Never, "nested seed " + std::to_string(seed));

        // Two loops sharing one vertex: the second starts at the first's rightmost vertex and goes right.
        CdtInput touching;
        std::vector<glm::dvec2> left = randomStarPolygon(rng, {0, 0}, 0.5, 1.0, 15);
        addLoop(touching, left);
        const auto rightmost = static_cast<std::uint32_t>(
            std::max_element(left.begin(), left.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x; }) -
            left.begin());
        const glm::dvec2 tip = left[rightmost];
        const auto base = static_cast<std::uint32_t>(touching.points.size());
        touching.points.push_back(tip + glm::dvec2(1.0, 0.6));
        touching.points.push_back(tip + glm::dvec2(1.5, 0.0));
        touching.points.push_back(tip + glm::dvec2(1.0, -0.6));
        touching.segments.push_back({rightmost, base});
        touching.segments.push_back({base, base + 1});
        touching.segments.push_back({base + 1, base + 2});
        touching.segments.push_back({base + 2, rightmost});
        addRandomPoints(touching, rng, -1.0, 2.0, 10);
        expectAgreesWithOracle(touching, Cocircular::Never, "touching seed " + std::to_string(seed));
    }
}

TEST(CdtOracle, FailingInputs) {
    for (unsigned seed = 1; seed <= 30; ++seed) {
        std::mt19937 rng(seed);
        CdtInput base;
        addLoop(base, randomStarPolygon(rng, {0, 0}, 0.5, 1.0, 25));
        addRandomPoints(base, rng, -0.3, 0.3, 20);

        CdtInput crossing = base;  // a chord from one loop vertex to beyond the loop
        crossing.points.emplace_back(3.0, 0.1 * seed);
        crossing.segments.push_back({static_cast<std::uint32_t>(seed % 25), static_cast<std::uint32_t>(crossing.points.size() - 1)});
        expectAgreesWithOracle(crossing, Cocircular::Never, "crossing seed " + std::to_string(seed));

        CdtInput duplicate = base;
        duplicate.points.push_back(duplicate.points[seed % duplicate.points.size()]);
        expectAgreesWithOracle(duplicate, Cocircular::Never, "duplicate seed " + std::to_string(seed));

        CdtInput twice = base;
        const auto [a, b] = twice.segments[seed % twice.segments.size()];
        twice.segments.push_back(seed % 2 == 0 ? std::array{a, b} : std::array{b, a});
        expectAgreesWithOracle(twice, Cocircular::Never, "listed twice seed " + std::to_string(seed));
    }
    // A point inside a segment, exactly: dyadic coordinates, the midpoint of a diagonal.
    CdtInput inside;
    addLoop(inside, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    inside.points.emplace_back(1.0, 1.0);
    inside.points.emplace_back(3.0, 3.5);
    inside.segments.push_back({0, 2});  // through (1, 1)
    expectAgreesWithOracle(inside, Cocircular::Maybe, "point inside segment");
    // Collinear overlap of two segments, and a segment ending inside another.
    CdtInput overlap;
    overlap.points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1, 2}, {1, -2}};
    overlap.segments = {{0, 2}, {1, 3}};
    expectAgreesWithOracle(overlap, Cocircular::Maybe, "collinear overlap");
    overlap.segments = {{0, 3}, {4, 5}};
    expectAgreesWithOracle(overlap, Cocircular::Maybe, "through a vertex");
}

}  // namespace
}  // namespace freecut::detail
