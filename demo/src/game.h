#pragma once
// The demo game's state and its per-frame steps, free of any window or UI:
// the interactive loop and the scripted run drive the same functions.

#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "freecut/engine/input.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/registry.h"
#include "freecut/engine/render/debug_draw.h"
#include "freecut/engine/slice.h"
#include "freecut/engine/slice_history.h"
#include "orbit_camera.h"
#include "preview.h"

namespace freecut::demo {

struct CutSettings {
    double tolerancePx = 1.0;       ///< B-spline fitting tolerance, pixels
    int capResolution = 0;          ///< cap grid N x N; 0: automatic
    double separationSpeed = 0.6;   ///< pieces' push apart along the cut normal, m/s
    double density = 700.0;         ///< kg/m^3 of the objects after the next reset (and of their pieces)
    double slowMotionFactor = 0.2;  ///< time scale while slow motion is on
    bool slowMotion = false;
    bool physics = true;         ///< false freezes the simulation (cuts still work)
    bool editBeforeCut = false;  ///< a finished stroke waits with draggable control points until Enter
};

struct DebugViews {
    bool preview = true;        ///< while drawing: the fitted curve and the cut polylines it would make
    bool candidates = false;    ///< candidate faces of the last cut (and of the preview), translucent
    bool cutPolylines = true;   ///< the last cut's polylines
    bool ruledSurface = false;  ///< the last cut's ruled surface, translucent
    bool controlPoints = true;  ///< the last cut's B-spline control points
    bool colliders = false;     ///< every body's hull points
    bool bounds = false;        ///< every piece's bounding box
};

/// What the last stroke did, for the overlay and the debug views.
struct LastCut {
    int frame = 0;  ///< game frame it happened in
    engine::SliceReport report;
    RuledSurface surface;  ///< world surface of the stroke
    CutPreview preview;    ///< its loops and candidates, taken just before the cut
    double frameMs = 0.0;  ///< the whole frame it happened in (filled at the frame's end)
};

/// A stroke held back for editing (the paper's Figure 16): its surface's
/// control points are dragged on the image plane they were drawn on.
struct CurveEdit {
    RuledSurface surface;       ///< the stroke's surface; its curve is what is edited
    engine::CameraView camera;  ///< the camera the stroke was drawn with (image plane, cone apex)
    int dragged = -1;           ///< control point being dragged, -1 for none
};

struct Game {
    engine::Registry registry;
    std::unique_ptr<engine::PhysicsWorld> physics;
    engine::SliceHistory history;
    engine::StrokeRecorder recorder;
    OrbitCamera orbit;
    CutSettings settings;
    DebugViews views;
    std::string assetsDir;
    glm::dvec2 viewport{1280.0, 720.0};  ///< pixels, what strokes are drawn in
    glm::dvec2 lastCursor{0.0};          ///< the previous frame's cursor, for orbit drags
    int frame = 0;                       ///< frames stepped since the start
    std::size_t entitiesCut = 0;         ///< objects cut since the start (one stroke may cut several)
    std::vector<double> cutMs;           ///< slice-system time of every stroke that cut something
    std::vector<int> cutFrames;          ///< the frame of each of those strokes
    std::optional<LastCut> lastCut;
    std::optional<CutPreview> livePreview;  ///< of the stroke being drawn (or edited)
    std::optional<CurveEdit> edit;          ///< a stroke waiting for Enter (editBeforeCut)
    std::vector<std::string> warnings;      ///< arena loading problems
    glm::vec4 overlayRect{0.0f};            ///< the overlay panel last frame: x, y, width, height (pixels)
    engine::Entity selected = engine::kNullEntity;  ///< picked by a click (no drag), for "export selected"
};

/// A new game: the arena spawned, a fresh physics world, empty history.
void resetGame(Game& game);
[[nodiscard]] engine::CameraView gameCamera(const Game& game);

/// What the UI has taken this frame (Dear ImGui's WantCapture flags).
struct InputFocus {
    bool uiMouse = false;
    bool uiKeyboard = false;
};

/// Camera, keys and stroke drawing from one frame of input; a finished
/// stroke is cut at once (applyStroke).
void handleInput(Game& game, const engine::InputState& input, const InputFocus& focus = {});
/// Cuts everything `stroke` crosses; records the cut for undo and the overlay.
engine::SliceReport applyStroke(Game& game, const Stroke& stroke);
/// The same for a ready world surface (an edited stroke).
engine::SliceReport applySurface(Game& game, const RuledSurface& surface);
/// Physics (fixed steps, slow motion), fade-out, transforms, deferred destruction.
void stepGame(Game& game, double frameSeconds);
/// Throws every dynamic body up with a little spin.
void tossObjects(Game& game);
/// Restores what the last cut replaced; false when there is nothing to undo.
bool undoCut(Game& game);

/// Entities that are pieces of a cut, alive now.
[[nodiscard]] std::size_t pieceCount(Game& game);
/// The overlays of this frame: the stroke being drawn and its preview, the
/// last cut's debug views, colliders and bounds.
void buildDebugDraw(Game& game, engine::DebugDraw& debug);

}  // namespace freecut::demo
