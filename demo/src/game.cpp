#include "game.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "arena.h"
#include "picking.h"
#include "freecut/engine/camera.h"
#include "freecut/engine/lifetime.h"
#include "freecut/engine/transform.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only (InputState keys are GLFW key codes)

namespace freecut::demo {
namespace {

using engine::MouseButton;

// Toss: upward speed (m/s) and the spread of the sideways and spin components.
constexpr float kTossUpSpeed = 4.5f;
constexpr float kTossSideSpeed = 0.6f;
constexpr float kTossSpin = 4.0f;

// The directrix lies at distance 1 in front of the eye (ruled_surface.h):
// the surface is drawn from there to beyond the table.
constexpr double kSurfaceNearV = 1.0;
constexpr double kSurfaceFarV = 8.0;
constexpr int kSurfaceSegments = 48;

const glm::vec4 kStrokeColour{1.0f, 0.9f, 0.2f, 1.0f};
const glm::vec4 kPreviewLoopColour{0.3f, 1.0f, 0.5f, 1.0f};
const glm::vec4 kCutLoopColour{0.2f, 0.9f, 1.0f, 1.0f};
const glm::vec4 kControlPointColour{1.0f, 0.3f, 0.9f, 1.0f};
const glm::vec4 kSurfaceColour{0.4f, 0.6f, 1.0f, 0.25f};
const glm::vec4 kCandidateColour{1.0f, 0.55f, 0.1f, 0.35f};
const glm::vec4 kColliderColour{0.9f, 0.9f, 0.9f, 1.0f};
const glm::vec4 kBoundsColour{0.9f, 0.8f, 0.3f, 1.0f};

void applySettings(Game& game) {
    game.recorder.options.tolerancePx = game.settings.tolerancePx;
    game.registry.each<engine::Sliceable>([&](engine::Entity, engine::Sliceable& sliceable) {
        sliceable.cut.capResolution = game.settings.capResolution;
    });
}

std::optional<RuledSurface> surfaceOf(const Stroke& stroke) {
    StrokeSurfaceResult built = buildRuledSurface(stroke);
    if (built.status != StrokeStatus::Ok) return std::nullopt;
    return std::move(built.surface);
}

Stroke strokeInProgress(const Game& game) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    stroke.screen.camera = gameCamera(game);
    stroke.screen.points = game.recorder.points;
    stroke.screen.mode = game.recorder.options.mode;
    stroke.screen.tolerancePx = game.recorder.options.tolerancePx;
    return stroke;
}

void updateLivePreview(Game& game) {
    if (game.edit && game.views.preview) {
        game.livePreview = previewCut(game.registry, game.edit->surface, game.views.candidates);
        return;
    }
    if (!game.recorder.recording || !game.views.preview || game.recorder.points.size() < 2) {
        game.livePreview.reset();
        return;
    }
    if (const std::optional<RuledSurface> surface = surfaceOf(strokeInProgress(game))) {
        game.livePreview = previewCut(game.registry, *surface, game.views.candidates);
    }
}

void drawCurve(const RuledSurface& surface, engine::DebugDraw& debug, const glm::vec4& colour) {
    std::vector<glm::vec3> curve;
    for (int i = 0; i <= kSurfaceSegments; ++i) curve.emplace_back(surface.curvePoint(double(i) / kSurfaceSegments));
    debug.polyline(curve, colour);
}

// A control point is grabbed when the click is this close to it, pixels.
constexpr double kGrabRadiusPx = 12.0;

RuledSurface rebuilt(const RuledSurface& surface, BSpline curve) {
    return surface.kind == SurfaceKind::Cone ? makeCone(std::move(curve), surface.apex)
                                             : makeCylinder(std::move(curve), surface.direction);
}

int nearestControlPoint(const CurveEdit& edit, const engine::CameraView& camera, const glm::dvec2& cursor) {
    int nearest = -1;
    double best = kGrabRadiusPx;
    for (std::size_t i = 0; i < edit.surface.curve.control.size(); ++i) {
        const glm::dvec3 pixel = engine::worldToPixel(camera, edit.surface.curve.control[i]);
        const double distance = glm::length(glm::dvec2(pixel) - cursor);
        if (pixel.z > 0.0 && distance <= best) {
            best = distance;
            nearest = static_cast<int>(i);
        }
    }
    return nearest;
}

// Moves the dragged control point to where the cursor's ray meets the plane
// it lies in (parallel to the drawing camera's image plane).
void dragControlPoint(CurveEdit& edit, const engine::CameraView& camera, const glm::dvec2& cursor) {
    BSpline curve = edit.surface.curve;
    glm::dvec3& point = curve.control[static_cast<std::size_t>(edit.dragged)];
    const glm::dvec3 forward = glm::normalize(edit.camera.target - edit.camera.eye);
    const engine::Ray ray = engine::pixelRay(camera, cursor);
    const double along = glm::dot(ray.direction, forward);
    if (std::abs(along) < 1e-9) return;  // a ray parallel to the plane meets it nowhere
    point = ray.origin + (glm::dot(point - ray.origin, forward) / along) * ray.direction;
    edit.surface = rebuilt(edit.surface, std::move(curve));
}

void handleCurveEdit(Game& game, const engine::InputState& input, const InputFocus& focus) {
    CurveEdit& edit = *game.edit;
    const engine::CameraView camera = gameCamera(game);
    if (!focus.uiMouse && engine::pressed(input, MouseButton::Left)) {
        edit.dragged = nearestControlPoint(edit, camera, input.cursor);
    }
    if (edit.dragged >= 0 && engine::held(input, MouseButton::Left)) dragControlPoint(edit, camera, input.cursor);
    if (!engine::held(input, MouseButton::Left)) edit.dragged = -1;
    if (!focus.uiKeyboard &&
        (engine::keyPressed(input, GLFW_KEY_ENTER) || engine::keyPressed(input, GLFW_KEY_KP_ENTER))) {
        const RuledSurface surface = edit.surface;
        game.edit.reset();
        applySurface(game, surface);
    } else if (!focus.uiKeyboard && engine::keyPressed(input, GLFW_KEY_ESCAPE)) {
        game.edit.reset();
    }
}

void drawCurveEdit(const CurveEdit& edit, engine::DebugDraw& debug) {
    drawCurve(edit.surface, debug, kStrokeColour);
    std::vector<glm::vec3> polygon(edit.surface.curve.control.begin(), edit.surface.curve.control.end());
    debug.polyline(polygon, {1.0f, 1.0f, 1.0f, 0.5f});
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const bool dragged = static_cast<int>(i) == edit.dragged;
        debug.point(polygon[i], dragged ? glm::vec4(1.0f) : kControlPointColour, dragged ? 14.0f : 10.0f);
    }
}

