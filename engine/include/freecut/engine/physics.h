#pragma once
// Rigid-body physics with Bullet behind a plain interface: the world holds
// Bullet's objects, the registry holds plain RigidBody / Collider / Transform
// data, and physicsSystem keeps the two in step.

#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"

namespace freecut::engine {

struct PhysicsOptions {
    glm::dvec3 gravity{0.0, -9.81, 0.0};  ///< m/s^2
    double fixedStep = 1.0 / 120.0;       ///< s per simulation step, whatever the frame rate
    int maxStepsPerFrame = 12;            ///< steps one call may take; time beyond them is dropped (no spiral of death)
    bool ground = true;                   ///< a static plane y = groundHeight, normal +y
    double groundHeight = 0.0;            ///< m
    float groundFriction = 0.8f;          ///< Coulomb coefficient (Bullet multiplies it with the body's)
    float groundRestitution = 0.3f;       ///< 0..1 (Bullet multiplies it with the body's)
};

/// Bullet's dynamics world, the ground, and one body per simulated entity.
/// Not copyable; movable.
class PhysicsWorld {
public:
    explicit PhysicsWorld(const PhysicsOptions& options = {});
    ~PhysicsWorld();
    PhysicsWorld(PhysicsWorld&&) noexcept;
    PhysicsWorld& operator=(PhysicsWorld&&) noexcept;

    [[nodiscard]] const PhysicsOptions& options() const;
    /// Bodies in the world now (the ground not counted).
    [[nodiscard]] std::size_t bodyCount() const;
    /// Simulated seconds so far (whole fixed steps).
    [[nodiscard]] double simulatedSeconds() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    friend void syncBodies(Registry&, PhysicsWorld&);
    friend int physicsSystem(Registry&, PhysicsWorld&, double);
};

/// Matches the world to the registry: a body for every alive root entity
/// (no Transform::parent) with Transform + RigidBody + Collider whose bodyId
/// is not its own body yet (new, or restored from a snapshot), removal of
/// bodies whose entity is gone, and Transform or velocity changes made
/// outside physics (teleports, the slice system) pushed into Bullet. A
/// RigidBody with mass <= 0 is static. A Collider with no points gets no body.
void syncBodies(Registry& registry, PhysicsWorld& world);

/// syncBodies, then whole fixed steps for the frame's time (plus what the
/// last frames left over), then every body's pose, velocities and sleeping
/// flag written back (Transform position/rotation at the centre of mass).
/// Returns the steps taken. frameSeconds <= 0 or non-finite: no step.
int physicsSystem(Registry& registry, PhysicsWorld& world, double frameSeconds);

}  // namespace freecut::engine
