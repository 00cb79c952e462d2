#include "freecut/engine/scene.h"

#include <glm/gtc/quaternion.hpp>

#include "freecut/gltf/gltf.h"

namespace freecut::engine {

Entity spawnPhysicalMesh(Registry& registry, PhysicalMesh physical, const SpawnDesc& desc) {
    FREECUT_ASSERT(physical.status == PhysicalMeshStatus::Ok, "spawnPhysicalMesh needs a ready physical mesh");
    const Entity entity = registry.create();
    Transform transform = desc.transform;
    const glm::dvec3 offset = glm::dquat(transform.rotation) * (glm::dvec3(transform.scale) * physical.localCentroid);
    transform.position = glm::vec3(glm::dvec3(transform.position) + offset);
    registry.emplace<Transform>(entity, transform);
    registry.emplace<MeshData>(entity, std::move(physical.meshData));
    MeshRenderer renderer = desc.renderer;
    renderer.gpuMesh = 0;
    renderer.uploadedVersion = 0;
    registry.emplace<MeshRenderer>(entity, std::move(renderer));
    if (desc.sliceableByStroke) registry.emplace<Sliceable>(entity, desc.sliceable);
    if (!desc.withBody) return entity;
    RigidBody body = desc.body;
    body.mass = desc.dynamic ? physical.body.mass : 0.0;
    body.principalInertia = physical.body.principalInertia;
    body.principalRotation = physical.body.principalRotation;
    body.bodyId = 0;
    registry.emplace<RigidBody>(entity, body);
    registry.emplace<Collider>(entity, std::move(physical.collider));
    return entity;
}

SpawnResult spawnSliceable(Registry& registry, Mesh mesh, const SpawnDesc& desc) {
    PhysicalMesh physical = makePhysicalMesh(std::move(mesh), desc.transform.scale, desc.sliceable.density);
    SpawnResult result;
    result.status = physical.status;
    if (physical.status != PhysicalMeshStatus::Ok) {
        result.message = physical.message;
        return result;
    }
    result.entity = spawnPhysicalMesh(registry, std::move(physical), desc);
    return result;
}

SpawnResult spawnSliceableFile(Registry& registry, const std::string& path, const SpawnDesc& desc) {
    gltf::ReadResult read = gltf::readGltfFile(path);
    if (!read.ok) {
        SpawnResult result;
        result.status = PhysicalMeshStatus::InvalidMesh;
        result.message = read.error;
        return result;
    }
    SpawnResult result = spawnSliceable(registry, std::move(read.mesh), desc);
    if (result.status != PhysicalMeshStatus::Ok) result.message = path + ": " + result.message;
    return result;
}

}  // namespace freecut::engine