void handleKeys(Game& game, const engine::InputState& input) {
    if (engine::keyPressed(input, GLFW_KEY_Z)) undoCut(game);
    if (engine::keyPressed(input, GLFW_KEY_R)) resetGame(game);
    if (engine::keyPressed(input, GLFW_KEY_SPACE)) game.settings.slowMotion = !game.settings.slowMotion;
    if (engine::keyPressed(input, GLFW_KEY_T)) tossObjects(game);
    if (engine::keyPressed(input, GLFW_KEY_ESCAPE)) engine::cancelStroke(game.recorder);
}

void drawLoops(const CutPreview& preview, engine::DebugDraw& debug, const glm::vec4& colour, bool candidates) {
    for (const std::vector<glm::vec3>& loop : preview.loops) debug.polyline(loop, colour, true);
    if (!candidates) return;
    for (std::size_t i = 0; i + 2 < preview.candidateTriangles.size(); i += 3) {
        debug.triangle(preview.candidateTriangles[i], preview.candidateTriangles[i + 1],
                       preview.candidateTriangles[i + 2], kCandidateColour);
    }
}

void drawLastCut(const Game& game, engine::DebugDraw& debug) {
    if (!game.lastCut) return;
    const LastCut& last = *game.lastCut;
    const DebugViews& views = game.views;
    if (views.cutPolylines || views.candidates) {
        CutPreview shown = last.preview;
        if (!views.cutPolylines) shown.loops.clear();
        drawLoops(shown, debug, kCutLoopColour, views.candidates);
    }
    if (views.ruledSurface) {
        const std::vector<glm::vec3> strip = surfaceStrip(last.surface, kSurfaceSegments, kSurfaceNearV, kSurfaceFarV);
        for (std::size_t i = 0; i + 2 < strip.size(); i += 3)
            debug.triangle(strip[i], strip[i + 1], strip[i + 2], kSurfaceColour);
    }
    if (views.controlPoints) {
        for (const glm::dvec3& p : last.surface.curve.control) debug.point(glm::vec3(p), kControlPointColour, 7.0f);
    }
}

