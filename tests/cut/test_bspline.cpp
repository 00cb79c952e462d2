// B-spline basics: validity, evaluation against closed forms, derivatives
// against finite differences, and the power basis against de Boor.

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "freecut/cut/bspline.h"

namespace freecut {
namespace {

/// Relative agreement of two evaluations of the same point: both are sums of
/// a handful of products of O(1) weights with the control points, so they
/// agree to a few ulps of the control points' magnitude.
constexpr double kEvaluationRelative = 1e-12;

std::vector<glm::dvec3> wigglyPoints(std::size_t count) {
    std::vector<glm::dvec3> points;
    for (std::size_t i = 0; i < count; ++i) {
        const double t = static_cast<double>(i);
        points.emplace_back(t, std::sin(t) * 3.0, 0.5 * t * t - 2.0);
    }
    return points;
}

BSpline cubicWithKnots(std::vector<double> knots) {
    BSpline curve;
    curve.degree = 3;
    curve.knots = std::move(knots);
    curve.control = wigglyPoints(curve.knots.size() - 4);
    return curve;
}

double scaleOf(const BSpline& curve) {
    double scale = 0.0;
    for (const glm::dvec3& p : curve.control) {
        scale = std::max(scale, glm::length(p));
    }
    return scale;
}

glm::dvec3 bernsteinCubic(const std::vector<glm::dvec3>& b, double t) {
    const double s = 1.0 - t;
    return s * s * s * b[0] + 3.0 * s * s * t * b[1] + 3.0 * s * t * t * b[2] + t * t * t * b[3];
}

TEST(BSpline, ValidCurves) {
    EXPECT_TRUE(isValid(cubicWithKnots({0, 0, 0, 0, 1, 1, 1, 1})));
    EXPECT_TRUE(isValid(cubicWithKnots({0, 0, 0, 0, 0.3, 0.3, 0.7, 1, 1, 1, 1})));
    EXPECT_TRUE(isValid(makeUniformBSpline({{0, 0, 0}, {1, 0, 0}}, 1)));
    EXPECT_TRUE(isValid(makeUniformBSpline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 2)));
}

TEST(BSpline, InvalidCurves) {
    BSpline base = cubicWithKnots({0, 0, 0, 0, 0.5, 1, 1, 1, 1});
    ASSERT_TRUE(isValid(base));

    BSpline badDegree = base;
    badDegree.degree = 4;
    EXPECT_FALSE(isValid(badDegree));
    badDegree.degree = 0;
    EXPECT_FALSE(isValid(badDegree));

    BSpline wrongSize = base;
    wrongSize.knots.pop_back();
    EXPECT_FALSE(isValid(wrongSize));

    BSpline unsorted = base;
    unsorted.knots[4] = 1.5;
    EXPECT_FALSE(isValid(unsorted));

    BSpline notClamped = base;
    notClamped.knots[0] = -0.1;
    EXPECT_FALSE(isValid(notClamped));

    BSpline overClamped = base;  // end multiplicity 5: the last control point would not count
    overClamped.knots[4] = 1.0;
    EXPECT_FALSE(isValid(overClamped));

    BSpline nanControl = base;
    nanControl.control[2].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(isValid(nanControl));

    BSpline infKnot = base;
    infKnot.knots.back() = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(isValid(infKnot));

    BSpline tooFew;
    tooFew.degree = 3;
    tooFew.control = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    tooFew.knots = {0, 0, 0, 0, 1, 1, 1};
    EXPECT_FALSE(isValid(tooFew));

    EXPECT_FALSE(isValid(BSpline{}));
}

TEST(BSpline, DomainAndEndpoints) {
    const BSpline curve = cubicWithKnots({2, 2, 2, 2, 2.5, 4, 5, 5, 5, 5});
    ASSERT_TRUE(isValid(curve));
    EXPECT_EQ(domainStart(curve), 2.0);
    EXPECT_EQ(domainEnd(curve), 5.0);
    // Clamped: the ends interpolate the end control points; outside the domain clamps.
    EXPECT_LT(glm::distance(evaluate(curve, 2.0), curve.control.front()), 1e-14);
    EXPECT_LT(glm::distance(evaluate(curve, 5.0), curve.control.back()), 1e-13);
    EXPECT_EQ(evaluate(curve, -10.0), evaluate(curve, 2.0));
    EXPECT_EQ(evaluate(curve, 10.0), evaluate(curve, 5.0));
}

TEST(BSpline, SingleSpanCubicIsBezier) {
    const std::vector<glm::dvec3> control = {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, -1}};
    BSpline curve;
    curve.degree = 3;
    curve.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    curve.control = control;
    for (int i = 0; i <= 100; ++i) {
        const double t = i / 100.0;
        EXPECT_LT(glm::distance(evaluate(curve, t), bernsteinCubic(control, t)), 1e-14) << t;
    }
}

