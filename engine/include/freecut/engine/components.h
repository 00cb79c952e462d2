#pragma once
// The engine's components: plain data, no GL or Bullet types. Systems (free
// functions over the registry) read and write them; the handles the render
// and physics systems own (MeshRenderer::gpuMesh, RigidBody::bodyId) are
// plain numbers that 0 leaves "not created yet".
//
// Units: metres, kilograms, seconds, radians.

#include <atomic>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

#include "freecut/cut/cut.h"
#include "freecut/cut/mesh.h"
#include "freecut/engine/entity.h"

namespace freecut::engine {

/// 8-bit RGBA pixels, row 0 = top.
struct TextureImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes
};

/// What the renderer needs to draw one material slot.
struct MaterialLook {
    glm::vec4 baseColor{1.0f};                    ///< linear RGBA multiplier
    std::shared_ptr<const TextureImage> texture;  ///< null: untextured
    float shininess = 32.0f;                      ///< Blinn-Phong exponent
};

/// A fresh value for MeshData::version (unique in the process, never 0).
inline std::uint64_t nextMeshVersion() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

/// The CPU mesh the cutter reads, shared (by pointer) between entities until cut.
struct MeshData {
    std::shared_ptr<const freecut::Mesh> mesh;
    /// prepareMesh(*mesh), or null until the mesh is first cut: the slice
    /// system prepares it then (a piece that is never cut again never pays
    /// for its cutting topology, the largest part of a spawn).
    std::shared_ptr<const freecut::PreparedMesh> prepared;
    std::uint64_t version = 0;  ///< a new unique value whenever mesh changes (nextMeshVersion())
    glm::dvec3 boundsMin{0.0};  ///< local axis-aligned bounds of mesh, model units
    glm::dvec3 boundsMax{0.0};
    double volume = 0.0;  ///< enclosed volume in model units (unscaled), m^3
};

/// How an entity is drawn (the render system owns gpuMesh and uploadedVersion).
struct MeshRenderer {
    MaterialLook surface;   ///< MaterialSlot::Surface triangles
    MaterialLook interior;  ///< MaterialSlot::Interior (cut caps)
    bool visible = true;
    float opacity = 1.0f;               ///< 0..1; the lifetime fade-out writes it
    std::uint32_t gpuMesh = 0;          ///< renderer's handle, 0 = not uploaded
    std::uint64_t uploadedVersion = 0;  ///< MeshData::version last uploaded
};

/// Local TRS and, after transformSystem, the world matrix.
struct Transform {
    glm::vec3 position{0.0f};                    ///< metres, in the parent's frame
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< unit quaternion (w, x, y, z)
    glm::vec3 scale{1.0f};                       ///< per axis, may be non-uniform; non-zero
    Entity parent = kNullEntity;                 ///< kNullEntity: a root
    glm::mat4 world{1.0f};                       ///< written by transformSystem: parent world * local TRS
};

/// A dynamic body. The entity's origin is the body's centre of mass (spawn
/// helpers recentre meshes so); principalRotation turns the body frame, whose
/// axes are the principal axes of inertia, into the entity frame.
struct RigidBody {
    double mass = 1.0;                                 ///< kg; > 0
    glm::dvec3 principalInertia{1.0};                  ///< kg m^2 about the centre of mass, along the body axes
    glm::dquat principalRotation{1.0, 0.0, 0.0, 0.0};  ///< body axes -> entity axes
    glm::vec3 linearVelocity{0.0f};                    ///< m/s, world
    glm::vec3 angularVelocity{0.0f};                   ///< rad/s, world
    float restitution = 0.2f;                          ///< bounciness 0..1
    float friction = 0.7f;                             ///< Coulomb coefficient
    float linearDamping = 0.02f;                       ///< fraction of velocity lost per second
    float angularDamping = 0.05f;                      ///< fraction of angular velocity lost per second
    bool sleeping = false;                             ///< written by the physics system
    std::uint32_t bodyId = 0;                          ///< physics world's handle, 0 = not created (physics system)
};

/// Convex hull collision shape: one hull, or a compound of hulls for a
/// strongly concave piece; points in the body frame (centre of mass origin,
/// principal axes), scale already applied.
struct Collider {
    std::vector<std::vector<glm::vec3>> hulls;  ///< each at most kMaxHullPoints points (collider.h)
    float margin = 0.0f;                        ///< collision margin, metres (Bullet adds it around each hull)

    [[nodiscard]] std::size_t pointCount() const {
        std::size_t count = 0;
        for (const std::vector<glm::vec3>& hull : hulls) count += hull.size();
        return count;
    }
};

/// The entity can be cut by the slice system.
struct Sliceable {
    freecut::CutOptions cut;  ///< resolution (capResolution), tolerance (chordTolerance), ...
    MaterialLook interior{{0.85f, 0.3f, 0.25f, 1.0f}, nullptr, 16.0f};  ///< look of the caps of its pieces
    double density = 1000.0;                                            ///< kg/m^3 of the pieces' bodies
    double minPieceVolume = 1e-6;  ///< m^3 (world, scaled); smaller pieces fade out and despawn
    float fadeSeconds = 1.0f;      ///< how long such a piece takes to fade out, s
};

/// A piece made by a cut.
struct Piece {
    Entity parent = kNullEntity;   ///< the entity it was cut from (destroyed since: a stale id)
    std::uint32_t generation = 1;  ///< 1 for pieces of an original, parent's + 1 after
};

/// The entity fades out (MeshRenderer::opacity) and is destroyed (lifetimeSystem).
struct FadeOut {
    float duration = 1.0f;  ///< s; <= 0 despawns at the next lifetimeSystem
    float elapsed = 0.0f;   ///< s
};

}  // namespace freecut::engine