void drawBox(engine::DebugDraw& debug, const glm::mat4& world, const glm::dvec3& lo, const glm::dvec3& hi) {
    glm::vec3 corner[8];
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 local((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        corner[i] = glm::vec3(world * glm::vec4(glm::vec3(local), 1.0f));
    }
    for (int i = 0; i < 8; ++i) {
        for (int bit : {1, 2, 4}) {
            if (!(i & bit)) debug.line(corner[i], corner[i | bit], kBoundsColour);
        }
    }
}

void drawBodies(Game& game, engine::DebugDraw& debug) {
    if (game.views.colliders) {
        game.registry.each<engine::Transform, engine::RigidBody, engine::Collider>(
            [&](engine::Entity, const engine::Transform& transform, const engine::RigidBody& body,
                const engine::Collider& collider) {
                const glm::quat toWorld = transform.rotation * glm::quat(body.principalRotation);
                for (const std::vector<glm::vec3>& hull : collider.hulls) {
                    for (const glm::vec3& p : hull)
                        debug.point(transform.position + toWorld * p, kColliderColour, 4.0f);
                }
            });
    }
    if (game.views.bounds) {
        game.registry.each<engine::Transform, engine::MeshData, engine::Piece>(
            [&](engine::Entity, const engine::Transform& transform, const engine::MeshData& data,
                const engine::Piece&) { drawBox(debug, transform.world, data.boundsMin, data.boundsMax); });
    }
}

}  // namespace

void resetGame(Game& game) {
    game.registry = engine::Registry{};
    game.physics = std::make_unique<engine::PhysicsWorld>();
    game.history = engine::SliceHistory{};
    engine::cancelStroke(game.recorder);
    game.lastCut.reset();
    game.livePreview.reset();
    game.edit.reset();
    ArenaOptions arena;
    arena.assetsDir = game.assetsDir;
    arena.density = game.settings.density;
    arena.cut.capResolution = game.settings.capResolution;
    game.warnings = spawnArena(game.registry, arena).warnings;
    engine::transformSystem(game.registry);
}

engine::CameraView gameCamera(const Game& game) {
    return cameraView(game.orbit, game.viewport);
}

void handleInput(Game& game, const engine::InputState& input, const InputFocus& focus) {
    applySettings(game);
    if (!focus.uiMouse) {
        zoom(game.orbit, input.scroll);
        if (engine::held(input, MouseButton::Right) && !engine::pressed(input, MouseButton::Right)) {
            orbit(game.orbit, input.cursor - game.lastCursor);
        }
        if (engine::pressed(input, MouseButton::Left)) {
            const bool shift =
                engine::keyHeld(input, GLFW_KEY_LEFT_SHIFT) || engine::keyHeld(input, GLFW_KEY_RIGHT_SHIFT);
            game.recorder.options.mode = shift ? StrokeMode::Line : StrokeMode::Freeform;
        }
    }
    game.lastCursor = input.cursor;
    if (game.edit) {
        handleCurveEdit(game, input, focus);
    } else if (!focus.uiMouse || game.recorder.recording) {
        const bool wasDrawing = game.recorder.recording;
        if (const std::optional<Stroke> stroke = engine::recordStroke(game.recorder, input, gameCamera(game))) {
            const std::optional<RuledSurface> surface = game.settings.editBeforeCut ? surfaceOf(*stroke) : std::nullopt;
            if (surface) {
                game.edit = CurveEdit{*surface, stroke->screen.camera, -1};
            } else {
                applyStroke(game, *stroke);
            }
        } else if (wasDrawing && !game.recorder.recording && !focus.uiMouse) {
            // Released before it was a stroke: a click, which selects what is under the cursor.
            game.selected = pickEntity(game.registry, gameCamera(game), input.cursor);
        }
    }
    if (!focus.uiKeyboard) handleKeys(game, input);
    updateLivePreview(game);
}

