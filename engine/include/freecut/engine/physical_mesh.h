#pragma once
// A closed mesh made ready for an entity with a body: mass properties of the
// scaled mesh, the mesh recentred on its volume centroid (the entity's origin
// is the centre of mass), principal axes and a simplified hull collider.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string>

#include "freecut/cut/cut.h"
#include "freecut/cut/mesh.h"
#include "freecut/engine/components.h"
#include "freecut/engine/mass_properties.h"

namespace freecut::engine {

enum class PhysicalMeshStatus {
    Ok,
    InvalidMesh,        ///< structurally broken (indices, NaN, attribute sizes) or empty
    NotClosed,          ///< boundary or non-manifold edges: no volume to integrate
    NonPositiveVolume,  ///< inside out or flat
    InvalidScale,       ///< a zero or non-finite scale, or a non-positive density
};
[[nodiscard]] const char* toString(PhysicalMeshStatus status);

/// When makePhysicalMesh runs prepareMesh for the cutter.
enum class Preparation {
    Now,         ///< at once (a mesh loaded into a scene: the first cut pays nothing)
    OnFirstCut,  ///< leave MeshData::prepared null for the slice system (cut pieces, most never cut again)
};

struct PhysicalMesh {
    PhysicalMeshStatus status = PhysicalMeshStatus::InvalidMesh;
    std::string message;            ///< why, when status != Ok
    MeshData meshData;              ///< the recentred mesh (shared), prepared (see Preparation), with a new version and bounds
    glm::dvec3 localCentroid{0.0};  ///< where the centroid was in the input mesh's frame (unscaled)
    RigidBody body;                 ///< mass, principal inertia and rotation filled; other fields default
    Collider collider;              ///< hull in the body frame (scale applied), at most kMaxHullPoints points
};

/// Mass properties are those of the mesh scaled by `scale` (the entity's
/// Transform::scale, non-uniform allowed) at `density` (kg/m^3). The returned
/// mesh is the input translated by -localCentroid, so an entity showing it
/// must move its Transform::position by rotation * (scale * localCentroid) to
/// keep the world geometry where it was. The input is never kept on failure.
/// Either way the mesh must be closed and consistently wound (NotClosed).
[[nodiscard]] PhysicalMesh makePhysicalMesh(Mesh mesh, const glm::vec3& scale, double density,
                                            Preparation preparation = Preparation::Now);

}  // namespace freecut::engine
