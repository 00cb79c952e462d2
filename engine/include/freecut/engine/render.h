#pragma once
// freecut render — the window, OpenGL 3.3 core renderer, debug draw and
// render system on top of the headless engine (freecut/engine.h).
//
// Usage:
//
//   #include <freecut/engine/render.h>
//   using namespace freecut::engine;
//
//   Window::OpenResult opened = Window::open({.width = 1280, .height = 720});
//   if (opened.status != WindowStatus::Ok) return fail(opened.message);   // no display, no GL 3.3
//   Renderer::CreateResult created = Renderer::create();
//   RenderSystemState renderState;
//   DebugDraw debug;
//   InputState input;
//   while (!opened.window->closeRequested()) {
//       opened.window->pollInput(input);
//       ... engine systems ...
//       debug.screenPolyline(strokePixels, {1, 1, 0, 1});
//       renderSystem(registry, *created.renderer, renderState, frameSetupFor(camera), &debug);
//       debug.clear();
//       opened.window->swapBuffers();
//   }
//
// window.h        GLFW window + GL context, InputState from its events, framebuffer read-back
// renderer.h      GPU meshes (two material slots), Blinn-Phong, fade-out, debug draw
// debug_draw.h    lines, points, translucent triangles, screen-space lines (plain data)
// gpu_mesh_data.h Mesh -> interleaved vertices and per-slot index ranges (no GL)
// camera_frame.h  the engine camera (camera.h) -> a FrameSetup
// image_file.h    PNG screenshots
// render_system.h uploads only changed meshes, releases dead entities' meshes, draws

#include "freecut/engine/render/camera_frame.h"
#include "freecut/engine/render/debug_draw.h"
#include "freecut/engine/render/gpu_mesh_data.h"
#include "freecut/engine/render/image_file.h"
#include "freecut/engine/render/render_system.h"
#include "freecut/engine/render/renderer.h"
#include "freecut/engine/render/window.h"
