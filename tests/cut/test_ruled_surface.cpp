// Ruled surfaces from strokes: every stroke pixel's view ray lies on the
// surface (checked against glm's own projection matrices, independent of the
// code under test), the two projections agree at the view centre, the
// normal is orthogonal to the partials, and every status is reachable.

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "curve_support.h"

#include "freecut/cut/ruled_surface.h"

namespace freecut {
namespace {

/// Points built from the same doubles by different formulas agree to a few
/// hundred ulps of their magnitude (~1..10 here).
constexpr double kGeometryTolerance = 1e-9;
/// Pixel positions after a world round trip (unit-scale world, 1280 px wide).
constexpr double kPixelTolerance = 1e-6;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Camera tiltedCamera(Projection projection) {
    Camera camera;
    camera.eye = {0.3, 0.2, 2.5};
    camera.target = {0.0, 0.05, 0.0};
    camera.up = {0.15, 2.0, 0.1};  // neither unit nor orthogonal to the view: the frame must fix it
    camera.projection = projection;
    camera.fovYDeg = 50.0;
    camera.orthoHeight = 1.7;
    camera.viewport = {1280.0, 720.0};
    return camera;
}

std::vector<glm::dvec2> wavyPixels() {
    std::vector<glm::dvec2> pixels;
    for (int i = 0; i < 24; ++i) {
        const double x = 90.0 + 45.0 * i;
        pixels.emplace_back(x, 380.0 + 150.0 * std::sin(x / 170.0) - 0.1 * i * i);
    }
    return pixels;
}

Stroke screenStroke(const Camera& camera, std::vector<glm::dvec2> pixels, bool interpolate = false) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    stroke.screen.camera = camera;
    stroke.screen.points = std::move(pixels);
    stroke.screen.interpolate = interpolate;
    return stroke;
}

/// glm's view-projection for the camera, the independent reference.
struct GlmView {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::dvec4 viewport{0.0};
    double height = 0.0;

    explicit GlmView(const Camera& camera) : height(camera.viewport.y) {
        view = glm::lookAt(camera.eye, camera.target, camera.up);
        const double aspect = camera.viewport.x / camera.viewport.y;
        if (camera.projection == Projection::Perspective) {
            projection = glm::perspective(glm::radians(camera.fovYDeg), aspect, 0.1, 100.0);
        } else {
            const double h = 0.5 * camera.orthoHeight;
            projection = glm::ortho(-h * aspect, h * aspect, -h, h, -100.0, 100.0);
        }
        viewport = {0.0, 0.0, camera.viewport.x, camera.viewport.y};
    }

    /// The view ray through a pixel (origin top-left, y down): two points on it.
    [[nodiscard]] std::pair<glm::dvec3, glm::dvec3> ray(const glm::dvec2& pixel) const {
        const glm::dvec3 window(pixel.x, height - pixel.y, 0.0);
        const glm::dvec3 near = glm::unProject(window, view, projection, viewport);
        const glm::dvec3 far = glm::unProject(glm::dvec3(window.x, window.y, 1.0), view, projection, viewport);
        return {near, far};
    }

    [[nodiscard]] glm::dvec2 pixelOf(const glm::dvec3& world) const {
        const glm::dvec3 window = glm::project(world, view, projection, viewport);
        return {window.x, height - window.y};
    }
};

double distanceToLine(const glm::dvec3& p, const std::pair<glm::dvec3, glm::dvec3>& line) {
    const glm::dvec3 direction = glm::normalize(line.second - line.first);
    return glm::length(glm::cross(p - line.first, direction));
}

using test::chordLengthParameters;

glm::dvec3 forwardOf(const Camera& camera) { return glm::normalize(camera.target - camera.eye); }

TEST(RuledSurface, PerspectiveStrokePixelsLieOnTheCone) {
    const Camera camera = tiltedCamera(Projection::Perspective);
    const std::vector<glm::dvec2> pixels = wavyPixels();
    const StrokeSurfaceResult built = buildRuledSurface(screenStroke(camera, pixels, true));
    ASSERT_EQ(built.status, StrokeStatus::Ok);
    const RuledSurface& surface = built.surface;
    ASSERT_EQ(surface.kind, SurfaceKind::Cone);
    EXPECT_EQ(surface.apex, camera.eye);

    const GlmView glmView(camera);
    const std::vector<double> u = chordLengthParameters(pixels);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const auto ray = glmView.ray(pixels[i]);
        const glm::dvec3 c = evaluate(surface.curve, u[i]);
        // The directrix lies on the plane at distance 1 in front of the eye ...
        EXPECT_NEAR(glm::dot(c - camera.eye, forwardOf(camera)), 1.0, kGeometryTolerance);
        // ... and the eye ray through the pixel meets it at C(u) for the pixel's u,
        // and runs along the generator there.
        EXPECT_LT(distanceToLine(c, ray), kGeometryTolerance) << "pixel " << i;
        for (const double v : {0.3, 2.0, 7.5}) {
            EXPECT_LT(distanceToLine(surface.point(u[i], v), ray), 10 * kGeometryTolerance) << "pixel " << i;
        }
        EXPECT_LT(distanceToLine(camera.eye, ray), kGeometryTolerance);
    }
}

