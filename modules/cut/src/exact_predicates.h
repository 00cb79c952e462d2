#pragma once
// Exact planar predicates for the triangulation (cdt.cpp): the sign of the orientation and incircle
// determinants of double inputs, always correct. A floating-point evaluation with a static error bound
// decides almost every call; only when the bound cannot certify the sign is the determinant computed
// exactly with expansion arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates", 1997: the filter constants and the expansion method are his).

#include <cmath>

#include <glm/vec2.hpp>

namespace freecut::detail {

/// Unit roundoff of double with round-to-nearest: every +, -, * is exact up to a relative error of 2^-53.
inline constexpr double kUnitRoundoff = 0x1p-53;
/// Shewchuk's bound for the orientation determinant evaluated as (ax-cx)(by-cy) - (ay-cy)(bx-cx):
/// |computed - exact| <= (3 + 16u) u (|(ax-cx)(by-cy)| + |(ay-cy)(bx-cx)|). Three roundings (two
/// differences feeding each product, the product, the final difference) give the 3; the 16u covers
/// their second-order terms.
inline constexpr double kOrientErrorBound = (3.0 + 16.0 * kUnitRoundoff) * kUnitRoundoff;
/// Shewchuk's bound for the incircle determinant evaluated from differences to d as the sum of
/// lift(a) * cross(b, c) and its cyclic shifts: |computed - exact| <= (10 + 96u) u times the same sum
/// with every product and term taken in absolute value (the permanent). Ten is the depth of roundings
/// on the longest path (difference, square, lift sum, product, cross difference, product, two sums).
inline constexpr double kIncircleErrorBound = (10.0 + 96.0 * kUnitRoundoff) * kUnitRoundoff;

/// The stages after the filter (exact_predicates.cpp): called when the filter cannot certify the sign.
[[nodiscard]] int orient2dAdaptive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
[[nodiscard]] int incircleAdaptive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d,
                                   double permanent);

// The filters are inline: the triangulation calls them thousands of times per cap, nearly always
// decided here. A fused multiply-add the compiler might form in them rounds once where the bound
// allows for two roundings, so the bounds hold either way.

/// +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 exactly collinear.
[[nodiscard]] inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const double left = (a.x - c.x) * (b.y - c.y);
    const double right = (a.y - c.y) * (b.x - c.x);
    const double det = left - right;
    const double bound = kOrientErrorBound * (std::fabs(left) + std::fabs(right));
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return orient2dAdaptive(a, b, c);
}

/// +1 when d lies strictly inside the circle through a, b, c (given counter-clockwise), -1 strictly
/// outside, 0 exactly on it (or a, b, c collinear and d on their line). Clockwise a, b, c flip the sign.
[[nodiscard]] inline int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
    const double adx = a.x - d.x, ady = a.y - d.y;
    const double bdx = b.x - d.x, bdy = b.y - d.y;
    const double cdx = c.x - d.x, cdy = c.y - d.y;
    const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    const double cdxady = cdx * ady, adxcdy = adx * cdy;
    const double adxbdy = adx * bdy, bdxady = bdx * ady;
    const double liftA = adx * adx + ady * ady;
    const double liftB = bdx * bdx + bdy * bdy;
    const double liftC = cdx * cdx + cdy * cdy;
    const double det = liftA * (bdxcdy - cdxbdy) + liftB * (cdxady - adxcdy) + liftC * (adxbdy - bdxady);
    const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * liftA +
                             (std::fabs(cdxady) + std::fabs(adxcdy)) * liftB +
                             (std::fabs(adxbdy) + std::fabs(bdxady)) * liftC;
    const double bound = kIncircleErrorBound * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return incircleAdaptive(a, b, c, d, permanent);
}

/// The exact evaluations alone, without the filter (for the tests, which check the filter against them).
[[nodiscard]] int orient2dExact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
[[nodiscard]] int incircleExact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d);

}  // namespace freecut::detail
