// Stroke fitting: approximation within tolerance (checked by an independent
// point-to-curve distance), exact interpolation, knot growth, caps and special
// inputs. The fit's time is the bench's "ruled surface" column (tools/slicebench),
// not a test's: tests assert no times.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "curve_support.h"
#include "random_strokes.h"

#include "freecut/cut/ruled_surface.h"
#include "freecut/cut/stroke_fit.h"

namespace freecut {
namespace {

using Points = std::vector<glm::dvec3>;

/// Slack on "within tolerance" for the independent distance check: the
/// fitter's own foot-point search and this one agree to rounding.
constexpr double kDistanceSlack = 1e-9;

/// Distance from p to the curve: dense sampling, then golden-section search
/// around the nearest sample. Independent of the fitter's projection.
double distanceToCurve(const BSpline& curve, const glm::dvec3& p) {
    constexpr int kSamples = 4000;
    const double a = domainStart(curve);
    const double b = domainEnd(curve);
    const double step = (b - a) / kSamples;
    int best = 0;
    double bestDistance = glm::distance(evaluate(curve, a), p);
    for (int i = 1; i <= kSamples; ++i) {
        const double d = glm::distance(evaluate(curve, a + i * step), p);
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    double lo = std::max(a, a + (best - 1) * step);
    double hi = std::min(b, a + (best + 1) * step);
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int iteration = 0; iteration < 60; ++iteration) {
        const double m1 = hi - ratio * (hi - lo);
        const double m2 = lo + ratio * (hi - lo);
        if (glm::distance(evaluate(curve, m1), p) < glm::distance(evaluate(curve, m2), p)) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    return std::min(bestDistance, glm::distance(evaluate(curve, 0.5 * (lo + hi)), p));
}

double distanceToPolyline(const Points& polyline, const glm::dvec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < polyline.size(); ++i) {
        const glm::dvec3 d = polyline[i] - polyline[i - 1];
        const double t = std::clamp(glm::dot(p - polyline[i - 1], d) / glm::dot(d, d), 0.0, 1.0);
        best = std::min(best, glm::distance(polyline[i - 1] + t * d, p));
    }
    return best;
}

/// A screen-like stroke: three periods of a sine across 1000 px, with seeded
/// uniform noise of +-noise px on y.
Points noisySine(std::size_t count, double noise, unsigned seed = 1432) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-noise, noise);
    Points points;
    for (std::size_t i = 0; i < count; ++i) {
        const double x = 100.0 + 1000.0 * static_cast<double>(i) / static_cast<double>(count - 1);
        const double y = 360.0 + 120.0 * std::sin(2.0 * std::numbers::pi * 3.0 * (x - 100.0) / 1000.0);
        points.emplace_back(x, y + jitter(random), 0.0);
    }
    return points;
}

using test::chordLengthParameters;

void expectWithinTolerance(const CurveFitResult& fit, double tolerance) {
    ASSERT_TRUE(isValid(fit.curve));
    EXPECT_LE(fit.maxError, tolerance);
    double worst = 0.0;
    for (const glm::dvec3& sample : fit.samples) {
        worst = std::max(worst, distanceToCurve(fit.curve, sample));
    }
    EXPECT_LE(worst, tolerance + kDistanceSlack);
}

TEST(StrokeFit, NoisySineWithinOnePixel) {
    const Points stroke = noisySine(200, 0.5);
    const CurveFitResult fit = fitCubicBSpline(stroke, 1.0, false);
    EXPECT_EQ(fit.curve.degree, 3);
    expectWithinTolerance(fit, 1.0);
    // Ends interpolated exactly; samples lie on the stroke and cover it.
    EXPECT_EQ(fit.curve.control.front(), stroke.front());
    EXPECT_EQ(fit.curve.control.back(), stroke.back());
    EXPECT_EQ(fit.samples.front(), stroke.front());
    EXPECT_EQ(fit.samples.back(), stroke.back());
    // About one sample per tolerance of length, up to the sample cap of ~1024.
    EXPECT_GE(fit.samples.size(), std::min<std::size_t>(static_cast<std::size_t>(polylineLength(stroke)), 1000));
    for (const glm::dvec3& sample : fit.samples) {
        EXPECT_LT(distanceToPolyline(stroke, sample), 1e-9);
    }
    // Between samples the curve stays close to the stroke too.
    for (const glm::dvec3& p : stroke) {
        EXPECT_LE(distanceToCurve(fit.curve, p), 1.5);
    }
    // Far fewer control points than input points: the fit smooths the noise.
    EXPECT_LT(fit.curve.control.size(), stroke.size() / 3);
}