TEST(RuledSurface, FittedCurveProjectsOntoThePixelSpaceFit) {
    // The fit happens in pixels and the map to the view plane is affine, so
    // projecting the world curve gives back the pixel-space curve exactly,
    // and the pixel tolerance holds on screen.
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const Camera camera = tiltedCamera(projection);
        const std::vector<glm::dvec2> pixels = wavyPixels();
        const StrokeSurfaceResult built = buildRuledSurface(screenStroke(camera, pixels));
        ASSERT_EQ(built.status, StrokeStatus::Ok);
        std::vector<glm::dvec3> pixels3;
        for (const glm::dvec2& p : pixels) {
            pixels3.emplace_back(p, 0.0);
        }
        const CurveFitResult pixelFit = fitCubicBSpline(pixels3, 1.0, false);
        EXPECT_EQ(built.maxFitError, pixelFit.maxError);
        EXPECT_LE(built.maxFitError, 1.0);
        ASSERT_EQ(built.samples.size(), pixelFit.samples.size());

        const GlmView glmView(camera);
        for (int i = 0; i <= 500; ++i) {
            const double u = i / 500.0;
            const glm::dvec2 projected = glmView.pixelOf(evaluate(built.surface.curve, u));
            const glm::dvec3 expected = evaluate(pixelFit.curve, u);
            EXPECT_LT(glm::distance(projected, glm::dvec2(expected)), kPixelTolerance) << u;
        }
        for (std::size_t k = 0; k < built.samples.size(); ++k) {
            const glm::dvec2 projected = glmView.pixelOf(built.samples[k]);
            EXPECT_LT(glm::distance(projected, glm::dvec2(pixelFit.samples[k])), kPixelTolerance);
        }
    }
}

TEST(RuledSurface, OrthographicStrokePixelsLieOnTheCylinder) {
    const Camera camera = tiltedCamera(Projection::Orthographic);
    const std::vector<glm::dvec2> pixels = wavyPixels();
    const StrokeSurfaceResult built = buildRuledSurface(screenStroke(camera, pixels, true));
    ASSERT_EQ(built.status, StrokeStatus::Ok);
    const RuledSurface& surface = built.surface;
    ASSERT_EQ(surface.kind, SurfaceKind::Cylinder);
    EXPECT_LT(glm::distance(surface.direction, forwardOf(camera)), 1e-15);

    const GlmView glmView(camera);
    const std::vector<double> u = chordLengthParameters(pixels);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const auto ray = glmView.ray(pixels[i]);
        const glm::dvec3 c = evaluate(surface.curve, u[i]);
        EXPECT_NEAR(glm::dot(c - camera.eye, forwardOf(camera)), 0.0, kGeometryTolerance);  // plane through the eye
        for (const double v : {-3.0, 0.0, 0.7, 4.0}) {
            EXPECT_LT(distanceToLine(surface.point(u[i], v), ray), kGeometryTolerance) << "pixel " << i;
        }
    }
}

