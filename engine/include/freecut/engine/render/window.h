#pragma once
// A GLFW 3.3 window with an OpenGL 3.3 core context: the only place GLFW is
// used. It turns GLFW's events into the engine's plain InputState (input.h)
// and reads the framebuffer back for screenshots.
//
//   Window::OpenResult opened = Window::open({.width = 1280, .height = 720, .visible = false});
//   if (opened.status != WindowStatus::Ok) { log(opened.message); return; }   // e.g. no display
//   Window& window = *opened.window;
//   while (!window.closeRequested()) {
//       window.pollInput(input);
//       ... draw ...
//       TextureImage shot = window.readFramebuffer();   // before swapBuffers
//       window.swapBuffers();
//   }

#include <cstdint>
#include <glm/vec2.hpp>
#include <memory>
#include <string>

#include "freecut/engine/components.h"
#include "freecut/engine/input.h"

struct GLFWwindow;

namespace freecut::engine {

struct WindowOptions {
    int width = 1280;  ///< client area, screen pixels (> 0)
    int height = 720;  ///< client area, screen pixels (> 0)
    std::string title = "freecut";
    bool visible = true;  ///< false: a hidden window (tests, scripted runs); it still renders
    bool vsync = true;    ///< swap interval 1 (ignored by hidden windows' swaps)
    bool resizable = true;
};

enum class WindowStatus : std::uint8_t {
    Ok,
    NoDisplay,      ///< neither DISPLAY nor WAYLAND_DISPLAY is set
    InitFailed,     ///< glfwInit failed (display unreachable, no X server)
    ContextFailed,  ///< no OpenGL 3.3 core context (no GLX, too old a driver)
    BadOptions,     ///< width or height not positive
};
[[nodiscard]] const char* toString(WindowStatus status);

class Window {
public:
    struct OpenResult {
        WindowStatus status = WindowStatus::InitFailed;
        std::string message;             ///< the reason, with what to do (e.g. "run under xvfb-run -a")
        std::unique_ptr<Window> window;  ///< set when status == Ok; its context is current
    };
    /// Opens a window and makes its context current on this thread.
    [[nodiscard]] static OpenResult open(const WindowOptions& options = {});
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    /// Starts the input frame (beginInputFrame), processes pending events and
    /// writes what is held now. A button or key pressed and released between
    /// two polls counts as held for this one frame, so no click is lost.
    void pollInput(InputState& input);
    void swapBuffers();
    [[nodiscard]] bool closeRequested() const;
    void requestClose();
    [[nodiscard]] glm::ivec2 framebufferSize() const;
    [[nodiscard]] glm::ivec2 windowSize() const;
    /// The back buffer as RGBA8, row 0 = top. Call after drawing, before swapBuffers.
    [[nodiscard]] TextureImage readFramebuffer() const;
    /// GLFW's handle, for libraries that need it (Dear ImGui's backend).
    [[nodiscard]] GLFWwindow* handle() const { return window_; }
    /// Seconds since GLFW started (monotonic).
    [[nodiscard]] static double time();

private:
    explicit Window(GLFWwindow* window);
    struct Events;  // what GLFW's callbacks accumulate between polls
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<Events> events_;
};

}  // namespace freecut::engine
