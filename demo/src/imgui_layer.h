#pragma once
// Dear ImGui on the window (Debian's libimgui: the GLFW and OpenGL 3 backends).

struct GLFWwindow;

namespace freecut::demo {

/// Creates the ImGui context and both backends; call once after the GL
/// context exists. false when a backend fails to start.
bool startImGui(GLFWwindow* window);
void beginImGuiFrame();
/// Renders what the panels built this frame on top of the scene.
void endImGuiFrame();
void stopImGui();
/// Whether ImGui wants this frame's mouse and keyboard (over a panel, typing).
[[nodiscard]] bool imguiWantsMouse();
[[nodiscard]] bool imguiWantsKeyboard();

}  // namespace freecut::demo
