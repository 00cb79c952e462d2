#pragma once
// Stage 1: stroke fitting. Resampled points -> cubic B-spline within a tolerance.

#include <vector>

#include <glm/vec3.hpp>

#include "freecut/cut/bspline.h"

namespace freecut {

struct FitOptions {
    int maxControlPoints = 256;  ///< cap on knot insertion; the fit stops there even above tolerance
    /// The direction the curve is swept along (any length; unitless): the fit
    /// is checked for crossings of itself seen along it, in the plane across
    /// it. +z suits screen strokes, whose points are pixels at z = 0.
    glm::dvec3 sweepDirection{0.0, 0.0, 1.0};
};

/// Sum of the segment lengths of a polyline (0 for fewer than 2 points).
[[nodiscard]] double polylineLength(const std::vector<glm::dvec3>& points);

/// Least-squares cubic B-spline fit of `points` (resampled by arc length
/// first), inserting knots until every sample is within `tolerance`; or exact
/// interpolation through every point. Where the least-squares curve, seen
/// along options.sweepDirection, crosses itself and the points do not (a
/// small loop or fold at a sharp corner), or where it stops above the
/// tolerance below the control point cap, the fit is split at the sharpest
/// nearby point and each stretch fitted alone, joined there with only C0
/// continuity (a corner of the curve; a knot of multiplicity 3), if that
/// makes it better. Precondition: >= 2 finite points, not all equal.
/// Two distinct points (after merging coincident neighbours) give a degree-1
/// line; interpolating three gives a quadratic. maxControlPoints bounds the
/// approximation only (interpolation needs one control point per point).
struct CurveFitResult {
    BSpline curve;
    double maxError = 0.0;
    std::vector<glm::dvec3> samples;
};
[[nodiscard]] CurveFitResult fitCubicBSpline(const std::vector<glm::dvec3>& points, double tolerance,
                                             bool interpolate, const FitOptions& options = {});

}  // namespace freecut
