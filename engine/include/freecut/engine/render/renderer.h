#pragma once
// The OpenGL 3.3 core renderer: meshes with two material slots, Blinn-Phong
// with one directional light, fade-out blending and debug draw.
//
//   Renderer::CreateResult created = Renderer::create();   // a GL context must be current
//   std::uint32_t gpu = created.renderer->uploadMesh(mesh);
//   renderer.beginFrame(frame);                            // clears, sets camera and light
//   renderer.drawMesh(gpu, world, meshRenderer);           // queued
//   renderer.drawDebug(debug);
//   renderer.endFrame();                                   // shadows, opaque, translucent, debug
//
// Shadows: one shadow map for the directional light (FrameSetup::shadow).
// Colours: MaterialLook::baseColor and textures are linear (textures are
// stored sRGB-encoded, as glTF's are); the shader writes sRGB. Debug and
// clear colours are taken as displayed.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>

#include "freecut/cut/mesh.h"
#include "freecut/engine/components.h"
#include "freecut/engine/render/debug_draw.h"
#include "freecut/engine/render/gpu_mesh_data.h"

namespace freecut::engine {

struct DirectionalLight {
    glm::vec3 direction{-0.35f, -1.0f, -0.45f};  ///< world direction the light travels; any non-zero length
    glm::vec3 color{1.0f, 0.97f, 0.92f};         ///< linear RGB intensity
    glm::vec3 ambient{0.22f, 0.24f, 0.28f};      ///< linear RGB, added everywhere
    float specular = 0.35f;                      ///< weight of the Blinn-Phong highlight, 0..1
};

/// The directional light's shadow map covers a sphere of the scene.
struct ShadowSettings {
    bool enabled = true;     ///< false: no shadow pass, everything lit
    glm::vec3 center{0.0f};  ///< world centre of the shadowed region, metres
    float radius = 4.0f;     ///< metres; objects outside cast and receive no shadow
    int mapSize = 1024;      ///< shadow map side, texels (> 0)
};

struct FrameSetup {
    glm::mat4 view{1.0f};                             ///< world -> eye
    glm::mat4 projection{1.0f};                       ///< eye -> clip
    glm::ivec2 viewport{1280, 720};                   ///< framebuffer pixels; also the unit of screen lines
    glm::vec4 clearColor{0.16f, 0.18f, 0.22f, 1.0f};  ///< background, as displayed
    DirectionalLight light;
    ShadowSettings shadow;
};

struct RendererStats {
    std::uint64_t uploads = 0;     ///< uploadMesh calls that created a GPU mesh
    std::uint64_t updates = 0;     ///< updateMesh calls that replaced a GPU mesh's data
    std::uint64_t releases = 0;    ///< releaseMesh calls that freed a GPU mesh
    std::size_t liveMeshes = 0;    ///< GPU meshes alive now
    std::size_t liveTextures = 0;  ///< textures alive now (one per TextureImage drawn)
    std::uint32_t drawCalls = 0;   ///< in the last finished frame
    std::uint64_t triangles = 0;   ///< in the last finished frame
};

enum class RendererStatus : std::uint8_t { Ok, NoContext, ShaderFailed };
[[nodiscard]] const char* toString(RendererStatus status);

class Renderer {
public:
    struct CreateResult {
        RendererStatus status = RendererStatus::NoContext;
        std::string message;                 ///< why creation failed (shader log, GL version)
        std::unique_ptr<Renderer> renderer;  ///< set when status == Ok
    };
    /// Precondition: an OpenGL 3.3 core context is current on this thread
    /// (Window::open makes one). The renderer must be destroyed while it still is.
    [[nodiscard]] static CreateResult create();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// A new GPU mesh from `mesh`; returns its handle (never reused), or 0
    /// when the mesh is empty or fails checkMeshData (nothing is created).
    [[nodiscard]] std::uint32_t uploadMesh(const Mesh& mesh, const GpuMeshOptions& options = {});
    /// Replaces the data of a live GPU mesh. False (and nothing changes) for
    /// an unknown handle or an empty/invalid mesh.
    bool updateMesh(std::uint32_t handle, const Mesh& mesh, const GpuMeshOptions& options = {});
    /// Frees a GPU mesh; unknown handles (and 0) are ignored.
    void releaseMesh(std::uint32_t handle);
    [[nodiscard]] bool hasMesh(std::uint32_t handle) const;

    /// Starts a frame: viewport, clear, camera, light.
    void beginFrame(const FrameSetup& frame);
    /// Queues `handle` with `looks` (surface and interior materials, opacity,
    /// visibility) at `world` for endFrame. Unknown handles and invisible or
    /// fully transparent looks draw nothing. Between beginFrame and endFrame only.
    void drawMesh(std::uint32_t handle, const glm::mat4& world, const MeshRenderer& looks);
    /// Queues a copy of `debug` for endFrame (it may be cleared right after).
    void drawDebug(const DebugDraw& debug);
    /// Draws the frame: the shadow map from the opaque meshes (when
    /// enabled), the opaque meshes, the translucent ones (far to near, they
    /// cast no shadow), then the debug draw.
    void endFrame();

    [[nodiscard]] const RendererStats& stats() const;

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace freecut::engine