TEST(RuledSurface, OrthographicAndPerspectiveAgreeAtTheViewCentre) {
    const std::vector<glm::dvec2> throughCentre = {{540.0, 360.0}, {740.0, 360.0}};
    const Camera perspective = tiltedCamera(Projection::Perspective);
    const Camera orthographic = tiltedCamera(Projection::Orthographic);
    const StrokeSurfaceResult cone = buildRuledSurface(screenStroke(perspective, throughCentre));
    const StrokeSurfaceResult cylinder = buildRuledSurface(screenStroke(orthographic, throughCentre));
    ASSERT_EQ(cone.status, StrokeStatus::Ok);
    ASSERT_EQ(cylinder.status, StrokeStatus::Ok);
    const glm::dvec3 eye = perspective.eye;
    const glm::dvec3 forward = forwardOf(perspective);
    EXPECT_LT(glm::distance(evaluate(cone.surface.curve, 0.5), eye + forward), kGeometryTolerance);
    EXPECT_LT(glm::distance(evaluate(cylinder.surface.curve, 0.5), eye), kGeometryTolerance);
    // Both contain the view axis: the generator through the centre is the ray eye + s * forward.
    for (const double s : {0.5, 2.0, 5.0}) {
        EXPECT_LT(glm::distance(cone.surface.point(0.5, s), eye + s * forward), kGeometryTolerance);
        EXPECT_LT(glm::distance(cylinder.surface.point(0.5, s), eye + s * forward), kGeometryTolerance);
    }
    // Line mode gives the same degree-1 curves.
    Stroke line = screenStroke(perspective, {{540.0, 360.0}, {600.0, 100.0}, {740.0, 360.0}});
    line.screen.mode = StrokeMode::Line;
    const StrokeSurfaceResult lineCone = buildRuledSurface(line);
    ASSERT_EQ(lineCone.status, StrokeStatus::Ok);
    EXPECT_EQ(lineCone.surface.curve.degree, 1);
    EXPECT_EQ(lineCone.surface.curve.control, cone.surface.curve.control);
}

TEST(RuledSurface, WorldStrokeIsACylinderAlongItsDirection) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    for (int i = 0; i <= 400; ++i) {
        const double x = -1.0 + i / 200.0;
        stroke.world.curve.emplace_back(x, 0.2 * std::sin(3.0 * x), 0.5);
    }
    stroke.world.direction = {0.0, 0.0, -4.0};
    const StrokeSurfaceResult built = buildRuledSurface(stroke);
    ASSERT_EQ(built.status, StrokeStatus::Ok);
    EXPECT_EQ(built.surface.kind, SurfaceKind::Cylinder);
    EXPECT_EQ(built.surface.direction, glm::dvec3(0.0, 0.0, -1.0));
    // Default tolerance: 1e-3 of the polyline's length.
    EXPECT_LE(built.maxFitError, 1e-3 * polylineLength(stroke.world.curve));
    EXPECT_GE(built.samples.size(), polylineLength(stroke.world.curve) / (1e-3 * polylineLength(stroke.world.curve)));
    EXPECT_EQ(built.samples.front(), stroke.world.curve.front());
    EXPECT_EQ(built.samples.back(), stroke.world.curve.back());

    // A tolerance far below the default (still above the polyline's own
    // kinks, about 1e-5 here: no smooth curve can follow those closer).
    stroke.world.tolerance = 1e-4;
    const StrokeSurfaceResult tight = buildRuledSurface(stroke);
    ASSERT_EQ(tight.status, StrokeStatus::Ok);
    EXPECT_LE(tight.maxFitError, 1e-4);
    EXPECT_GT(tight.surface.curve.control.size(), built.surface.curve.control.size());

    stroke.world.interpolate = true;
    const StrokeSurfaceResult interpolated = buildRuledSurface(stroke);
    ASSERT_EQ(interpolated.status, StrokeStatus::Ok);
    EXPECT_EQ(interpolated.surface.curve.control.size(), stroke.world.curve.size());
    EXPECT_LT(interpolated.maxFitError, 1e-12);
}

TEST(RuledSurface, PointAndSpans) {
    const BSpline curve = makeUniformBSpline({{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 0, 0}, {4, 1, 1}}, 3);
    const RuledSurface cylinder = makeCylinder(curve, {0.0, 0.0, 2.0});
    const RuledSurface cone = makeCone(curve, {1.0, 1.0, 5.0});
    for (const RuledSurface* surface : {&cylinder, &cone}) {
        const std::vector<PolynomialSpan> expected = toPowerBasis(curve);
        ASSERT_EQ(surface->spans.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            EXPECT_EQ(surface->spans[i].u0, expected[i].u0);
            EXPECT_EQ(surface->spans[i].coefficients, expected[i].coefficients);
        }
    }
    for (int i = 0; i <= 10; ++i) {
        const double u = i / 10.0;
        const glm::dvec3 c = evaluate(curve, u);
        EXPECT_EQ(cylinder.point(u, 0.0), c);
        EXPECT_LT(glm::distance(cylinder.point(u, 1.5), c + glm::dvec3(0.0, 0.0, 3.0)), 1e-14);
        EXPECT_EQ(cone.point(u, 0.0), cone.apex);
        EXPECT_LT(glm::distance(cone.point(u, 1.0), c), 1e-14);
        EXPECT_EQ(cylinder.generatorOrigin(c), c);
        EXPECT_EQ(cone.generatorOrigin(c), cone.apex);
        EXPECT_EQ(cone.generatorDirection(c), c - cone.apex);
    }
}

