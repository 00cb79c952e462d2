#pragma once
// Stage 1 and 2 of the pipeline: a stroke becomes a B-spline C(u) and is
// swept into a ruled surface.
//   Cylinder (orthographic view, world strokes): R(u,v) = C(u) + v * direction
//   Cone (perspective view):                     R(u,v) = apex + v * (C(u) - apex)
// u runs over the curve's domain [0,1]; v is unbounded for a cylinder and
// v > 0 for a cone (in front of the eye).

#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/bspline.h"
#include "freecut/cut/stroke.h"
#include "freecut/cut/stroke_fit.h"

namespace freecut {

enum class SurfaceKind { Cylinder, Cone };

struct RuledSurface {
    SurfaceKind kind = SurfaceKind::Cylinder;
    BSpline curve;                        ///< directrix C(u), domain [0,1]
    std::vector<PolynomialSpan> spans;    ///< power basis of curve (filled by makeCylinder / makeCone)
    glm::dvec3 direction{0.0, 0.0, -1.0};  ///< Cylinder: generator direction r
    glm::dvec3 apex{0.0};                 ///< Cone: the eye E

    /// Generator line through C(u): origin + v * dir.
    [[nodiscard]] glm::dvec3 generatorOrigin(const glm::dvec3& curvePoint) const {
        return kind == SurfaceKind::Cylinder ? curvePoint : apex;
    }
    [[nodiscard]] glm::dvec3 generatorDirection(const glm::dvec3& curvePoint) const {
        return kind == SurfaceKind::Cylinder ? direction : curvePoint - apex;
    }
    [[nodiscard]] glm::dvec3 point(double u, double v) const;
    /// point(u, v) from C(u) (as point() evaluates it: de Boor): for points
    /// sharing u, evaluated once.
    [[nodiscard]] glm::dvec3 pointFrom(const glm::dvec3& curvePoint, double v) const {
        return generatorOrigin(curvePoint) + v * generatorDirection(curvePoint);
    }
    /// C(u) and C'(u) from the power basis (cheaper than de Boor; same values
    /// to rounding). Precondition: spans filled; u is clamped to the domain.
    [[nodiscard]] glm::dvec3 curvePoint(double u) const;
    /// curvePoint(u) when u's span is known: span == spanIndexAt(spans, u).
    [[nodiscard]] glm::dvec3 curvePointInSpan(std::size_t span, double u) const;
    [[nodiscard]] glm::dvec3 curveDerivative(double u) const;
    /// dR/du x dR/dv (not normalised). Zero where the surface is singular (cone apex).
    [[nodiscard]] glm::dvec3 normal(double u, double v) const;
};

/// Index of the span holding u: the last one that starts at or before u (the
/// first for u before the domain). Precondition: spans not empty.
[[nodiscard]] std::size_t spanIndexAt(const std::vector<PolynomialSpan>& spans, double u);

/// Fills spans from curve. Precondition: isValid(curve); direction non-zero for a cylinder.
[[nodiscard]] RuledSurface makeCylinder(BSpline curve, const glm::dvec3& direction);
[[nodiscard]] RuledSurface makeCone(BSpline curve, const glm::dvec3& apex);

/// The surface carried by the affine map `affine` (e.g. a world -> local
/// inverse transform; non-uniform scale and shear allowed), exactly: B-splines
/// are affine invariant, so the control points and the cone apex map by
/// `affine`, the cylinder direction by its linear part, and the power basis is
/// rebuilt. The result has the same parameters: R'(u, v) = affine * R(u, v).
/// Preconditions: isValid(surface.curve); affine invertible with last row (0, 0, 0, 1).
[[nodiscard]] RuledSurface transformRuledSurface(const RuledSurface& surface, const glm::dmat4& affine);

enum class StrokeStatus {
    Ok,
    TooFewPoints,        ///< fewer than 2 points
    DegenerateStroke,    ///< all points equal (zero length)
    NonFinite,           ///< NaN or infinite number anywhere
    InvalidCamera,       ///< zero viewport, eye == target, up parallel to view, bad fov/height
    ZeroDirection,       ///< world stroke with a zero (or non-finite) direction
    InvalidTolerance,    ///< negative or non-finite tolerance
};
[[nodiscard]] const char* toString(StrokeStatus status);


struct StrokeSurfaceResult {
    StrokeStatus status = StrokeStatus::Ok;
    RuledSurface surface;             ///< valid when status == Ok
    double maxFitError = 0.0;         ///< max deviation of the samples from the fit (pixels or world units)
    std::vector<glm::dvec3> samples;  ///< the resampled stroke points the fit used (world, on the directrix)
};

/// Stroke fitting plus ruled surface. Screen strokes are fitted in pixel space
/// (tolerance in pixels) and mapped affinely onto the view plane at distance
/// 1 in front of the eye (perspective) or through the eye (orthographic).
/// Line mode gives a degree-1 curve through the first and last point.
/// Never throws; bad input gives a status and an empty surface.
[[nodiscard]] StrokeSurfaceResult buildRuledSurface(const Stroke& stroke, const FitOptions& options = {});

}  // namespace freecut
