// Clamped B-splines: evaluation by de Boor's algorithm, derivatives through
// the derivative curve's local control points, and exact conversion of each
// span to the power basis by blossoming (Bezier extraction).

#include "freecut/cut/bspline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"

namespace freecut {
namespace {

constexpr int kMaxDegree = 3;

/// Local control points of one span: at most degree+1 of them.
using LocalPoints = std::array<glm::dvec3, kMaxDegree + 1>;

/// evaluate/derivative run in inner loops: their precondition check is the
/// O(1) shape of the curve; the O(n) knot and finiteness checks are isValid's.
[[maybe_unused]] bool hasValidShape(const BSpline& curve) {
    return curve.degree >= 1 && curve.degree <= kMaxDegree &&
           curve.control.size() >= static_cast<std::size_t>(curve.degree) + 1 &&
           curve.knots.size() == curve.control.size() + static_cast<std::size_t>(curve.degree) + 1;
}

bool isFinite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::size_t lastControlIndex(const BSpline& curve) { return curve.control.size() - 1; }

/// de Boor's triangle on a span's local points, with its own parameter at
/// every level. Equal parameters evaluate the curve; distinct ones evaluate
/// its blossom (polar form), which is what Bezier extraction needs.
/// `knots` is indexed like the curve's knot vector for this span.
glm::dvec3 deBoorBlossom(const double* knots, std::size_t span, int degree, LocalPoints points,
                         const std::array<double, kMaxDegree>& arguments) {
    const auto p = static_cast<std::size_t>(degree);
    for (std::size_t level = 1; level <= p; ++level) {
        const double t = arguments[level - 1];
        for (std::size_t j = p; j >= level; --j) {
            const double left = knots[span + j - p];
            const double right = knots[span + j + 1 - level];
            const double alpha = (t - left) / (right - left);
            points[j] = (1.0 - alpha) * points[j - 1] + alpha * points[j];
        }
    }
    return points[p];
}

LocalPoints localControlPoints(const BSpline& curve, std::size_t span) {
    LocalPoints points{};
    const auto p = static_cast<std::size_t>(curve.degree);
    for (std::size_t j = 0; j <= p; ++j) {
        points[j] = curve.control[span - p + j];
    }
    return points;
}

std::array<double, kMaxDegree> repeated(double u) { return {u, u, u}; }

double clampToDomain(const BSpline& curve, double u) {
    return std::clamp(u, domainStart(curve), domainEnd(curve));
}

bool knotsClampedAndOrdered(const BSpline& curve) {
    const auto p = static_cast<std::size_t>(curve.degree);
    const std::vector<double>& k = curve.knots;
    if (!std::all_of(k.begin(), k.end(), [](double x) { return std::isfinite(x); })) {
        return false;
    }
    if (!std::is_sorted(k.begin(), k.end())) {
        return false;
    }
    const std::size_t last = k.size() - 1;
    for (std::size_t j = 1; j <= p; ++j) {
        if (k[j] != k[0] || k[last - j] != k[last]) {
            return false;
        }
    }
    // Exactly degree+1 equal end knots: a higher multiplicity would make the
    // first or last control point irrelevant and the domain's end spans empty.
    return k[p + 1] > k[p] && k[last - p - 1] < k[last - p];
}

/// Binomial coefficients for degrees up to 3.
constexpr double binomial(int n, int k) {
    constexpr double table[kMaxDegree + 1][kMaxDegree + 1] = {
        {1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
    return table[n][k];
}

/// Bezier control points b_0..b_p -> power coefficients a_k of sum a_k s^k:
/// a_k = C(p,k) * sum_i (-1)^(k-i) C(k,i) b_i (the k-th forward difference).
std::array<glm::dvec3, 4> bezierToPower(const LocalPoints& bezier, int degree) {
    std::array<glm::dvec3, 4> coefficients{};
    for (int k = 0; k <= degree; ++k) {
        glm::dvec3 difference(0.0);
        for (int i = 0; i <= k; ++i) {
            const double sign = ((k - i) % 2 == 0) ? 1.0 : -1.0;
            difference += sign * binomial(k, i) * bezier[static_cast<std::size_t>(i)];
        }
        coefficients[static_cast<std::size_t>(k)] = binomial(degree, k) * difference;
    }
    return coefficients;
}

/// Bezier points of span [u0, u1]: b_k = blossom(u0 x (p-k), u1 x k).
LocalPoints bezierPointsOfSpan(const BSpline& curve, std::size_t span) {
    const double u0 = curve.knots[span];
    const double u1 = curve.knots[span + 1];
    const LocalPoints local = localControlPoints(curve, span);
    LocalPoints bezier{};
    for (int k = 0; k <= curve.degree; ++k) {
        std::array<double, kMaxDegree> arguments{};
        for (int level = 0; level < curve.degree; ++level) {
            arguments[static_cast<std::size_t>(level)] = level < curve.degree - k ? u0 : u1;
        }
        bezier[static_cast<std::size_t>(k)] =
            deBoorBlossom(curve.knots.data(), span, curve.degree, local, arguments);
    }
    return bezier;
}

/// Piegl & Tiller, The NURBS Book, algorithm A2.2: builds the triangle of
/// non-zero basis functions degree by degree without division by zero.
template <std::size_t Degree>
std::array<double, 4> basisOfDegree(const double* knots, std::size_t span, double u) {
    std::array<double, 4> basis{1.0, 0.0, 0.0, 0.0};
    std::array<double, Degree + 1> left{};
    std::array<double, Degree + 1> right{};
    for (std::size_t j = 1; j <= Degree; ++j) {
        left[j] = u - knots[span + 1 - j];
        right[j] = knots[span + j] - u;
        double saved = 0.0;
        for (std::size_t r = 0; r < j; ++r) {
            const double temp = basis[r] / (right[r + 1] + left[j - r]);
            basis[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        basis[j] = saved;
    }
    return basis;
}

}  // namespace

std::size_t findKnotSpan(const std::vector<double>& knots, int degree, double u) {
    const auto p = static_cast<std::size_t>(degree);
    FREECUT_ASSERT(degree >= 1 && knots.size() >= 2 * p + 2, "knot vector too short for its degree");
    // Spans p .. last are the domain's; isValid guarantees the end knots have
    // multiplicity exactly degree+1, so both end spans are non-empty.
    const std::size_t last = knots.size() - p - 2;
    u = std::clamp(u, knots[p], knots[last + 1]);
    const auto first = knots.begin() + static_cast<std::ptrdiff_t>(p);
    const auto end = knots.begin() + static_cast<std::ptrdiff_t>(last + 1);
    return static_cast<std::size_t>(std::upper_bound(first, end, u) - knots.begin()) - 1;
}

std::array<double, 4> basisFunctions(const std::vector<double>& knots, int degree, std::size_t span,
                                     double u) {
    // The fitter calls this for every sample in every pass: a compile-time
    // degree lets the compiler unroll the triangle.
    switch (degree) {
        case 1: return basisOfDegree<1>(knots.data(), span, u);
        case 2: return basisOfDegree<2>(knots.data(), span, u);
        default: break;
    }
    FREECUT_ASSERT(degree == kMaxDegree, "degree must be 1..3");
    return basisOfDegree<kMaxDegree>(knots.data(), span, u);
}

bool isValid(const BSpline& curve) {
    if (curve.degree < 1 || curve.degree > kMaxDegree) {
        return false;
    }
    const auto p = static_cast<std::size_t>(curve.degree);
    if (curve.control.size() < p + 1 || curve.knots.size() != curve.control.size() + p + 1) {
        return false;
    }
    if (!std::all_of(curve.control.begin(), curve.control.end(), isFinite)) {
        return false;
    }
    return knotsClampedAndOrdered(curve);
}

double domainStart(const BSpline& curve) {
    FREECUT_ASSERT(curve.knots.size() > static_cast<std::size_t>(curve.degree), "curve without knots");
    return curve.knots[static_cast<std::size_t>(curve.degree)];
}

double domainEnd(const BSpline& curve) {
    FREECUT_ASSERT(curve.knots.size() > static_cast<std::size_t>(curve.degree), "curve without knots");
    return curve.knots[curve.knots.size() - 1 - static_cast<std::size_t>(curve.degree)];
}

glm::dvec3 evaluate(const BSpline& curve, double u) {
    FREECUT_ASSERT(hasValidShape(curve), "evaluate needs a valid curve");
    u = clampToDomain(curve, u);
    const std::size_t span = findKnotSpan(curve.knots, curve.degree, u);
    return deBoorBlossom(curve.knots.data(), span, curve.degree, localControlPoints(curve, span),
                         repeated(u));
}

glm::dvec3 derivative(const BSpline& curve, double u) {
    FREECUT_ASSERT(hasValidShape(curve), "derivative needs a valid curve");
    u = clampToDomain(curve, u);
    const std::size_t span = findKnotSpan(curve.knots, curve.degree, u);
    const int p = curve.degree;
    const auto pu = static_cast<std::size_t>(p);
    // The derivative is a B-spline of degree p-1 on the knots without their
    // first and last entry, with control points Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}).
    // Its span index for u is span-1 in that shortened knot vector.
    LocalPoints q{};
    for (std::size_t j = 0; j < pu; ++j) {
        const std::size_t i = span - pu + j;
        const double width = curve.knots[i + pu + 1] - curve.knots[i + 1];
        q[j] = static_cast<double>(p) * (curve.control[i + 1] - curve.control[i]) / width;
    }
    return deBoorBlossom(curve.knots.data() + 1, span - 1, p - 1, q, repeated(u));
}

BSpline makeUniformBSpline(const std::vector<glm::dvec3>& controlPoints, int degree) {
    FREECUT_ASSERT(degree >= 1 && degree <= kMaxDegree, "degree must be 1..3");
    if (controlPoints.size() < 2) {
        return {};
    }
    BSpline curve;
    curve.degree = std::min(degree, static_cast<int>(controlPoints.size()) - 1);
    curve.control = controlPoints;
    const auto p = static_cast<std::size_t>(curve.degree);
    const std::size_t spans = controlPoints.size() - p;
    curve.knots.assign(p + 1, 0.0);
    for (std::size_t i = 1; i < spans; ++i) {
        curve.knots.push_back(static_cast<double>(i) / static_cast<double>(spans));
    }
    curve.knots.insert(curve.knots.end(), p + 1, 1.0);
    return curve;
}

std::vector<PolynomialSpan> toPowerBasis(const BSpline& curve) {
    std::vector<PolynomialSpan> spans;
    if (!isValid(curve)) {
        return spans;
    }
    const auto p = static_cast<std::size_t>(curve.degree);
    for (std::size_t span = p; span <= lastControlIndex(curve); ++span) {
        const double u0 = curve.knots[span];
        const double u1 = curve.knots[span + 1];
        if (!(u1 > u0)) {
            continue;  // repeated interior knot: no parameter range
        }
        PolynomialSpan polynomial;
        polynomial.u0 = u0;
        polynomial.u1 = u1;
        polynomial.coefficients = bezierToPower(bezierPointsOfSpan(curve, span), curve.degree);
        spans.push_back(polynomial);
    }
    return spans;
}

double maxSecondDerivative(const PolynomialSpan& span) {
    const auto& a = span.coefficients;
    const double width = span.u1 - span.u0;
    return std::max(glm::length(2.0 * a[2]), glm::length(2.0 * a[2] + 6.0 * a[3])) / (width * width);
}

}  // namespace freecut