TEST(StrokeFit, SeveralSeedsAndTolerances) {
    for (const unsigned seed : {1u, 2u, 3u}) {
        for (const double tolerance : {0.5, 2.0, 10.0}) {
            SCOPED_TRACE(testing::Message() << "seed " << seed << " tolerance " << tolerance);
            expectWithinTolerance(fitCubicBSpline(noisySine(150, 0.5, seed), tolerance, false), tolerance);
        }
    }
}

TEST(StrokeFit, KnotCountGrowsAsToleranceShrinks) {
    const Points stroke = noisySine(300, 0.0);
    std::size_t previous = 0;
    std::vector<std::size_t> counts;
    for (const double tolerance : {16.0, 4.0, 1.0, 0.25, 0.0625}) {
        const CurveFitResult fit = fitCubicBSpline(stroke, tolerance, false);
        expectWithinTolerance(fit, tolerance);
        EXPECT_GE(fit.curve.control.size(), previous) << tolerance;
        previous = fit.curve.control.size();
        counts.push_back(previous);
    }
    EXPECT_GT(counts.back(), counts.front() + 4);
}

TEST(StrokeFit, ControlPointCapStopsTheFit) {
    const Points stroke = noisySine(200, 0.5);
    FitOptions options;
    options.maxControlPoints = 8;
    const CurveFitResult fit = fitCubicBSpline(stroke, 0.01, false, options);
    ASSERT_TRUE(isValid(fit.curve));
    EXPECT_LE(fit.curve.control.size(), 8u);
    EXPECT_GT(fit.maxError, 0.01);  // reported honestly, not clamped
}

TEST(StrokeFit, ZeroToleranceTerminates) {
    const CurveFitResult fit = fitCubicBSpline(noisySine(200, 0.5), 0.0, false);
    ASSERT_TRUE(isValid(fit.curve));
    EXPECT_LE(fit.curve.control.size(), static_cast<std::size_t>(FitOptions{}.maxControlPoints));
}

TEST(StrokeFit, StraightStrokeIsOneSpan) {
    Points stroke;
    for (int i = 0; i <= 50; ++i) {
        stroke.emplace_back(10.0 + 7.0 * i, 20.0 + 3.0 * i, 0.0);
    }
    const CurveFitResult fit = fitCubicBSpline(stroke, 1.0, false);
    EXPECT_EQ(fit.curve.degree, 3);
    EXPECT_EQ(fit.curve.control.size(), 4u);
    EXPECT_LT(fit.maxError, 1e-9);
}

TEST(StrokeFit, SharpCornerAndUnevenSpacing) {
    // A V with most points bunched on one arm: resampling by arc length
    // weights both arms alike.
    Points stroke;
    for (int i = 0; i <= 100; ++i) {
        stroke.emplace_back(100.0 + 2.0 * i, 100.0 + 3.0 * i, 0.0);
    }
    stroke.emplace_back(400.0, 100.0, 0.0);
    stroke.emplace_back(500.0, 50.0, 0.0);
    const CurveFitResult fit = fitCubicBSpline(stroke, 1.0, false);
    expectWithinTolerance(fit, 1.0);
    const double spacing = glm::distance(fit.samples[0], fit.samples[1]);
    std::size_t onShortArms = 0;
    for (const glm::dvec3& s : fit.samples) {
        onShortArms += s.x > 300.0 ? 1 : 0;
    }
    const double shortArmsLength = glm::distance(stroke[100], stroke[101]) + glm::distance(stroke[101], stroke[102]);
    EXPECT_NEAR(static_cast<double>(onShortArms), shortArmsLength / spacing, 2.0);
}

TEST(StrokeFit, ClosedLoopStroke) {
    Points circle;
    for (int i = 0; i <= 80; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 80.0;
        circle.emplace_back(640.0 + 200.0 * std::cos(a), 360.0 + 200.0 * std::sin(a), 0.0);
    }
    circle.back() = circle.front();
    const CurveFitResult fit = fitCubicBSpline(circle, 0.5, false);
    expectWithinTolerance(fit, 0.5);
    EXPECT_EQ(evaluate(fit.curve, 0.0), evaluate(fit.curve, 1.0));
}

TEST(StrokeFit, InterpolationIsExactAtThePoints) {
    for (const std::size_t count : {4u, 5u, 17u, 200u}) {
        const Points stroke = noisySine(count, 3.0, static_cast<unsigned>(count));
        const CurveFitResult fit = fitCubicBSpline(stroke, 1.0, true);
        ASSERT_TRUE(isValid(fit.curve)) << count;
        EXPECT_EQ(fit.curve.degree, 3);
        EXPECT_EQ(fit.curve.control.size(), count);
        EXPECT_LT(fit.maxError, 1e-9);
        const std::vector<double> t = chordLengthParameters(stroke);
        for (std::size_t i = 0; i < count; ++i) {
            EXPECT_LT(glm::distance(evaluate(fit.curve, t[i]), stroke[i]), 1e-9) << count << " point " << i;
        }
    }
}

