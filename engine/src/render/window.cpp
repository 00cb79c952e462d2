#include "freecut/engine/render/window.h"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "gl_api.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace freecut::engine {
namespace {

static_assert(kKeyCount > GLFW_KEY_LAST, "InputState keys are GLFW key codes");
static_assert(GLFW_MOUSE_BUTTON_LEFT == 0 && GLFW_MOUSE_BUTTON_RIGHT == 1 && GLFW_MOUSE_BUTTON_MIDDLE == 2);

std::string& lastGlfwError() {
    static std::string error;
    return error;
}

void recordGlfwError(int code, const char* description) {
    lastGlfwError() = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

// GLFW is initialised while at least one Window exists.
int& openWindows() {
    static int count = 0;
    return count;
}

bool hasDisplay() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

constexpr const char* kHeadlessHint =
    " (on a headless machine run under a virtual X server: xvfb-run -a -s '-screen 0 1920x1080x24' COMMAND)";

Window::OpenResult failure(WindowStatus status, std::string message) {
    Window::OpenResult result;
    result.status = status;
    result.message = std::move(message);
    return result;
}

void releaseGlfw() {
    if (--openWindows() == 0) glfwTerminate();
}

}  // namespace

struct Window::Events {
    std::array<bool, kMouseButtonCount> pressed{};  ///< went down since the last poll
    std::array<bool, kKeyCount> keyPressed{};       ///< went down (not repeats) since the last poll
    double scroll = 0.0;                            ///< wheel steps since the last poll
};

const char* toString(WindowStatus status) {
    switch (status) {
        case WindowStatus::Ok:
            return "ok";
        case WindowStatus::NoDisplay:
            return "no display";
        case WindowStatus::InitFailed:
            return "GLFW initialisation failed";
        case WindowStatus::ContextFailed:
            return "no OpenGL 3.3 core context";
        case WindowStatus::BadOptions:
            return "bad window options";
    }
    return "unknown";
}

Window::OpenResult Window::open(const WindowOptions& options) {
    if (options.width <= 0 || options.height <= 0) {
        return failure(WindowStatus::BadOptions, "window size must be positive");
    }
    if (!hasDisplay()) {
        return failure(WindowStatus::NoDisplay, std::string("no display: DISPLAY is not set") + kHeadlessHint);
    }
    glfwSetErrorCallback(recordGlfwError);
    if (openWindows() == 0 && glfwInit() != GLFW_TRUE) {
        return failure(WindowStatus::InitFailed, "glfwInit failed: " + lastGlfwError() + kHeadlessHint);
    }
    ++openWindows();
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    GLFWwindow* handle = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!handle) {
        releaseGlfw();
        return failure(WindowStatus::ContextFailed,
                       "no OpenGL 3.3 core context (needs GLX with Mesa or a GPU driver): " + lastGlfwError());
    }
    glfwMakeContextCurrent(handle);
    glfwSwapInterval(options.vsync ? 1 : 0);
    OpenResult result;
    result.status = WindowStatus::Ok;
    result.window.reset(new Window(handle));
    glfwSetWindowUserPointer(handle, result.window->events_.get());
    glfwSetScrollCallback(handle, [](GLFWwindow* w, double, double dy) {
        static_cast<Events*>(glfwGetWindowUserPointer(w))->scroll += dy;
    });
    glfwSetMouseButtonCallback(handle, [](GLFWwindow* w, int button, int action, int) {
        if (button < 0 || button >= static_cast<int>(kMouseButtonCount) || action != GLFW_PRESS) return;
        static_cast<Events*>(glfwGetWindowUserPointer(w))->pressed[static_cast<std::size_t>(button)] = true;
    });
    glfwSetKeyCallback(handle, [](GLFWwindow* w, int key, int, int action, int) {
        if (key < 0 || key >= static_cast<int>(kKeyCount) || action != GLFW_PRESS) return;
        static_cast<Events*>(glfwGetWindowUserPointer(w))->keyPressed[static_cast<std::size_t>(key)] = true;
    });
    return result;
}

Window::Window(GLFWwindow* window) : window_(window), events_(std::make_unique<Events>()) {}

Window::~Window() {
    glfwDestroyWindow(window_);
    releaseGlfw();
}

void Window::pollInput(InputState& input) {
    beginInputFrame(input);
    glfwPollEvents();
    Events& events = *events_;
    glfwGetCursorPos(window_, &input.cursor.x, &input.cursor.y);
    input.scroll = events.scroll;
    for (std::size_t b = 0; b < kMouseButtonCount; ++b) {
        input.buttons[b] = events.pressed[b] || glfwGetMouseButton(window_, static_cast<int>(b)) == GLFW_PRESS;
    }
    for (std::size_t k = GLFW_KEY_SPACE; k <= GLFW_KEY_LAST; ++k) {
        input.keys[k] = events.keyPressed[k] || glfwGetKey(window_, static_cast<int>(k)) == GLFW_PRESS;
    }
    events = Events{};
}

void Window::swapBuffers() {
    glfwSwapBuffers(window_);
}

bool Window::closeRequested() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

glm::ivec2 Window::framebufferSize() const {
    glm::ivec2 size{0};
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 Window::windowSize() const {
    glm::ivec2 size{0};
    glfwGetWindowSize(window_, &size.x, &size.y);
    return size;
}

TextureImage Window::readFramebuffer() const {
    const glm::ivec2 size = framebufferSize();
    TextureImage image;
    if (size.x <= 0 || size.y <= 0) return image;
    image.width = size.x;
    image.height = size.y;
    const std::size_t rowBytes = static_cast<std::size_t>(size.x) * 4;
    std::vector<std::uint8_t> bottomUp(rowBytes * static_cast<std::size_t>(size.y));
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    image.rgba.resize(bottomUp.size());
    for (std::size_t row = 0; row < static_cast<std::size_t>(size.y); ++row) {
        const std::size_t from = (static_cast<std::size_t>(size.y) - 1 - row) * rowBytes;
        std::copy_n(bottomUp.begin() + static_cast<std::ptrdiff_t>(from), rowBytes,
                    image.rgba.begin() + static_cast<std::ptrdiff_t>(row * rowBytes));
    }
    // The window's alpha channel is whatever blending left there; a screenshot is opaque.
    for (std::size_t alpha = 3; alpha < image.rgba.size(); alpha += 4) image.rgba[alpha] = 255;
    return image;
}

double Window::time() {
    return glfwGetTime();
}

}  // namespace freecut::engine
