#pragma once
// What the player (or a test) draws: a stroke in screen space with a camera,
// or a curve in world space with a sweep direction. Mirrors the stroke file
// format (shared/formats/stroke.md); parsing lives in modules/io.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace freecut {

enum class Projection { Perspective, Orthographic };
enum class StrokeMode { Freeform, Line };

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 1.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    Projection projection = Projection::Perspective;
    double fovYDeg = 45.0;             ///< vertical field of view, degrees (perspective)
    double orthoHeight = 2.0;          ///< world height the viewport spans (orthographic)
    glm::dvec2 viewport{1280.0, 720.0};  ///< pixels
};

struct ScreenStroke {
    Camera camera;
    std::vector<glm::dvec2> points;    ///< pixels, origin top-left, y down
    StrokeMode mode = StrokeMode::Freeform;
    double tolerancePx = 1.0;          ///< B-spline fitting tolerance, pixels
    bool interpolate = false;          ///< pass through every point instead of approximating
};

struct WorldStroke {
    std::vector<glm::dvec3> curve;     ///< world points
    glm::dvec3 direction{0.0, 0.0, -1.0};  ///< sweep direction (any non-zero length)
    StrokeMode mode = StrokeMode::Freeform;
    double tolerance = 0.0;            ///< world units; <= 0 means 1e-3 of the curve's length
    bool interpolate = false;
};

struct Stroke {
    enum class Kind { Screen, World };
    Kind kind = Kind::World;
    ScreenStroke screen;               ///< used when kind == Screen
    WorldStroke world;                 ///< used when kind == World
};

}  // namespace freecut