TEST(RuledSurface, NormalIsOrthogonalToBothPartials) {
    const BSpline curve = makeUniformBSpline({{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 0, 0}, {4, 1, 1}}, 3);
    constexpr double h = 1e-6;
    for (const RuledSurface& surface : {makeCylinder(curve, {0.2, -0.1, 1.0}), makeCone(curve, {1.0, 1.0, 5.0})}) {
        for (const double u : {0.05, 0.3, 0.5, 0.77, 0.95}) {
            for (const double v : {-1.0, 0.4, 2.0}) {
                const glm::dvec3 du = (surface.point(u + h, v) - surface.point(u - h, v)) / (2.0 * h);
                const glm::dvec3 dv = (surface.point(u, v + h) - surface.point(u, v - h)) / (2.0 * h);
                const glm::dvec3 n = surface.normal(u, v);
                ASSERT_GT(glm::length(n), 0.0);
                const glm::dvec3 unit = glm::normalize(n);
                EXPECT_LT(std::abs(glm::dot(unit, du)), 1e-6 * glm::length(du)) << u << " " << v;
                EXPECT_LT(std::abs(glm::dot(unit, dv)), 1e-6 * glm::length(dv)) << u << " " << v;
                // And it is the cross product itself, with its length.
                EXPECT_LT(glm::distance(n, glm::cross(du, dv)), 1e-5 * glm::length(n)) << u << " " << v;
            }
        }
    }
    EXPECT_EQ(makeCone(curve, {1.0, 1.0, 5.0}).normal(0.5, 0.0), glm::dvec3(0.0));  // singular at the apex
}

struct StatusCase {
    std::string name;
    Stroke stroke;
    StrokeStatus expected;
};

std::vector<StatusCase> statusCases() {
    const Camera camera = tiltedCamera(Projection::Perspective);
    const std::vector<glm::dvec2> pixels = {{100, 100}, {300, 200}, {500, 150}};
    std::vector<StatusCase> cases;
    const auto screen = [&](const std::string& name, StrokeStatus expected, auto&& edit) {
        Stroke stroke = screenStroke(camera, pixels);
        edit(stroke.screen);
        cases.push_back({name, stroke, expected});
    };
    const auto world = [&](const std::string& name, StrokeStatus expected, auto&& edit) {
        Stroke stroke;
        stroke.world.curve = {{0, 0, 0}, {1, 0.5, 0}, {2, 0, 0}};
        edit(stroke.world);
        cases.push_back({name, stroke, expected});
    };
    screen("screen ok", StrokeStatus::Ok, [](ScreenStroke&) {});
    screen("screen orthographic ok", StrokeStatus::Ok, [](ScreenStroke& s) { s.camera.projection = Projection::Orthographic; });
    screen("screen tolerance 0", StrokeStatus::Ok, [](ScreenStroke& s) { s.tolerancePx = 0.0; });
    screen("one point", StrokeStatus::TooFewPoints, [](ScreenStroke& s) { s.points.resize(1); });
    screen("no points", StrokeStatus::TooFewPoints, [](ScreenStroke& s) { s.points.clear(); });
    screen("all points equal", StrokeStatus::DegenerateStroke, [](ScreenStroke& s) { s.points.assign(5, {7.0, 9.0}); });
    screen("line with equal ends", StrokeStatus::DegenerateStroke, [](ScreenStroke& s) {
        s.points = {{7, 9}, {100, 100}, {7, 9}};
        s.mode = StrokeMode::Line;
    });
    screen("NaN pixel", StrokeStatus::NonFinite, [](ScreenStroke& s) { s.points[1].y = kNan; });
    screen("infinite eye", StrokeStatus::NonFinite, [](ScreenStroke& s) { s.camera.eye.x = kInf; });
    screen("NaN up", StrokeStatus::NonFinite, [](ScreenStroke& s) { s.camera.up.z = kNan; });
    screen("zero width", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.viewport.x = 0.0; });
    screen("negative height", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.viewport.y = -720.0; });
    screen("eye at target", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.target = s.camera.eye; });
    screen("up along view", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.up = s.camera.target - s.camera.eye; });
    screen("zero up", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.up = glm::dvec3(0.0); });
    screen("fov 0", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.fovYDeg = 0.0; });
    screen("fov 180", StrokeStatus::InvalidCamera, [](ScreenStroke& s) { s.camera.fovYDeg = 180.0; });
    screen("ortho height 0", StrokeStatus::InvalidCamera, [](ScreenStroke& s) {
        s.camera.projection = Projection::Orthographic;
        s.camera.orthoHeight = 0.0;
    });
    screen("negative tolerance", StrokeStatus::InvalidTolerance, [](ScreenStroke& s) { s.tolerancePx = -1.0; });
    screen("NaN tolerance", StrokeStatus::InvalidTolerance, [](ScreenStroke& s) { s.tolerancePx = kNan; });
    world("world ok", StrokeStatus::Ok, [](WorldStroke&) {});
    world("world negative tolerance means default", StrokeStatus::Ok, [](WorldStroke& s) { s.tolerance = -1.0; });
    world("world one point", StrokeStatus::TooFewPoints, [](WorldStroke& s) { s.curve.resize(1); });
    world("world all equal", StrokeStatus::DegenerateStroke, [](WorldStroke& s) { s.curve.assign(3, {1, 2, 3}); });
    world("world NaN point", StrokeStatus::NonFinite, [](WorldStroke& s) { s.curve[2].z = kNan; });
    world("world zero direction", StrokeStatus::ZeroDirection, [](WorldStroke& s) { s.direction = glm::dvec3(0.0); });
    world("world NaN direction", StrokeStatus::ZeroDirection, [](WorldStroke& s) { s.direction.y = kNan; });
    world("world infinite tolerance", StrokeStatus::InvalidTolerance, [](WorldStroke& s) { s.tolerance = kInf; });
    return cases;
}

