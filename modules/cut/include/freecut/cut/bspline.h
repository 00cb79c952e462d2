#pragma once
// Clamped B-spline curves in 3D (degree 1..3) and their piecewise power basis,
// which the intersection stage uses to solve one polynomial per span.

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace freecut {

/// A clamped B-spline. Parameter domain [knots[degree], knots[knots.size()-degree-1]];
/// curves made by freecut always use the domain [0, 1].
struct BSpline {
    int degree = 3;                      ///< 1 (polyline/line) to 3 (cubic)
    std::vector<double> knots;           ///< non-decreasing, size = control.size() + degree + 1
    std::vector<glm::dvec3> control;     ///< control points
};

/// One non-empty knot span written as a polynomial in the local parameter
/// s = (u - u0) / (u1 - u0) in [0, 1]: C(u) = sum_k coefficients[k] * s^k
/// (coefficients beyond the degree are zero).
struct PolynomialSpan {
    double u0 = 0.0;
    double u1 = 1.0;
    std::array<glm::dvec3, 4> coefficients{};
};

/// True when degree is 1..3, there are at least degree+1 control points, the
/// knot vector is clamped, non-decreasing, of the right size, and all values are finite.
[[nodiscard]] bool isValid(const BSpline& curve);
[[nodiscard]] double domainStart(const BSpline& curve);
[[nodiscard]] double domainEnd(const BSpline& curve);

/// Point and first derivative at u (clamped to the domain). Precondition: isValid(curve).
[[nodiscard]] glm::dvec3 evaluate(const BSpline& curve, double u);
[[nodiscard]] glm::dvec3 derivative(const BSpline& curve, double u);

/// Builds a clamped B-spline of the given degree from control points with
/// uniform interior knots on [0, 1] (editing control points directly, as in
/// the demo's "edit before cut"). Fewer than degree+1 points lower the degree;
/// fewer than 2 points give an invalid (empty) curve.
[[nodiscard]] BSpline makeUniformBSpline(const std::vector<glm::dvec3>& controlPoints, int degree = 3);

/// Index i of the knot span with knots[i] <= u < knots[i+1] on a clamped knot
/// vector of the given degree (the last non-empty span at the domain's end;
/// u is clamped to the domain). Precondition: knots as isValid requires.
[[nodiscard]] std::size_t findKnotSpan(const std::vector<double>& knots, int degree, double u);

/// The degree+1 basis functions N_{span-degree..span} that are non-zero at u in
/// that span (Cox-de Boor); entries beyond the degree are zero. They sum to 1.
[[nodiscard]] std::array<double, 4> basisFunctions(const std::vector<double>& knots, int degree,
                                                   std::size_t span, double u);

/// The power basis of every non-empty span, in increasing u. Empty for an invalid curve.
[[nodiscard]] std::vector<PolynomialSpan> toPowerBasis(const BSpline& curve);

/// Evaluates a span at its local parameter s in [0, 1].
[[nodiscard]] inline glm::dvec3 evaluateSpan(const PolynomialSpan& span, double s) {
    return span.coefficients[0] +
           s * (span.coefficients[1] + s * (span.coefficients[2] + s * span.coefficients[3]));
}

/// The largest |C''| over a span, per unit u squared: C'' is linear in the
/// span's parameter, so its largest length is at one of the ends.
/// Precondition: span.u1 > span.u0.
[[nodiscard]] double maxSecondDerivative(const PolynomialSpan& span);

}  // namespace freecut