TEST(BSpline, DegreeOneIsThePolyline) {
    const BSpline line = makeUniformBSpline({{0, 0, 0}, {2, 0, 0}, {2, 4, 0}}, 1);
    ASSERT_EQ(line.degree, 1);
    EXPECT_LT(glm::distance(evaluate(line, 0.25), glm::dvec3(1, 0, 0)), 1e-15);
    EXPECT_LT(glm::distance(evaluate(line, 0.5), glm::dvec3(2, 0, 0)), 1e-15);
    EXPECT_LT(glm::distance(evaluate(line, 0.75), glm::dvec3(2, 2, 0)), 1e-15);
    EXPECT_LT(glm::distance(derivative(line, 0.25), glm::dvec3(4, 0, 0)), 1e-14);
    EXPECT_LT(glm::distance(derivative(line, 0.75), glm::dvec3(0, 8, 0)), 1e-14);
}

TEST(BSpline, BasisIsAPartitionOfUnity) {
    const BSpline curve = cubicWithKnots({0, 0, 0, 0, 0.1, 0.1, 0.4, 0.9, 1, 1, 1, 1});
    for (int i = 0; i <= 200; ++i) {
        const double u = i / 200.0;
        const std::size_t span = findKnotSpan(curve.knots, 3, u);
        EXPECT_LE(curve.knots[span], u);
        EXPECT_TRUE(u < curve.knots[span + 1] || (u == 1.0 && curve.knots[span + 1] == 1.0));
        const std::array<double, 4> basis = basisFunctions(curve.knots, 3, span, u);
        double sum = 0.0;
        for (const double b : basis) {
            EXPECT_GE(b, -1e-15);
            sum += b;
        }
        EXPECT_NEAR(sum, 1.0, 1e-14);
    }
}

/// Moves the interior knots of a uniform curve to make them non-uniform.
BSpline withWarpedKnots(BSpline curve) {
    const auto p = static_cast<std::size_t>(curve.degree);
    for (std::size_t i = p + 1; i + p + 1 < curve.knots.size(); ++i) {
        curve.knots[i] = std::pow(curve.knots[i], 1.3);
    }
    return curve;
}

TEST(BSpline, DerivativeMatchesFiniteDifferences) {
    const std::vector<glm::dvec3> control = wigglyPoints(8);
    for (const int degree : {1, 2, 3}) {
        const BSpline curve = withWarpedKnots(makeUniformBSpline(control, degree));
        ASSERT_TRUE(isValid(curve)) << degree;
        constexpr double h = 1e-6;
        for (int i = 1; i < 100; ++i) {
            const double u = i / 100.0 + 0.003;  // off the knots, where a degree-1 derivative jumps
            const glm::dvec3 numeric = (evaluate(curve, u + h) - evaluate(curve, u - h)) / (2.0 * h);
            EXPECT_LT(glm::distance(derivative(curve, u), numeric), 1e-6 * scaleOf(curve))
                << "degree " << degree << " u " << u;
        }
    }
}