engine::SliceReport applyStroke(Game& game, const Stroke& stroke) {
    if (const std::optional<RuledSurface> surface = surfaceOf(stroke)) return applySurface(game, *surface);
    LastCut last;  // a stroke without a surface: the slice system says why
    last.frame = game.frame;
    last.report = engine::sliceSystem(game.registry, stroke);
    game.lastCut = std::move(last);
    return game.lastCut->report;
}

engine::SliceReport applySurface(Game& game, const RuledSurface& surface) {
    LastCut last;
    last.frame = game.frame;
    last.surface = surface;
    last.preview = previewCut(game.registry, surface, true);
    engine::SliceOptions options;
    options.separationSpeed = game.settings.separationSpeed;
    last.report = engine::sliceSurface(game.registry, surface, options, &game.history, game.physics.get());
    const std::size_t cut = last.report.cutCount();
    if (cut > 0) {
        game.entitiesCut += cut;
        game.cutMs.push_back(last.report.totalMs);
        game.cutFrames.push_back(game.frame);
    }
    game.lastCut = std::move(last);
    return game.lastCut->report;
}

void stepGame(Game& game, double frameSeconds) {
    const double scaled = frameSeconds * (game.settings.slowMotion ? game.settings.slowMotionFactor : 1.0);
    if (game.settings.physics) engine::physicsSystem(game.registry, *game.physics, scaled);
    engine::lifetimeSystem(game.registry, scaled);
    engine::transformSystem(game.registry);
    game.registry.flush();
    ++game.frame;
}

void tossObjects(Game& game) {
    std::mt19937 random(static_cast<std::uint32_t>(game.frame));
    std::uniform_real_distribution<float> spread(-1.0f, 1.0f);
    game.registry.each<engine::RigidBody>([&](engine::Entity, engine::RigidBody& body) {
        if (body.mass <= 0.0) return;
        body.linearVelocity = {kTossSideSpeed * spread(random), kTossUpSpeed, kTossSideSpeed * spread(random)};
        body.angularVelocity = kTossSpin * glm::vec3(spread(random), spread(random), spread(random));
        body.sleeping = false;
    });
}

bool undoCut(Game& game) {
    if (game.history.records.empty()) return false;
    engine::undoLastSlice(game.registry, game.history);
    game.lastCut.reset();
    return true;
}

std::size_t pieceCount(Game& game) {
    return game.registry.entitiesWith<engine::Piece>().size();
}

void buildDebugDraw(Game& game, engine::DebugDraw& debug) {
    if (game.recorder.recording) {
        debug.screenPolyline(std::vector<glm::vec2>(game.recorder.points.begin(), game.recorder.points.end()),
                             kStrokeColour);
        if (game.livePreview) drawLoops(*game.livePreview, debug, kPreviewLoopColour, game.views.candidates);
        if (game.views.preview && game.recorder.points.size() >= 2) {
            if (const std::optional<RuledSurface> surface = surfaceOf(strokeInProgress(game))) {
                drawCurve(*surface, debug, kStrokeColour);
                for (const glm::dvec3& p : surface->curve.control) debug.point(glm::vec3(p), kControlPointColour, 6.0f);
            }
        }
    }
    if (game.edit) {
        drawCurveEdit(*game.edit, debug);
        if (game.livePreview) drawLoops(*game.livePreview, debug, kPreviewLoopColour, game.views.candidates);
    }
    drawLastCut(game, debug);
    drawBodies(game, debug);
}

}  // namespace freecut::demo