TEST(RuledSurface, EveryStatusIsReachable) {
    std::set<StrokeStatus> seen;
    for (const StatusCase& c : statusCases()) {
        const StrokeSurfaceResult result = buildRuledSurface(c.stroke);
        EXPECT_EQ(result.status, c.expected) << c.name << ": got " << toString(result.status);
        if (result.status == StrokeStatus::Ok) {
            EXPECT_TRUE(isValid(result.surface.curve)) << c.name;
            EXPECT_FALSE(result.surface.spans.empty()) << c.name;
        } else {
            EXPECT_TRUE(result.surface.curve.control.empty()) << c.name;
            EXPECT_TRUE(result.surface.spans.empty()) << c.name;
            EXPECT_TRUE(result.samples.empty()) << c.name;
        }
        seen.insert(result.status);
    }
    const std::vector<StrokeStatus> all = {StrokeStatus::Ok,           StrokeStatus::TooFewPoints,
                                           StrokeStatus::DegenerateStroke, StrokeStatus::NonFinite,
                                           StrokeStatus::InvalidCamera, StrokeStatus::ZeroDirection,
                                           StrokeStatus::InvalidTolerance};
    std::set<std::string> names;
    for (const StrokeStatus status : all) {
        EXPECT_TRUE(seen.count(status)) << toString(status);
        names.insert(toString(status));
    }
    EXPECT_EQ(names.size(), all.size());  // every status has its own message
}

TEST(RuledSurface, HugeCoordinatesGiveAStatusOrAValidCurve) {
    // Finite numbers whose differences overflow: bad input gets a status, never an assert.
    const double big = 1e308;
    std::vector<Stroke> strokes;
    strokes.push_back(screenStroke(tiltedCamera(Projection::Perspective), {{big, 0.0}, {-big, 1.0}, {0.0, big}}));
    strokes.push_back(screenStroke(tiltedCamera(Projection::Orthographic), {{big, 0.0}, {-big, 1.0}, {0.0, big}}, true));
    Stroke world;
    world.world.curve = {{big, 0.0, 0.0}, {-big, big, 0.0}, {0.0, -big, big}, {1.0, 2.0, 3.0}};
    strokes.push_back(world);
    world.world.interpolate = true;
    strokes.push_back(world);
    Stroke farCamera = screenStroke(tiltedCamera(Projection::Perspective), {{1, 2}, {300, 400}});
    farCamera.screen.camera.eye = {big, big, big};
    farCamera.screen.camera.target = {-big, -big, -big};
    strokes.push_back(farCamera);
    for (const Stroke& stroke : strokes) {
        const StrokeSurfaceResult result = buildRuledSurface(stroke);
        if (result.status == StrokeStatus::Ok) {
            EXPECT_TRUE(isValid(result.surface.curve));
        } else {
            EXPECT_TRUE(result.status == StrokeStatus::NonFinite || result.status == StrokeStatus::InvalidCamera)
                << toString(result.status);
        }
    }
}

}  // namespace
}  // namespace freecut
