#include "app.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "export_pieces.h"
#include "freecut/engine/render.h"
#include "game.h"
#include "imgui_layer.h"
#include "overlay.h"
#include "script.h"

namespace freecut::demo {
namespace {

using Clock = std::chrono::steady_clock;

// The scripted run's simulation step: one frame of a 60 Hz display.
constexpr double kScriptFrameSeconds = 1.0 / 60.0;
// Metres around the table's centre that the shadow map covers (the table and what flies off it).
constexpr float kShadowRadius = 3.2f;
// Interactive frames longer than this (a stall, a debugger) advance the game by this much only.
constexpr double kMaxFrameSeconds = 0.1;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Everything one running demo owns; the window is destroyed last.
struct App {
    std::unique_ptr<engine::Window> window;
    std::unique_ptr<engine::Renderer> renderer;
    engine::RenderSystemState renderState;
    Game game;
    FrameTimes times;
    ExportPanel exportPanel;
    engine::DebugDraw debug;
    bool imgui = false;

    ~App() {
        if (imgui) stopImGui();
        renderer.reset();
    }
};

/// Opens the window, renderer and ImGui, and resets the game. Prints why and returns false on failure.
bool startApp(App& app, const DemoArgs& args, bool visible) {
    engine::WindowOptions options;
    options.width = args.width;
    options.height = args.height;
    options.title = "freecut demo";
    options.visible = visible;
    options.vsync = visible;
    options.resizable = visible;
    engine::Window::OpenResult opened = engine::Window::open(options);
    if (opened.status == engine::WindowStatus::NoDisplay) {
        std::fprintf(stderr,
                     "freecut_demo: no display (DISPLAY is not set); headless: xvfb-run -a tools/freecut demo --script "
                     "FILE.json --screenshot OUT.png --report OUT.json\n");
        return false;
    }
    if (opened.status != engine::WindowStatus::Ok) {
        std::fprintf(stderr, "freecut_demo: %s\n", opened.message.c_str());
        return false;
    }
    app.window = std::move(opened.window);
    engine::Renderer::CreateResult created = engine::Renderer::create();
    if (created.status != engine::RendererStatus::Ok) {
        std::fprintf(stderr, "freecut_demo: %s\n", created.message.c_str());
        return false;
    }
    app.renderer = std::move(created.renderer);
    app.imgui = startImGui(app.window->handle());
    if (!app.imgui) {
        std::fprintf(stderr, "freecut_demo: Dear ImGui's GLFW/OpenGL3 backends failed to start\n");
        return false;
    }
    app.game.assetsDir = args.assetsDir.empty() ? std::string(FREECUT_DEMO_ASSETS_DIR) : args.assetsDir;
    app.game.viewport = glm::dvec2(app.window->windowSize());
    resetGame(app.game);
    for (const std::string& warning : app.game.warnings) std::fprintf(stderr, "freecut_demo: %s\n", warning.c_str());
    return true;
}

void renderFrame(App& app) {
    app.debug.clear();
    buildDebugDraw(app.game, app.debug);
    engine::FrameSetup frame = engine::frameSetupFor(gameCamera(app.game));
    frame.viewport = app.window->framebufferSize();
    frame.shadow.center = glm::vec3(0.0f, 0.8f, 0.0f);  // the table top: what casts and receives shadows
    frame.shadow.radius = kShadowRadius;
    engine::renderSystem(app.game.registry, *app.renderer, app.renderState, frame, &app.debug);
    beginImGuiFrame();
    const OverlayStats stats{app.renderState.uploads, app.renderer->stats().drawCalls};
    drawOverlay(app.game, app.times, stats, app.exportPanel);
    endImGuiFrame();
}

/// A scripted stroke fed to the stroke recorder as a drag: pressed at the
/// first point, moved through the rest, released at the last.
void replayStroke(Game& game, const ScriptStroke& stroke) {
    engine::cancelStroke(game.recorder);
    game.recorder.options.mode = stroke.mode;
    engine::InputState input;
    const engine::CameraView camera = gameCamera(game);
    const auto step = [&](const glm::dvec2& cursor, bool down) {
        engine::beginInputFrame(input);
        input.cursor = cursor;
        input.buttons[static_cast<std::size_t>(engine::MouseButton::Left)] = down;
        return engine::recordStroke(game.recorder, input, camera);
    };
    for (const glm::dvec2& point : stroke.points) (void)step(point, true);
    if (const std::optional<Stroke> finished = step(stroke.points.back(), false)) applyStroke(game, *finished);
}

nlohmann::json reportJson(App& app, const Script& script) {
    Game& game = app.game;
    nlohmann::json cutFrames = nlohmann::json::array();
    for (std::size_t i = 0; i < game.cutFrames.size(); ++i) {
        const int frame = game.cutFrames[i];
        cutFrames.push_back({{"frame", frame},
                             {"frame_ms", app.times.all.at(static_cast<std::size_t>(frame))},
                             {"cut_ms", game.cutMs[i]}});
    }
    return {{"frames", script.frames},
            {"cuts", game.entitiesCut},
            {"strokes", script.strokes.size()},
            {"pieces", pieceCount(game)},
            {"entities", game.registry.aliveCount()},
            {"frame_ms", {{"median", medianMs(app.times)}, {"max", maxMs(app.times)}}},
            {"cut_ms", game.cutMs},
            {"cut_frames", cutFrames},
            {"gpu_uploads", app.renderState.uploads},
            {"gpu_releases", app.renderState.releases},
            {"size", {app.window->windowSize().x, app.window->windowSize().y}},
            {"overlay_rect", {game.overlayRect.x, game.overlayRect.y, game.overlayRect.z, game.overlayRect.w}}};
}

bool writeOutputs(App& app, const DemoArgs& args, const Script& script, const engine::TextureImage& shot) {
    bool ok = true;
    if (!args.screenshot.empty()) {
        const engine::ImageWriteResult written = engine::writePng(args.screenshot, shot);
        if (!written.ok) std::fprintf(stderr, "freecut_demo: %s\n", written.error.c_str());
        ok = ok && written.ok;
    }
    nlohmann::json report = reportJson(app, script);
    if (!args.exportPath.empty()) {
        const ExportOutcome exported = exportPieces(app.game.registry, args.exportPath);
        if (!exported.ok) std::fprintf(stderr, "freecut_demo: %s\n", exported.error.c_str());
        report["export"] = {{"path", args.exportPath},
                            {"pieces", exported.pieces},
                            {"bytes", exported.bytes},
                            {"ms", exported.ms},
                            {"ok", exported.ok}};
        ok = ok && exported.ok;
    }
    if (!args.report.empty()) {
        std::ofstream out(args.report);
        out << report.dump(2) << '\n';
        if (!out) std::fprintf(stderr, "freecut_demo: %s: cannot write the report\n", args.report.c_str());
        ok = ok && static_cast<bool>(out);
    }
    return ok;
}

}  // namespace

int runScripted(const DemoArgs& args) {
    const ScriptResult script = readScript(args.script);
    if (!script.ok) {
        std::fprintf(stderr, "freecut_demo: %s\n", script.error.c_str());
        return 1;
    }
    App app;
    if (!startApp(app, args, false)) return 1;
    engine::TextureImage shot;
    for (int frame = 0; frame < script.script.frames; ++frame) {
        const Clock::time_point start = Clock::now();
        engine::InputState idle;
        app.window->pollInput(idle);  // keeps the window responsive; scripted input comes from the file
        for (const ScriptStroke& stroke : script.script.strokes) {
            if (stroke.frame == frame) replayStroke(app.game, stroke);
        }
        stepGame(app.game, kScriptFrameSeconds);
        renderFrame(app);
        if (frame + 1 == script.script.frames) shot = app.window->readFramebuffer();
        app.window->swapBuffers();
        recordFrame(app.times, msSince(start));
        if (app.game.lastCut && app.game.lastCut->frame == frame) app.game.lastCut->frameMs = app.times.all.back();
    }
    return writeOutputs(app, args, script.script, shot) ? 0 : 1;
}

int runInteractive(const DemoArgs& args) {
    App app;
    if (!startApp(app, args, true)) return 1;
    engine::InputState input;
    Clock::time_point last = Clock::now();
    while (!app.window->closeRequested()) {
        const Clock::time_point start = Clock::now();
        const double seconds = std::min(std::chrono::duration<double>(start - last).count(), kMaxFrameSeconds);
        last = start;
        app.window->pollInput(input);
        app.game.viewport = glm::dvec2(app.window->windowSize());
        handleInput(app.game, input, {imguiWantsMouse(), imguiWantsKeyboard()});
        stepGame(app.game, seconds);
        renderFrame(app);
        app.window->swapBuffers();
        recordFrame(app.times, msSince(start));
        if (app.game.lastCut && app.game.lastCut->frame + 1 == app.game.frame && app.game.lastCut->frameMs == 0.0) {
            app.game.lastCut->frameMs = app.times.all.back();
        }
    }
    return 0;
}

}  // namespace freecut::demo
