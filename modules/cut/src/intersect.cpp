#include "freecut/cut/intersect.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "freecut/cut/tolerances.h"

namespace freecut {

namespace {

// A scalar polynomial of degree <= 3 on s in [0, 1].
struct Cubic {
    std::array<double, 4> c{};
    [[nodiscard]] double value(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); }
    [[nodiscard]] double slope(double s) const { return c[1] + s * (2.0 * c[2] + s * 3.0 * c[3]); }
};

// The tie-break rule of intersect.h: zero counts as positive.
bool isNegative(double value) { return value < 0.0; }

// Bernstein coefficients bound the cubic on [0, 1] (convex hull property):
// when they all have one sign, so has the cubic, and the span has no crossing.
bool cannotChangeSign(const Cubic& f) {
    const double b0 = f.c[0];
    const double b1 = f.c[0] + f.c[1] / 3.0;
    const double b2 = f.c[0] + (2.0 * f.c[1] + f.c[2]) / 3.0;
    const double b3 = f.c[0] + f.c[1] + f.c[2] + f.c[3];
    const bool negative = isNegative(b0);
    return isNegative(b1) == negative && isNegative(b2) == negative && isNegative(b3) == negative;
}

// Roots of the derivative in (0, 1), sorted: they split [0, 1] into brackets
// on which the cubic is monotonic, so each bracket holds at most one crossing.
int criticalPoints(const Cubic& f, std::array<double, 2>& out) {
    const double a = 3.0 * f.c[3];
    const double b = 2.0 * f.c[2];
    const double c = f.c[1];
    int count = 0;
    auto keep = [&](double s) {
        if (s > 0.0 && s < 1.0) out[count++] = s;
    };
    const double scale = std::abs(a) + std::abs(b) + std::abs(c);
    if (scale == 0.0) return 0;
    if (std::abs(a) <= 1e-14 * scale) {  // derivative is (nearly) linear: the cubic term vanished
        if (b != 0.0) keep(-c / b);
        return count;
    }
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return 0;
    // Citardauq form avoids cancellation for the smaller root.
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    keep(q / a);
    if (q != 0.0) keep(c / q);
    if (count == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
    return count;
}

// Safeguarded Newton on a bracket where f changes sign (rtsafe): Newton steps
// while they stay inside and shrink the bracket, bisection otherwise.
double solveBracket(const Cubic& f, double lo, double hi, double flo) {
    // A degree-1 span (a polyline's or a straight stroke's: the coefficients
    // beyond the degree are exactly zero) has its one root in closed form.
    if (f.c[2] == 0.0 && f.c[3] == 0.0 && f.c[1] != 0.0) return std::clamp(-f.c[0] / f.c[1], lo, hi);
    const bool loNegative = isNegative(flo);
    double x = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 100 && hi - lo > kRootParameterTolerance; ++iteration) {
        const double fx = f.value(x);
        if (fx == 0.0) return x;
        if (isNegative(fx) == loNegative) {
            lo = x;
        } else {
            hi = x;
        }
        const double dfx = f.slope(x);
        double next = dfx != 0.0 ? x - fx / dfx : lo - 1.0;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        x = next;
    }
    return x;
}

struct PlaneCurveSetup {
    glm::dvec3 normal{0.0};
    bool valid = false;
};

// The plane through the line that contains the generator direction.
PlaneCurveSetup planeThroughLine(const RuledSurface& surface, const glm::dvec3& p, const glm::dvec3& d) {
    PlaneCurveSetup setup;
    setup.normal = surface.kind == SurfaceKind::Cylinder ? glm::cross(d, surface.direction)
                                                         : glm::cross(d, p - surface.apex);
    const double reference = glm::length(d) * (surface.kind == SurfaceKind::Cylinder
                                                   ? glm::length(surface.direction)
                                                   : glm::length(p - surface.apex));
    // The line is parallel to the generators (or passes through the apex):
    // the plane is undefined and the line meets the surface along a generator
    // or not at all; either way it is no transversal crossing.
    setup.valid = reference > 0.0 && glm::length(setup.normal) > 1e-14 * reference;
    return setup;
}

// LLI: the generator through curvePoint meets p + t*d. Returns false when
// they are parallel or, for a cone, the meeting point is behind the apex.
bool lineLineIntersection(const RuledSurface& surface, const glm::dvec3& curvePoint, const glm::dvec3& p,
                          const glm::dvec3& d, LineHit& hit) {
    const glm::dvec3 origin = surface.generatorOrigin(curvePoint);
    const glm::dvec3 g = surface.generatorDirection(curvePoint);
    const glm::dvec3 w = p - origin;
    const glm::dvec3 gd = glm::cross(g, d);
    const double denominator = glm::dot(gd, gd);
    if (!(denominator > 0.0)) return false;
    hit.v = glm::dot(glm::cross(w, d), gd) / denominator;
    hit.t = glm::dot(glm::cross(w, g), gd) / denominator;
    if (surface.kind == SurfaceKind::Cone && !(hit.v > 0.0)) return false;
    hit.point = p + hit.t * d;
    return true;
}

}  // namespace

