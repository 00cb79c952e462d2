#pragma once
// Stage 4: edge intersections, PCI then LLI (the paper's Equations 4 and 5).
//
// For an edge line l(t) = p + t*d, the plane through l that contains the
// generator direction (cylinder: normal d x r; cone: through l and the apex,
// normal d x (p - E)) meets the directrix C(u) where <C(u) - p, n> = 0: one
// polynomial of degree <= 3 per B-spline span, whose every real root in the
// span is found (critical points split the span into monotonic brackets,
// each solved by safeguarded Newton). The generator through C(u*) then meets
// l(t) in a 2x2 solve for (t*, v*).
//
// Tie-break rule (written once, here): the sign of <C(u) - p, n> at a root
// of even multiplicity does not change, so a tangential touch is not a
// crossing; a value of exactly zero counts as positive. Every mesh edge is
// intersected once, in the direction from its lower to its higher welded
// vertex id, so both triangles of an edge see bit-identical points.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "freecut/cut/ruled_surface.h"

namespace freecut {

/// One crossing of a line with the ruled surface.
struct LineHit {
    double t = 0.0;        ///< line parameter: point = p + t*d
    double u = 0.0;        ///< surface parameters of the point
    double v = 0.0;
    glm::dvec3 point{0.0};  ///< R(u, v)
};

/// Every crossing of the infinite line p + t*d with the surface, in
/// increasing u (t is not restricted). Cone hits need v > 0. Empty when d is
/// zero or parallel to the generators everywhere.
[[nodiscard]] std::vector<LineHit> intersectLine(const RuledSurface& surface, const glm::dvec3& p,
                                                 const glm::dvec3& d);

/// The same restricted to the given spans (increasing indices, as given by
/// SurfaceImage::spansOverlapping); hits are appended to `hits` in increasing u.
void intersectLineSpans(const RuledSurface& surface, const glm::dvec3& p, const glm::dvec3& d,
                        const std::vector<std::uint32_t>& spans, std::vector<LineHit>& hits);

/// Reference solver: the general line–surface intersection R(u,v) = l(t)
/// eliminated to two equations in (u,v) (the paper's Equation 2), solved by
/// Newton–Raphson from a grid of starting guesses over u. Slow; for tests
/// and the benchmark's comparison only.
[[nodiscard]] std::vector<LineHit> intersectLineNewton(const RuledSurface& surface, const glm::dvec3& p,
                                                       const glm::dvec3& d);

}  // namespace freecut
