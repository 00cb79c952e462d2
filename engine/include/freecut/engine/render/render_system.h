#pragma once
// The render system: keeps one GPU mesh per drawn entity in step with its
// MeshData and draws every visible entity with its world matrix.

#include <cstdint>
#include <unordered_map>

#include "freecut/engine/registry.h"
#include "freecut/engine/render/debug_draw.h"
#include "freecut/engine/render/renderer.h"

namespace freecut::engine {

/// What the render system remembers between frames.
struct RenderSystemState {
    /// GPU mesh handle -> the entity it was uploaded for. A MeshRenderer whose
    /// gpuMesh is not listed for its own entity (copied from another entity,
    /// restored by undo, stale) gets a fresh upload instead of sharing.
    std::unordered_map<std::uint32_t, Entity> owners;
    std::uint64_t uploads = 0;   ///< GPU meshes created or refilled, since the start
    std::uint64_t releases = 0;  ///< GPU meshes freed (their entity died or dropped its MeshRenderer)
    std::size_t drawn = 0;       ///< entities drawn in the last frame
    GpuMeshOptions meshOptions;  ///< how meshes without normals are shaded
};

/// Uploads the mesh of every alive entity with MeshData + MeshRenderer whose
/// MeshData::version differs from MeshRenderer::uploadedVersion (and only
/// those), and releases the GPU meshes of entities that are gone. An empty
/// or invalid mesh leaves the entity without a GPU mesh (gpuMesh = 0).
void syncGpuMeshes(Registry& registry, Renderer& renderer, RenderSystemState& state);

/// syncGpuMeshes, then one frame: every alive, visible entity with
/// Transform + MeshData + MeshRenderer drawn at Transform::world, then
/// `debug` (may be null). Precondition: the renderer's context is current.
void renderSystem(Registry& registry, Renderer& renderer, RenderSystemState& state, const FrameSetup& frame,
                  const DebugDraw* debug = nullptr);

}  // namespace freecut::engine
