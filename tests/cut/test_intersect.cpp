// PCI+LLI against the general Newton line–surface solve, and the exactness
// of every hit: on the surface and on its line.

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "freecut/cut/intersect.h"

namespace freecut {
namespace {

RuledSurface randomSurface(std::mt19937& rng, SurfaceKind kind) {
    std::uniform_real_distribution<double> jitter(-0.6, 0.6);
    std::vector<glm::dvec3> control;
    for (int i = 0; i < 7; ++i) control.emplace_back(-3.0 + i, jitter(rng), 2.0 + 0.3 * jitter(rng));
    BSpline curve = makeUniformBSpline(control, 3);
    return kind == SurfaceKind::Cylinder ? makeCylinder(curve, glm::normalize(glm::dvec3(0.1, 0.2, -1.0)))
                                         : makeCone(curve, glm::dvec3(0.0, 0.0, 6.0));
}

void expectAgreesWithNewton(SurfaceKind kind, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-2.5, 2.5);
    const RuledSurface surface = randomSurface(rng, kind);
    int compared = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const glm::dvec3 p(coord(rng), coord(rng), coord(rng) * 0.4);
        const glm::dvec3 q(coord(rng), coord(rng), coord(rng) * 0.4);
        const std::vector<LineHit> fast = intersectLine(surface, p, q - p);
        const std::vector<LineHit> reference = intersectLineNewton(surface, p, q - p);
        for (const LineHit& hit : fast) {
            // On the surface at its own parameters, and on the line at its own t.
            EXPECT_LE(glm::length(surface.point(hit.u, hit.v) - hit.point), 1e-9 * 5.0);
            EXPECT_LE(glm::length(p + hit.t * (q - p) - hit.point), 1e-12 * 5.0);
        }
        // Newton may miss roots (that is the paper's point); every root it
        // finds must be one PCI+LLI found too, to 1e-9 relative.
        for (const LineHit& ref : reference) {
            const auto match = std::find_if(fast.begin(), fast.end(), [&](const LineHit& h) {
                return std::abs(h.u - ref.u) <= 1e-9 && std::abs(h.t - ref.t) <= 1e-9 * (1.0 + std::abs(ref.t));
            });
            EXPECT_NE(match, fast.end()) << "Newton root u=" << ref.u << " t=" << ref.t << " not found by PCI+LLI";
            if (match != fast.end()) {
                EXPECT_LE(glm::length(match->point - ref.point), 1e-9 * 5.0);
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 100) << "the comparison must actually compare roots";
}

TEST(Intersect, PciLliMatchesNewtonOnRandomEdgesCylinder) { expectAgreesWithNewton(SurfaceKind::Cylinder, 7); }
TEST(Intersect, PciLliMatchesNewtonOnRandomEdgesCone) { expectAgreesWithNewton(SurfaceKind::Cone, 11); }

TEST(Intersect, LineThroughAPlaneHasOneHitAtTheRightPlace) {
    BSpline line = makeUniformBSpline({{-1.0, 0.25, 0.0}, {1.0, 0.25, 0.0}}, 1);
    const RuledSurface plane = makeCylinder(line, {0.0, 0.0, -1.0});  // the plane y = 0.25
    const std::vector<LineHit> hits = intersectLine(plane, {0.1, -1.0, -3.0}, {0.0, 2.0, 0.0});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_DOUBLE_EQ(hits[0].point.y, 0.25);
    EXPECT_NEAR(hits[0].t, 0.625, 1e-15);
    EXPECT_NEAR(hits[0].u, 0.55, 1e-15);
    EXPECT_NEAR(hits[0].v, 3.0, 1e-15);
}

TEST(Intersect, WavyCurveCrossesOneLineSeveralTimes) {
    // A curve oscillating about y = 0 crosses the x axis line at every wave.
    std::vector<glm::dvec3> control;
    for (int i = 0; i <= 12; ++i) control.emplace_back(i - 6.0, (i % 2 == 0 ? 1.0 : -1.0), 0.0);
    const RuledSurface surface = makeCylinder(makeUniformBSpline(control, 3), {0.0, 0.0, 1.0});
    const std::vector<LineHit> hits = intersectLine(surface, {-10.0, 0.0, 0.0}, {20.0, 0.0, 0.0});
    int signChanges = 0;  // counted on a dense sampling of the curve
    constexpr int kSamples = 100000;
    for (int i = 1; i <= kSamples; ++i) {
        const double y0 = evaluate(surface.curve, (i - 1.0) / kSamples).y, y1 = evaluate(surface.curve, double(i) / kSamples).y;
        if ((y0 < 0.0) != (y1 < 0.0)) ++signChanges;
    }
    EXPECT_GE(signChanges, 10);
    EXPECT_EQ(hits.size(), static_cast<std::size_t>(signChanges));
    for (std::size_t i = 1; i < hits.size(); ++i) EXPECT_LT(hits[i - 1].u, hits[i].u);
    for (const LineHit& hit : hits) EXPECT_NEAR(hit.point.y, 0.0, 1e-12);
}

TEST(Intersect, TangentTouchIsNoCrossing) {
    // A parabola-like arc touching y = 1 at its apex: even multiplicity, no crossing.
    const RuledSurface surface =
        makeCylinder(makeUniformBSpline({{-1.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, {1.0, 0.0, 0.0}}, 2), {0.0, 0.0, 1.0});
    EXPECT_TRUE(intersectLine(surface, {-2.0, 1.0, 0.0}, {4.0, 0.0, 0.0}).empty());
    EXPECT_EQ(intersectLine(surface, {-2.0, 0.9, 0.0}, {4.0, 0.0, 0.0}).size(), 2u);
}

TEST(Intersect, LineAlongTheGeneratorsHasNoTransversalCrossing) {
    const RuledSurface surface = makeCylinder(makeUniformBSpline({{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, 1), {0.0, 0.0, 1.0});
    EXPECT_TRUE(intersectLine(surface, {0.0, 0.0, -1.0}, {0.0, 0.0, 2.0}).empty());
    EXPECT_TRUE(intersectLine(surface, {0.0, 0.0, -1.0}, {0.0, 0.0, 0.0}).empty());
}

}  // namespace
}  // namespace freecut
