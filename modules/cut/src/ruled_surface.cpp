// Stages 1 and 2: stroke -> B-spline -> ruled surface.
//
// Screen strokes are fitted in pixel space, where the tolerance means what
// the player sees, and the control points are then mapped affinely onto a
// view plane. B-splines are affine invariant, so the mapped curve is exactly
// the image of the pixel-space curve and the swept surface passes through
// every pixel of the fitted stroke.

#include "freecut/cut/ruled_surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "freecut/cut/assert.h"

namespace freecut {
namespace {

/// up counts as parallel to the view direction when the sine of their angle
/// is below this: the camera's right vector would then be dominated by
/// rounding (1e-6 rad is far below any sensible camera roll).
constexpr double kParallelSine = 1e-6;

/// Points whose spread is below this fraction of their coordinates' magnitude
/// differ only by rounding: the stroke has no shape and no direction.
constexpr double kDegenerateSpreadRelative = 1e-12;

/// World strokes without a tolerance are fitted to this fraction of their
/// length (stroke.md: "default 1e-3 of the curve's length").
constexpr double kDefaultWorldToleranceRelative = 1e-3;

bool isFinite(double x) { return std::isfinite(x); }
bool isFinite(const glm::dvec2& p) { return isFinite(p.x) && isFinite(p.y); }
bool isFinite(const glm::dvec3& p) { return isFinite(p.x) && isFinite(p.y) && isFinite(p.z); }

double largestMagnitude(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

/// `v` (finite, non-zero) at unit length. Divided by its largest component
/// first, so that a huge direction (1e300) does not overflow the length to
/// infinity and a tiny one (denormal) does not underflow it to zero.
glm::dvec3 unitVector(const glm::dvec3& v) { return glm::normalize(v / largestMagnitude(v)); }

template <typename Point>
bool allFinite(const std::vector<Point>& points) {
    return std::all_of(points.begin(), points.end(), [](const Point& p) { return isFinite(p); });
}

bool cameraFinite(const Camera& camera) {
    return isFinite(camera.eye) && isFinite(camera.target) && isFinite(camera.up) &&
           isFinite(camera.fovYDeg) && isFinite(camera.orthoHeight) && isFinite(camera.viewport);
}

/// Orthonormal view frame: forward looks from the eye to the target, right
/// and up span the image plane (right = x in pixels, up = -y in pixels).
struct ViewFrame {
    glm::dvec3 forward{0.0};
    glm::dvec3 right{0.0};
    glm::dvec3 up{0.0};
};

bool makeViewFrame(const Camera& camera, ViewFrame& frame) {
    const glm::dvec3 view = camera.target - camera.eye;
    const double viewLength = glm::length(view);
    const double upLength = glm::length(camera.up);
    if (!(viewLength > 0.0) || !(upLength > 0.0) || !isFinite(view / viewLength)) {
        return false;
    }
    frame.forward = view / viewLength;
    const glm::dvec3 side = glm::cross(frame.forward, camera.up / upLength);
    const double sine = glm::length(side);
    if (!(sine > kParallelSine)) {
        return false;
    }
    frame.right = side / sine;
    frame.up = glm::cross(frame.right, frame.forward);
    return true;
}

bool cameraValid(const Camera& camera) {
    if (!(camera.viewport.x > 0.0) || !(camera.viewport.y > 0.0)) {
        return false;
    }
    if (camera.projection == Projection::Perspective) {
        if (!(camera.fovYDeg > 0.0 && camera.fovYDeg < 180.0)) {
            return false;
        }
    } else if (!(camera.orthoHeight > 0.0)) {
        return false;
    }
    ViewFrame frame;
    return makeViewFrame(camera, frame);
}

template <typename Point>
bool hasSpread(const std::vector<Point>& points) {
    Point low = points.front();
    Point high = points.front();
    double magnitude = 0.0;
    for (const Point& p : points) {
        low = glm::min(low, p);
        high = glm::max(high, p);
        for (int axis = 0; axis < Point::length(); ++axis) {
            magnitude = std::max(magnitude, std::abs(p[axis]));
        }
    }
    double spread = 0.0;
    for (int axis = 0; axis < Point::length(); ++axis) {
        spread = std::max(spread, high[axis] - low[axis]);
    }
    return spread > kDegenerateSpreadRelative * magnitude && spread > 0.0;
}

/// The stroke's points the curve is built from: all of them, or in line mode
/// the first and last (which the fit turns into a degree-1 line).
template <typename Point>
std::vector<Point> strokePoints(const std::vector<Point>& points, StrokeMode mode) {
    if (mode == StrokeMode::Line) {
        return {points.front(), points.back()};
    }
    return points;
}

/// Pixel (x, y) -> world point: origin + x * xAxis + y * yAxis.
struct PixelToWorld {
    glm::dvec3 origin{0.0};
    glm::dvec3 xAxis{0.0};
    glm::dvec3 yAxis{0.0};

    [[nodiscard]] glm::dvec3 operator()(const glm::dvec3& pixel) const {
        return origin + pixel.x * xAxis + pixel.y * yAxis;
    }
};

/// The image plane: at distance 1 in front of the eye for a perspective
/// camera (the cone's directrix), through the eye for an orthographic one.
/// ndc = (2x/W - 1, 1 - 2y/H) spans [-halfWidth, halfWidth] x [-halfHeight, halfHeight].
PixelToWorld pixelToWorld(const Camera& camera, const ViewFrame& frame) {
    const double halfHeight = camera.projection == Projection::Perspective
                                  ? std::tan(0.5 * camera.fovYDeg * std::numbers::pi / 180.0)
                                  : 0.5 * camera.orthoHeight;
    const double halfWidth = halfHeight * camera.viewport.x / camera.viewport.y;
    const glm::dvec3 centre =
        camera.projection == Projection::Perspective ? camera.eye + frame.forward : camera.eye;
    PixelToWorld map;
    map.xAxis = (2.0 * halfWidth / camera.viewport.x) * frame.right;
    map.yAxis = (-2.0 * halfHeight / camera.viewport.y) * frame.up;
    map.origin = centre - halfWidth * frame.right + halfHeight * frame.up;
    return map;
}

StrokeSurfaceResult failure(StrokeStatus status) {
    StrokeSurfaceResult result;
    result.status = status;
    return result;
}

/// The result for a fitted curve, or NonFinite where the numbers overflowed
/// on the way (coordinates near the limits of double): the later stages
/// may assume a valid, finite directrix.
template <typename MakeSurface>
StrokeSurfaceResult surfaceFromFit(CurveFitResult fit, MakeSurface&& makeSurface) {
    if (!isValid(fit.curve) || !allFinite(fit.samples) || !isFinite(fit.maxError)) {
        return failure(StrokeStatus::NonFinite);
    }
    StrokeSurfaceResult result;
    result.surface = makeSurface(std::move(fit.curve));
    result.maxFitError = fit.maxError;
    result.samples = std::move(fit.samples);
    return result;
}

StrokeStatus checkScreenStroke(const ScreenStroke& stroke) {
    if (stroke.points.size() < 2) {
        return StrokeStatus::TooFewPoints;
    }
    if (!allFinite(stroke.points) || !cameraFinite(stroke.camera)) {
        return StrokeStatus::NonFinite;
    }
    if (!isFinite(stroke.tolerancePx) || stroke.tolerancePx < 0.0) {
        return StrokeStatus::InvalidTolerance;
    }
    if (!cameraValid(stroke.camera)) {
        return StrokeStatus::InvalidCamera;
    }
    if (!hasSpread(strokePoints(stroke.points, stroke.mode))) {
        return StrokeStatus::DegenerateStroke;
    }
    return StrokeStatus::Ok;
}

StrokeSurfaceResult buildFromScreen(const ScreenStroke& stroke, const FitOptions& options) {
    if (const StrokeStatus status = checkScreenStroke(stroke); status != StrokeStatus::Ok) {
        return failure(status);
    }
    std::vector<glm::dvec3> pixels;
    for (const glm::dvec2& p : strokePoints(stroke.points, stroke.mode)) {
        pixels.emplace_back(p.x, p.y, 0.0);
    }
    FitOptions swept = options;
    swept.sweepDirection = glm::dvec3(0.0, 0.0, 1.0);  // every view ray is a point of the pixel plane
    CurveFitResult fit = fitCubicBSpline(pixels, stroke.tolerancePx, stroke.interpolate, swept);

    ViewFrame frame;
    makeViewFrame(stroke.camera, frame);
    const PixelToWorld toWorld = pixelToWorld(stroke.camera, frame);
    std::transform(fit.curve.control.begin(), fit.curve.control.end(), fit.curve.control.begin(), toWorld);
    std::transform(fit.samples.begin(), fit.samples.end(), fit.samples.begin(), toWorld);

    return surfaceFromFit(std::move(fit), [&](BSpline curve) {
        return stroke.camera.projection == Projection::Perspective ? makeCone(std::move(curve), stroke.camera.eye)
                                                                   : makeCylinder(std::move(curve), frame.forward);
    });
}

StrokeStatus checkWorldStroke(const WorldStroke& stroke) {
    if (stroke.curve.size() < 2) {
        return StrokeStatus::TooFewPoints;
    }
    if (!allFinite(stroke.curve)) {
        return StrokeStatus::NonFinite;
    }
    if (!isFinite(stroke.tolerance)) {
        return StrokeStatus::InvalidTolerance;  // <= 0 is allowed: it means the default
    }
    if (!isFinite(stroke.direction) || !(largestMagnitude(stroke.direction) > 0.0)) {
        return StrokeStatus::ZeroDirection;
    }
    if (!hasSpread(strokePoints(stroke.curve, stroke.mode))) {
        return StrokeStatus::DegenerateStroke;
    }
    return StrokeStatus::Ok;
}

StrokeSurfaceResult buildFromWorld(const WorldStroke& stroke, const FitOptions& options) {
    if (const StrokeStatus status = checkWorldStroke(stroke); status != StrokeStatus::Ok) {
        return failure(status);
    }
    const std::vector<glm::dvec3> points = strokePoints(stroke.curve, stroke.mode);
    const double tolerance =
        stroke.tolerance > 0.0 ? stroke.tolerance : kDefaultWorldToleranceRelative * polylineLength(points);
    const glm::dvec3 direction = unitVector(stroke.direction);
    FitOptions swept = options;
    swept.sweepDirection = direction;  // the curve's crossings that matter are those seen along the sweep
    CurveFitResult fit = fitCubicBSpline(points, tolerance, stroke.interpolate, swept);

    return surfaceFromFit(std::move(fit), [&](BSpline curve) { return makeCylinder(std::move(curve), direction); });
}

}  // namespace

std::size_t spanIndexAt(const std::vector<PolynomialSpan>& spans, double u) {
    const auto it = std::upper_bound(spans.begin(), spans.end(), u,
                                     [](double value, const PolynomialSpan& span) { return value < span.u0; });
    return it == spans.begin() ? 0 : static_cast<std::size_t>(it - spans.begin() - 1);
}

namespace {

const PolynomialSpan& spanAt(const std::vector<PolynomialSpan>& spans, double u) { return spans[spanIndexAt(spans, u)]; }

}  // namespace

glm::dvec3 RuledSurface::curvePoint(double u) const { return curvePointInSpan(spanIndexAt(spans, u), u); }

glm::dvec3 RuledSurface::curvePointInSpan(std::size_t index, double u) const {
    const PolynomialSpan& span = spans[index];
    return evaluateSpan(span, std::clamp((u - span.u0) / (span.u1 - span.u0), 0.0, 1.0));
}

glm::dvec3 RuledSurface::curveDerivative(double u) const {
    const PolynomialSpan& span = spanAt(spans, u);
    const double s = std::clamp((u - span.u0) / (span.u1 - span.u0), 0.0, 1.0);
    const auto& a = span.coefficients;
    return (a[1] + s * (2.0 * a[2] + 3.0 * s * a[3])) / (span.u1 - span.u0);
}

glm::dvec3 RuledSurface::point(double u, double v) const { return pointFrom(evaluate(curve, u), v); }

glm::dvec3 RuledSurface::normal(double u, double v) const {
    const glm::dvec3 tangent = derivative(curve, u);
    if (kind == SurfaceKind::Cylinder) {
        return glm::cross(tangent, direction);  // R_u = C', R_v = r
    }
    return glm::cross(v * tangent, evaluate(curve, u) - apex);  // R_u = v C', R_v = C - E
}

RuledSurface makeCylinder(BSpline curve, const glm::dvec3& direction) {
    FREECUT_ASSERT(isValid(curve), "a ruled surface needs a valid directrix");
    FREECUT_ASSERT(glm::length(direction) > 0.0, "a cylinder needs a non-zero direction");
    RuledSurface surface;
    surface.kind = SurfaceKind::Cylinder;
    surface.spans = toPowerBasis(curve);
    surface.curve = std::move(curve);
    surface.direction = direction;
    return surface;
}

RuledSurface makeCone(BSpline curve, const glm::dvec3& apex) {
    FREECUT_ASSERT(isValid(curve), "a ruled surface needs a valid directrix");
    RuledSurface surface;
    surface.kind = SurfaceKind::Cone;
    surface.spans = toPowerBasis(curve);
    surface.curve = std::move(curve);
    surface.apex = apex;
    return surface;
}

const char* toString(StrokeStatus status) {
    switch (status) {
        case StrokeStatus::Ok: return "ok";
        case StrokeStatus::TooFewPoints: return "too few points (a stroke needs at least 2)";
        case StrokeStatus::DegenerateStroke: return "degenerate stroke (all points equal)";
        case StrokeStatus::NonFinite: return "non-finite number in the stroke";
        case StrokeStatus::InvalidCamera: return "invalid camera";
        case StrokeStatus::ZeroDirection: return "zero or non-finite sweep direction";
        case StrokeStatus::InvalidTolerance: return "invalid tolerance (negative or non-finite)";
    }
    return "unknown stroke status";
}

StrokeSurfaceResult buildRuledSurface(const Stroke& stroke, const FitOptions& options) {
    return stroke.kind == Stroke::Kind::Screen ? buildFromScreen(stroke.screen, options)
                                               : buildFromWorld(stroke.world, options);
}

RuledSurface transformRuledSurface(const RuledSurface& surface, const glm::dmat4& affine) {
    FREECUT_ASSERT(affine[0][3] == 0.0 && affine[1][3] == 0.0 && affine[2][3] == 0.0 && affine[3][3] == 1.0,
                   "transformRuledSurface needs an affine map");
    BSpline curve = surface.curve;
    for (glm::dvec3& point : curve.control) point = glm::dvec3(affine * glm::dvec4(point, 1.0));
    if (surface.kind == SurfaceKind::Cylinder) {
        return makeCylinder(std::move(curve), glm::dmat3(affine) * surface.direction);
    }
    return makeCone(std::move(curve), glm::dvec3(affine * glm::dvec4(surface.apex, 1.0)));
}

}  // namespace freecut