namespace {

// Every crossing of one span with the plane <x - p, n> = 0. The value at the
// span's end is taken from the next span's start, so that neighbouring spans
// agree on the sign at their shared knot (no double or missed root there).
void crossSpan(const RuledSurface& surface, std::size_t i, const glm::dvec3& p, const glm::dvec3& d,
               const glm::dvec3& n, std::vector<LineHit>& hits) {
    const PolynomialSpan& span = surface.spans[i];
    Cubic f;
    f.c[0] = glm::dot(span.coefficients[0] - p, n);
    for (int k = 1; k < 4; ++k) f.c[k] = glm::dot(span.coefficients[k], n);
    const double startValue = f.c[0];
    const double endValue = i + 1 < surface.spans.size() ? glm::dot(surface.spans[i + 1].coefficients[0] - p, n)
                                                         : f.value(1.0);
    if (cannotChangeSign(f) && isNegative(startValue) == isNegative(endValue)) return;
    std::array<double, 2> critical{};
    const int criticalCount = criticalPoints(f, critical);
    std::array<double, 4> breaks{0.0, 0.0, 0.0, 1.0};
    std::array<double, 4> values{startValue, 0.0, 0.0, endValue};
    int breakCount = 1;
    for (int k = 0; k < criticalCount; ++k) {
        breaks[breakCount] = critical[k];
        values[breakCount] = f.value(critical[k]);
        ++breakCount;
    }
    breaks[breakCount] = 1.0;
    values[breakCount] = endValue;
    for (int k = 0; k < breakCount; ++k) {
        if (isNegative(values[k]) == isNegative(values[k + 1])) continue;
        const double s = solveBracket(f, breaks[k], breaks[k + 1], values[k]);
        LineHit hit;
        hit.u = span.u0 + s * (span.u1 - span.u0);
        if (lineLineIntersection(surface, evaluateSpan(span, s), p, d, hit)) hits.push_back(hit);
    }
}

}  // namespace

std::vector<LineHit> intersectLine(const RuledSurface& surface, const glm::dvec3& p, const glm::dvec3& d) {
    std::vector<LineHit> hits;
    const PlaneCurveSetup plane = planeThroughLine(surface, p, d);
    if (!plane.valid) return hits;
    for (std::size_t i = 0; i < surface.spans.size(); ++i) crossSpan(surface, i, p, d, plane.normal, hits);
    return hits;
}

void intersectLineSpans(const RuledSurface& surface, const glm::dvec3& p, const glm::dvec3& d,
                        const std::vector<std::uint32_t>& spans, std::vector<LineHit>& hits) {
    if (spans.empty()) return;  // most candidate edges: no plane to set up
    const PlaneCurveSetup plane = planeThroughLine(surface, p, d);
    if (!plane.valid) return;
    for (std::uint32_t i : spans) crossSpan(surface, i, p, d, plane.normal, hits);
}

