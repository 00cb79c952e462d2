#pragma once
// Stage 1: stroke fitting. Resampled points -> cubic B-spline within a tolerance.

#include <vector>

#include <glm/vec3.hpp>

#include "freecut/cut/bspline.h"

namespace freecut {

struct FitOptions {
    int maxControlPoints = 256;  ///< cap on knot insertion; the fit stops there even above tolerance
};

/// Least-squares cubic B-spline fit of `points` (resampled by arc length
/// first), inserting knots until every sample is within `tolerance`; or exact
/// interpolation through every point. Precondition: >= 2 finite points, not all equal.
struct CurveFitResult {
    BSpline curve;
    double maxError = 0.0;
    std::vector<glm::dvec3> samples;
};
[[nodiscard]] CurveFitResult fitCubicBSpline(const std::vector<glm::dvec3>& points, double tolerance,
                                             bool interpolate, const FitOptions& options = {});

}  // namespace freecut
