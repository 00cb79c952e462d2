#include "random_strokes.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace freecut::test {

namespace {

constexpr int kStrokePoints = 32;
/// Crossings strokes swing 5x the wavy amplitude (0.25-1.5 extents): past the silhouette and back.
constexpr double kCrossingsAmplitudeScale = 5.0;

glm::dvec3 randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    glm::dvec3 d(n(rng), n(rng), n(rng));
    while (glm::length(d) < 1e-3) d = {n(rng), n(rng), n(rng)};
    return glm::normalize(d);
}

// Offset of the stroke from its straight line at s in [0, 1].
double shapeOffset(StrokeShape shape, double s, double amplitude, double waves, double phase) {
    switch (shape) {
        case StrokeShape::Straight: return 0.0;
        case StrokeShape::Wavy: return amplitude * std::sin(2.0 * std::numbers::pi * waves * s + phase);
        case StrokeShape::Crossings:
            return kCrossingsAmplitudeScale * amplitude * std::sin(2.0 * std::numbers::pi * waves * s + phase);
        case StrokeShape::Zigzag: {
            const double x = waves * s + phase;
            return amplitude * (4.0 * std::abs(x - std::floor(x + 0.5)) - 1.0);
        }
    }
    return 0.0;
}

// 2D polyline across a square of half-size `extent` around the origin: a
// line through a random point near the centre, running 3 extents each way.
std::vector<glm::dvec2> planarStroke(std::mt19937_64& rng, StrokeShape shape, double extent) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double angle = 2.0 * std::numbers::pi * unit(rng);
    const glm::dvec2 along(std::cos(angle), std::sin(angle)), across(-along.y, along.x);
    const glm::dvec2 through = (unit(rng) - 0.5) * 0.8 * extent * across + (unit(rng) - 0.5) * 0.4 * extent * along;
    const double amplitude = (0.05 + 0.25 * unit(rng)) * extent;
    const double waves = 1.0 + 3.0 * unit(rng);
    const double phase = 2.0 * std::numbers::pi * unit(rng);
    std::vector<glm::dvec2> points;
    for (int i = 0; i < kStrokePoints; ++i) {
        const double s = i / double(kStrokePoints - 1);
        const double offset = shapeOffset(shape, s, amplitude, waves, phase);
        // The wave fades out at the ends so the ends stay far outside.
        points.push_back(through + (s - 0.5) * 6.0 * extent * along + offset * across);
    }
    return points;
}

}  // namespace

Stroke randomStroke(const BoundingBox& box, std::mt19937_64& rng, const RandomStrokeSpec& spec) {
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    const double radius = 0.5 * box.diagonal();
    const glm::dvec3 view = randomUnit(rng);
    const glm::dvec3 helper = std::abs(view.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 right = glm::normalize(glm::cross(view, helper));
    const glm::dvec3 up = glm::cross(right, view);
    Stroke stroke;
    const bool freeform = spec.shape != StrokeShape::Straight;
    if (spec.view == StrokeView::World) {
        stroke.kind = Stroke::Kind::World;
        stroke.world.direction = view;
        stroke.world.mode = freeform ? StrokeMode::Freeform : StrokeMode::Line;
        for (const glm::dvec2& p : planarStroke(rng, spec.shape, radius)) {
            stroke.world.curve.push_back(centre - 2.0 * radius * view + p.x * right + p.y * up);
        }
        return stroke;
    }
    stroke.kind = Stroke::Kind::Screen;
    Camera& camera = stroke.screen.camera;
    camera.viewport = {800.0, 600.0};
    camera.target = centre;
    camera.up = up;
    if (spec.view == StrokeView::Perspective) {
        camera.projection = Projection::Perspective;
        camera.fovYDeg = 45.0;
        camera.eye = centre - 3.0 * radius * view;
    } else {
        camera.projection = Projection::Orthographic;
        camera.orthoHeight = 3.0 * radius;
        camera.eye = centre - 3.0 * radius * view;
    }
    // In pixels the mesh covers about the central 300 px (the view spans ~2.5 radii).
    stroke.screen.mode = freeform ? StrokeMode::Freeform : StrokeMode::Line;
    for (const glm::dvec2& p : planarStroke(rng, spec.shape, 150.0)) {
        stroke.screen.points.push_back(glm::dvec2(400.0, 300.0) + p);
    }
    return stroke;
}

RandomStrokeSpec cycledSpec(std::uint64_t index) {
    return {static_cast<StrokeShape>(index % kStrokeShapes), static_cast<StrokeView>((index / kStrokeShapes) % kStrokeViews)};
}

Stroke seededStroke(const BoundingBox& box, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return randomStroke(box, rng, cycledSpec(seed));
}

}  // namespace freecut::test