namespace {

struct SurfaceSample {
    glm::dvec3 point, du, dv;
};

SurfaceSample sampleSurface(const RuledSurface& surface, double u, double v) {
    const glm::dvec3 c = evaluate(surface.curve, u);
    const glm::dvec3 dc = derivative(surface.curve, u);
    if (surface.kind == SurfaceKind::Cylinder) return {c + v * surface.direction, dc, surface.direction};
    return {surface.apex + v * (c - surface.apex), v * dc, c - surface.apex};
}

// Two unit directions orthogonal to d: R(u,v) lies on the line iff both
// components of R(u,v) - p along them vanish (t eliminated).
void orthogonalFrame(const glm::dvec3& d, glm::dvec3& e1, glm::dvec3& e2) {
    const glm::dvec3 axis = glm::normalize(d);
    const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(axis, helper));
    e2 = glm::cross(axis, e1);
}

constexpr int kNewtonStartsPerSpan = 8;      // initial guesses along u per span
constexpr int kNewtonIterations = 40;
constexpr double kNewtonResidualRelative = 1e-13;  // of the problem's length scale
constexpr double kNewtonDuplicateU = 1e-9;         // two converged roots closer than this in u are one

}  // namespace

std::vector<LineHit> intersectLineNewton(const RuledSurface& surface, const glm::dvec3& p, const glm::dvec3& d) {
    std::vector<LineHit> hits;
    if (!(glm::length(d) > 0.0) || surface.spans.empty()) return hits;
    glm::dvec3 e1, e2;
    orthogonalFrame(d, e1, e2);
    const double scale = glm::length(d) + glm::length(surface.spans.front().coefficients[0] - p);
    const double uStart = domainStart(surface.curve);
    const double uEnd = domainEnd(surface.curve);
    for (const PolynomialSpan& span : surface.spans) {
        for (int start = 0; start < kNewtonStartsPerSpan; ++start) {
            double u = span.u0 + (span.u1 - span.u0) * (start + 0.5) / kNewtonStartsPerSpan;
            // v from the closest approach of the generator at u to the line.
            SurfaceSample s = sampleSurface(surface, u, 0.0);
            const glm::dvec3 generatorOrigin = surface.kind == SurfaceKind::Cylinder ? s.point : surface.apex;
            const glm::dvec3 w = p - generatorOrigin;
            const glm::dvec3 gd = glm::cross(s.dv, d);
            const double den = glm::dot(gd, gd);
            if (!(den > 0.0)) continue;
            double v = glm::dot(glm::cross(w, d), gd) / den;
            bool converged = false;
            for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
                s = sampleSurface(surface, u, v);
                const glm::dvec3 r = s.point - p;
                const double f1 = glm::dot(r, e1);
                const double f2 = glm::dot(r, e2);
                if (std::abs(f1) + std::abs(f2) <= kNewtonResidualRelative * scale) {
                    converged = true;
                    break;
                }
                const double j11 = glm::dot(s.du, e1), j12 = glm::dot(s.dv, e1);
                const double j21 = glm::dot(s.du, e2), j22 = glm::dot(s.dv, e2);
                const double det = j11 * j22 - j12 * j21;
                if (det == 0.0 || !std::isfinite(det)) break;
                u -= (j22 * f1 - j12 * f2) / det;
                v -= (j11 * f2 - j21 * f1) / det;
                if (!(u >= uStart - 0.5 && u <= uEnd + 0.5)) break;  // diverging far outside the domain
            }
            if (!converged || u < uStart || u > uEnd) continue;
            if (surface.kind == SurfaceKind::Cone && !(v > 0.0)) continue;
            const bool duplicate = std::any_of(hits.begin(), hits.end(), [&](const LineHit& h) {
                return std::abs(h.u - u) < kNewtonDuplicateU;
            });
            if (duplicate) continue;
            LineHit hit;
            hit.u = u;
            hit.v = v;
            hit.t = glm::dot(s.point - p, d) / glm::dot(d, d);
            hit.point = p + hit.t * d;
            hits.push_back(hit);
        }
    }
    std::sort(hits.begin(), hits.end(), [](const LineHit& a, const LineHit& b) { return a.u < b.u; });
    return hits;
}

}  // namespace freecut