TEST(StrokeFit, InterpolationWithUnevenSpacingIn3D) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> step(0.001, 2.0);
    Points points{{0.0, 0.0, 0.0}};
    for (int i = 0; i < 60; ++i) {
        const double s = step(random);
        points.push_back(points.back() + glm::dvec3(s, std::sin(i * 0.7) * s, std::cos(i * 0.3) * s));
    }
    const CurveFitResult fit = fitCubicBSpline(points, 1e-3, true);
    const std::vector<double> t = chordLengthParameters(points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_LT(glm::distance(evaluate(fit.curve, t[i]), points[i]), 1e-9) << i;
    }
}

TEST(StrokeFit, ThreePointInterpolationIsQuadratic) {
    const Points points = {{0, 0, 0}, {1, 2, 0}, {3, 1, 0}};
    const CurveFitResult fit = fitCubicBSpline(points, 1.0, true);
    EXPECT_EQ(fit.curve.degree, 2);
    ASSERT_TRUE(isValid(fit.curve));
    for (const glm::dvec3& p : points) {
        EXPECT_LT(distanceToCurve(fit.curve, p), 1e-9);
    }
}

TEST(StrokeFit, TwoPointsGiveALine) {
    for (const bool interpolate : {false, true}) {
        const CurveFitResult fit = fitCubicBSpline({{1, 2, 0}, {5, -1, 0}}, 1.0, interpolate);
        EXPECT_EQ(fit.curve.degree, 1);
        EXPECT_EQ(fit.curve.control, (Points{{1, 2, 0}, {5, -1, 0}}));
        EXPECT_EQ(fit.maxError, 0.0);
    }
}

TEST(StrokeFit, CoincidentPointsAreMerged) {
    // A mouse that stops emits the same position repeatedly.
    const CurveFitResult line = fitCubicBSpline({{0, 0, 0}, {0, 0, 0}, {4, 0, 0}, {4, 0, 0}}, 1.0, true);
    EXPECT_EQ(line.curve.degree, 1);
    EXPECT_EQ(line.curve.control, (Points{{0, 0, 0}, {4, 0, 0}}));

    Points stroke = noisySine(40, 0.5);
    Points repeated;
    for (const glm::dvec3& p : stroke) {
        repeated.insert(repeated.end(), 3, p);
    }
    const CurveFitResult interpolated = fitCubicBSpline(repeated, 1.0, true);
    ASSERT_TRUE(isValid(interpolated.curve));
    EXPECT_EQ(interpolated.curve.control.size(), stroke.size());
    EXPECT_LT(interpolated.maxError, 1e-9);
    expectWithinTolerance(fitCubicBSpline(repeated, 1.0, false), 1.0);
}

TEST(StrokeFit, LineModeAndDegenerateStrokesThroughBuildRuledSurface) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.curve = {{0, 0, 0}, {1, 5, 0}, {2, -3, 0}, {3, 0, 1}};
    stroke.world.mode = StrokeMode::Line;
    const StrokeSurfaceResult line = buildRuledSurface(stroke);
    ASSERT_EQ(line.status, StrokeStatus::Ok);
    EXPECT_EQ(line.surface.curve.degree, 1);
    EXPECT_EQ(line.surface.curve.control, (Points{{0, 0, 0}, {3, 0, 1}}));

    stroke.world.curve = {{1, 1, 1}};
    EXPECT_EQ(buildRuledSurface(stroke).status, StrokeStatus::TooFewPoints);
    stroke.world.curve = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
    EXPECT_EQ(buildRuledSurface(stroke).status, StrokeStatus::DegenerateStroke);
    // Line mode uses only the ends: a closed loop has no line.
    stroke.world.curve = {{1, 1, 1}, {2, 1, 1}, {1, 1, 1}};
    EXPECT_EQ(buildRuledSurface(stroke).status, StrokeStatus::DegenerateStroke);
    stroke.world.mode = StrokeMode::Freeform;
    EXPECT_EQ(buildRuledSurface(stroke).status, StrokeStatus::Ok);
}