TEST(BSpline, UniformConstruction) {
    const std::vector<glm::dvec3> points = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}, {4, 0, 0}, {5, 1, 0}};
    const BSpline cubic = makeUniformBSpline(points, 3);
    ASSERT_TRUE(isValid(cubic));
    EXPECT_EQ(cubic.degree, 3);
    const std::vector<double> expected = {0, 0, 0, 0, 1.0 / 3.0, 2.0 / 3.0, 1, 1, 1, 1};
    ASSERT_EQ(cubic.knots.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_DOUBLE_EQ(cubic.knots[i], expected[i]);
    }
    // Fewer points than degree+1 lower the degree; one point is no curve.
    EXPECT_EQ(makeUniformBSpline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 3).degree, 2);
    EXPECT_EQ(makeUniformBSpline({{0, 0, 0}, {1, 0, 0}}, 3).degree, 1);
    EXPECT_FALSE(isValid(makeUniformBSpline({{0, 0, 0}}, 3)));
    EXPECT_FALSE(isValid(makeUniformBSpline({}, 3)));
}

void expectPowerBasisMatches(const BSpline& curve, std::size_t expectedSpans) {
    const std::vector<PolynomialSpan> spans = toPowerBasis(curve);
    ASSERT_EQ(spans.size(), expectedSpans);
    EXPECT_EQ(spans.front().u0, domainStart(curve));
    EXPECT_EQ(spans.back().u1, domainEnd(curve));
    const double tolerance = kEvaluationRelative * scaleOf(curve);
    for (std::size_t i = 0; i < spans.size(); ++i) {
        const PolynomialSpan& span = spans[i];
        ASSERT_LT(span.u0, span.u1);
        if (i > 0) {
            EXPECT_EQ(span.u0, spans[i - 1].u1);
        }
        for (std::size_t k = static_cast<std::size_t>(curve.degree) + 1; k < 4; ++k) {
            EXPECT_EQ(span.coefficients[k], glm::dvec3(0.0));
        }
        for (int j = 0; j <= 256; ++j) {
            const double s = j / 256.0;
            const double u = span.u0 + s * (span.u1 - span.u0);
            EXPECT_LT(glm::distance(evaluateSpan(span, s), evaluate(curve, u)), tolerance)
                << "span " << i << " s " << s;
        }
    }
}

TEST(BSpline, PowerBasisMatchesDeBoor) {
    expectPowerBasisMatches(cubicWithKnots({0, 0, 0, 0, 1, 1, 1, 1}), 1);
    expectPowerBasisMatches(cubicWithKnots({0, 0, 0, 0, 0.1, 0.35, 0.5, 0.9, 1, 1, 1, 1}), 5);
    // Repeated interior knots: empty spans are skipped, the curve keeps its kinks.
    expectPowerBasisMatches(cubicWithKnots({0, 0, 0, 0, 0.3, 0.3, 0.6, 0.6, 0.6, 1, 1, 1, 1}), 3);
    expectPowerBasisMatches(cubicWithKnots({-3, -3, -3, -3, 7, 20, 20, 20, 20}), 2);
    const std::vector<glm::dvec3> zigzag = {{0, 0, 0}, {1, 3, 1}, {2, -1, 0}, {4, 2, 2}, {5, 0, -1}};
    expectPowerBasisMatches(makeUniformBSpline(zigzag, 1), 4);
    expectPowerBasisMatches(makeUniformBSpline(zigzag, 2), 3);
}

TEST(BSpline, PowerBasisOfRandomCurves) {
    std::mt19937 random(1432);
    std::uniform_real_distribution<double> coordinate(-1000.0, 1000.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<glm::dvec3> control(4 + static_cast<std::size_t>(trial % 12));
        for (glm::dvec3& p : control) {
            p = {coordinate(random), coordinate(random), coordinate(random)};
        }
        BSpline curve = makeUniformBSpline(control, 1 + trial % 3);
        std::vector<double> interior;
        for (std::size_t i = curve.degree + 1; i + curve.degree + 1 < curve.knots.size(); ++i) {
            interior.push_back(unit(random));
        }
        std::sort(interior.begin(), interior.end());
        std::copy(interior.begin(), interior.end(), curve.knots.begin() + curve.degree + 1);
        ASSERT_TRUE(isValid(curve));
        expectPowerBasisMatches(curve, curve.control.size() - static_cast<std::size_t>(curve.degree));
    }
}

TEST(BSpline, PowerBasisOfInvalidCurveIsEmpty) { EXPECT_TRUE(toPowerBasis(BSpline{}).empty()); }

}  // namespace
}  // namespace freecut
