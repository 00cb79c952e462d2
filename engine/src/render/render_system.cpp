#include "freecut/engine/render/render_system.h"

#include <vector>

#include "freecut/engine/components.h"

namespace freecut::engine {
namespace {

bool ownedBy(const RenderSystemState& state, std::uint32_t handle, Entity entity) {
    auto found = state.owners.find(handle);
    return handle != 0 && found != state.owners.end() && found->second == entity;
}

void forget(Renderer& renderer, RenderSystemState& state, std::uint32_t handle) {
    renderer.releaseMesh(handle);
    state.owners.erase(handle);
    ++state.releases;
}

void upload(Renderer& renderer, RenderSystemState& state, Entity entity, const MeshData& data, MeshRenderer& looks) {
    const bool owned = ownedBy(state, looks.gpuMesh, entity);
    const bool usable = data.mesh && !data.mesh->empty();
    if (owned && usable && renderer.updateMesh(looks.gpuMesh, *data.mesh, state.meshOptions)) {
        ++state.uploads;
    } else {
        if (owned) forget(renderer, state, looks.gpuMesh);
        looks.gpuMesh = usable ? renderer.uploadMesh(*data.mesh, state.meshOptions) : 0;
        if (looks.gpuMesh != 0) {
            state.owners[looks.gpuMesh] = entity;
            ++state.uploads;
        }
    }
    looks.uploadedVersion = data.version;
}

// A handle is kept while its entity is alive and still points at it.
void releaseOrphans(Registry& registry, Renderer& renderer, RenderSystemState& state) {
    std::vector<std::uint32_t> orphans;
    for (const auto& [handle, entity] : state.owners) {
        const MeshRenderer* looks = registry.alive(entity) ? registry.tryGet<MeshRenderer>(entity) : nullptr;
        if (!looks || looks->gpuMesh != handle) orphans.push_back(handle);
    }
    for (std::uint32_t handle : orphans) forget(renderer, state, handle);
}

}  // namespace

void syncGpuMeshes(Registry& registry, Renderer& renderer, RenderSystemState& state) {
    registry.each<MeshData, MeshRenderer>([&](Entity entity, const MeshData& data, MeshRenderer& looks) {
        const bool current =
            looks.uploadedVersion == data.version && (looks.gpuMesh == 0 || ownedBy(state, looks.gpuMesh, entity));
        if (!current) upload(renderer, state, entity, data, looks);
    });
    releaseOrphans(registry, renderer, state);
}

void renderSystem(Registry& registry, Renderer& renderer, RenderSystemState& state, const FrameSetup& frame,
                  const DebugDraw* debug) {
    syncGpuMeshes(registry, renderer, state);
    renderer.beginFrame(frame);
    state.drawn = 0;
    registry.each<Transform, MeshData, MeshRenderer>(
        [&](Entity, const Transform& transform, const MeshData&, const MeshRenderer& looks) {
            if (looks.gpuMesh == 0 || !looks.visible) return;
            renderer.drawMesh(looks.gpuMesh, transform.world, looks);
            ++state.drawn;
        });
    if (debug) renderer.drawDebug(*debug);
    renderer.endFrame();
}

}  // namespace freecut::engine