/// Proper crossings of the curve with itself (x, y only), found
/// independently of the fitter: uniform parameter steps, chunks of segments
/// pruned by their boxes, every segment pair of overlapping chunks tested.
int selfCrossings(const BSpline& curve) {
    constexpr int kSegments = 16000;
    constexpr int kChunk = 50;
    std::vector<glm::dvec2> p;
    for (int i = 0; i <= kSegments; ++i) p.emplace_back(evaluate(curve, static_cast<double>(i) / kSegments));
    const auto side = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    std::vector<std::pair<glm::dvec2, glm::dvec2>> boxes;
    for (int c = 0; c < kSegments; c += kChunk) {
        glm::dvec2 lo = p[c], hi = p[c];
        for (int i = c; i <= c + kChunk; ++i) lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]);
        boxes.emplace_back(lo, hi);
    }
    int crossings = 0;
    for (std::size_t a = 0; a < boxes.size(); ++a) {
        for (std::size_t b = a; b < boxes.size(); ++b) {
            if (glm::any(glm::lessThan(boxes[a].second, boxes[b].first)) ||
                glm::any(glm::lessThan(boxes[b].second, boxes[a].first))) {
                continue;
            }
            for (int i = static_cast<int>(a) * kChunk; i < static_cast<int>(a + 1) * kChunk; ++i) {
                for (int j = std::max(static_cast<int>(b) * kChunk, i + 2); j < static_cast<int>(b + 1) * kChunk; ++j) {
                    const double d1 = side(p[i], p[i + 1], p[j]), d2 = side(p[i], p[i + 1], p[j + 1]);
                    const double d3 = side(p[j], p[j + 1], p[i]), d4 = side(p[j], p[j + 1], p[i + 1]);
                    crossings += d1 * d2 < 0.0 && d3 * d4 < 0.0 ? 1 : 0;
                }
            }
        }
    }
    return crossings;
}

// Soak strokes (tools/soak; the screen points of a seed do not depend on
// the mesh) of 32 points with sharp corners that do not cross themselves:
// zigzags (7007542, 9091002) and wide waves, whose 32 points turn sharply
// at the crests. The least-squares cubic fitted to them made a small loop
// within the tolerance just after a corner (7250107: at u 0.363-0.373 after
// a 111-degree corner; 7007542: a loop 0.03 px across where the curve
// nearly stops), or stopped above the tolerance, a span at a corner too
// short to split (7000499: 1.28 px, 7001731: 1.49 px). The fit now keeps
// such a corner as a corner (a knot of multiplicity 3) and fits the
// stretches on both sides alone: within the tolerance, and no crossing.
TEST(StrokeFit, SharpZigzagCornersMakeNoLoopsThePointsDoNot) {
    BoundingBox box;
    box.expand(glm::dvec3(-1.0));
    box.expand(glm::dvec3(1.0));
    for (const std::uint64_t seed : {7000111u, 7000499u, 7001731u, 7007542u, 7250107u, 9091002u}) {
        SCOPED_TRACE(testing::Message() << "soak seed " << seed);
        const Stroke stroke = test::seededStroke(box, seed);
        ASSERT_EQ(stroke.kind, Stroke::Kind::Screen);
        Points points;
        for (const glm::dvec2& p : stroke.screen.points) points.emplace_back(p.x, p.y, 0.0);
        BSpline polyline;  // the points themselves, as a degree-1 curve
        polyline.degree = 1;
        polyline.control = points;
        polyline.knots = chordLengthParameters(points);
        polyline.knots.insert(polyline.knots.begin(), 0.0);
        polyline.knots.push_back(1.0);
        ASSERT_EQ(selfCrossings(polyline), 0) << "the points cross themselves";

        const CurveFitResult fit = fitCubicBSpline(points, 1.0, false);
        expectWithinTolerance(fit, 1.0);
        EXPECT_EQ(selfCrossings(fit.curve), 0);
        std::size_t corners = 0;
        for (std::size_t k = 4; k + 2 < fit.curve.knots.size() - 4; ++k) {
            corners += fit.curve.knots[k] == fit.curve.knots[k + 1] && fit.curve.knots[k] == fit.curve.knots[k + 2] ? 1 : 0;
        }
        EXPECT_GE(corners, 1u) << "a corner is kept";
        EXPECT_EQ(fit.curve.control.front(), points.front());
        EXPECT_EQ(fit.curve.control.back(), points.back());
    }
}

// The same points swept along another direction: what crosses is decided
// seen along the sweep (a world stroke's direction), so a world curve in the
// plane z = 0 swept along z is fitted exactly as the screen stroke.
TEST(StrokeFit, CrossingsAreSeenAlongTheSweepDirection) {
    BoundingBox box;
    box.expand(glm::dvec3(-1.0));
    box.expand(glm::dvec3(1.0));
    Points points;
    for (const glm::dvec2& p : test::seededStroke(box, 7250107u).screen.points) points.emplace_back(p.x, p.y, 0.0);
    FitOptions flipped;
    flipped.sweepDirection = glm::dvec3(0.0, 0.0, -2.0);
    const CurveFitResult screen = fitCubicBSpline(points, 1.0, false);
    const CurveFitResult swept = fitCubicBSpline(points, 1.0, false, flipped);
    EXPECT_EQ(screen.curve.knots, swept.curve.knots);
    EXPECT_EQ(screen.curve.control, swept.curve.control);
}

}  // namespace
}  // namespace freecut
