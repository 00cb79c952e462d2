#pragma once
// Scene helpers: spawn a sliceable, physical object from a mesh or a glTF file.

#include <string>

#include "freecut/cut/mesh.h"
#include "freecut/engine/components.h"
#include "freecut/engine/physical_mesh.h"
#include "freecut/engine/registry.h"

namespace freecut::engine {

struct SpawnDesc {
    Transform transform;            ///< pose of the mesh's own frame (the entity's origin then moves to the centroid)
    MeshRenderer renderer;          ///< materials (interior: the look of caps already in the mesh)
    Sliceable sliceable;            ///< density (kg/m^3), cut options, the look of future caps
    RigidBody body;                 ///< restitution, friction, damping, initial velocities; mass and inertia computed
    bool dynamic = true;            ///< false: a static body (mass 0) that is still sliceable
    bool withBody = true;           ///< false: no RigidBody and Collider (not simulated)
    bool sliceableByStroke = true;  ///< false: no Sliceable component
};

struct SpawnResult {
    PhysicalMeshStatus status = PhysicalMeshStatus::InvalidMesh;
    Entity entity = kNullEntity;  ///< kNullEntity unless status == Ok
    std::string message;          ///< why, when status != Ok (file errors name the file)
};

/// One entity with Transform (position moved to the centroid, so the world
/// geometry is where desc.transform puts the mesh), MeshData (recentred mesh),
/// MeshRenderer, RigidBody and Collider (desc.withBody) and Sliceable (desc.sliceableByStroke). Nothing is created on
/// failure.
[[nodiscard]] SpawnResult spawnSliceable(Registry& registry, Mesh mesh, const SpawnDesc& desc = {});

/// The same from a .glb / .gltf file (every triangle of its default scene, modules/gltf).
[[nodiscard]] SpawnResult spawnSliceableFile(Registry& registry, const std::string& path, const SpawnDesc& desc = {});

/// Emplaces a ready physical mesh as an entity (what spawnSliceable does after makePhysicalMesh).
/// Precondition: physical.status == Ok.
Entity spawnPhysicalMesh(Registry& registry, PhysicalMesh physical, const SpawnDesc& desc);

}  // namespace freecut::engine
