// Physics: bodies from meshes (centre of mass, principal axes, hulls), falling
// and resting on the ground, fixed steps independent of the frame rate, and
// the registry <-> Bullet sync (creation, removal, teleports).

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "engine_test_scene.h"
#include "freecut/engine/collider.h"
#include "freecut/engine/mass_properties.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/scene.h"
#include "primitives.h"

namespace freecut::engine {
namespace {

SpawnDesc placedAt(glm::vec3 position, glm::quat rotation = {1, 0, 0, 0}, glm::vec3 scale = glm::vec3(1.0f)) {
    SpawnDesc desc;
    desc.transform.position = position;
    desc.transform.rotation = rotation;
    desc.transform.scale = scale;
    return desc;
}

void simulate(Registry& registry, PhysicsWorld& physics, double seconds, double frame = 1.0 / 60.0) {
    for (double t = 0.0; t < seconds; t += frame) physicsSystem(registry, physics, frame);
}

TEST(Physics, SpawnKeepsTheWorldGeometryAndPutsTheOriginAtTheCentreOfMass) {
    Registry registry;
    const Mesh box = freecut::test::makeBox({0.0, 0.0, 0.0}, {2.0, 0.5, 1.0}, 2);  // centroid (1, 0.25, 0.5)
    const glm::quat rotation = glm::angleAxis(0.4f, glm::normalize(glm::vec3(1, 2, 3)));
    const SpawnDesc desc = placedAt({3.0f, 1.0f, -2.0f}, rotation, {1.0f, 2.0f, 0.5f});
    const SpawnResult spawned = spawnSliceable(registry, box, desc);
    ASSERT_EQ(spawned.status, PhysicalMeshStatus::Ok) << spawned.message;
    const Transform& transform = registry.get<Transform>(spawned.entity);
    const MeshData& data = registry.get<MeshData>(spawned.entity);
    EXPECT_LE(glm::length(volumeCentroid(*data.mesh)), 1e-12) << "the mesh is recentred";
    const glm::dmat4 before(localMatrix(desc.transform));
    const glm::dmat4 after(localMatrix(transform));
    for (std::size_t i = 0; i < box.positions.size(); ++i) {
        EXPECT_LE(
            glm::distance(transformPoint(before, box.positions[i]), transformPoint(after, data.mesh->positions[i])),
            1e-5);
    }
    const RigidBody& body = registry.get<RigidBody>(spawned.entity);
    const double volume = 2.0 * (0.5 * 2.0) * (1.0 * 0.5);
    EXPECT_NEAR(body.mass, 1000.0 * volume, 1e-9 * body.mass) << "mass of the scaled mesh at the default density";
    EXPECT_NEAR(data.volume, 1.0, 1e-12) << "MeshData::volume is unscaled";
    // Scaled box 2 x 1 x 0.5: principal moments m (b^2 + c^2) / 12 in some order.
    const double m = body.mass;
    const glm::dvec3 expected(m * (1.0 + 0.25) / 12.0, m * (4.0 + 0.25) / 12.0, m * (4.0 + 1.0) / 12.0);
    glm::dvec3 moments = body.principalInertia;
    std::sort(&moments.x, &moments.x + 3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(moments[i], expected[i], 1e-9 * expected[2]);
    const Collider& collider = registry.get<Collider>(spawned.entity);
    ASSERT_EQ(collider.hulls.size(), 1u) << "a convex body has one hull";
    EXPECT_EQ(collider.hulls.front().size(), 8u) << "a box's hull is its corners";
}

TEST(Physics, PrincipalAxesOfATiltedBodyRoundTripThroughBullet) {
    Registry registry;
    PhysicsWorld physics(PhysicsOptions{.gravity = {0.0, 0.0, 0.0}, .ground = false});
    // Built tilted in its own frame: the inertia tensor is not diagonal there.
    Mesh box = freecut::test::makeBox({-1.0, -0.2, -0.3}, {1.0, 0.2, 0.3}, 1);
    const glm::dquat tilt = glm::angleAxis(0.6, glm::normalize(glm::dvec3(0.0, 1.0, 1.0)));
    for (glm::dvec3& p : box.positions) p = tilt * p;
    const Entity e = spawnSliceable(registry, box, placedAt({0.0f, 1.0f, 0.0f})).entity;
    const RigidBody& body = registry.get<RigidBody>(e);
    EXPECT_GT(std::abs(glm::angle(body.principalRotation)), 0.1) << "the body frame is turned to the principal axes";
    const Transform before = registry.get<Transform>(e);
    simulate(registry, physics, 0.5);
    const Transform& after = registry.get<Transform>(e);
    EXPECT_LE(glm::distance(after.position, before.position), 1e-5f);
    EXPECT_GT(std::abs(glm::dot(after.rotation, before.rotation)), 1.0f - 1e-5f) << "no motion without forces";
}

TEST(Physics, HullsHaveAtMost64PointsAndStayInsideTheMesh) {
    const Mesh sphere = freecut::test::makeUVSphere(0.5, 32, 64);
    const std::vector<glm::dvec3> hull = simplifiedHull(sphere.positions);
    EXPECT_LE(hull.size(), kMaxHullPoints);
    EXPECT_GE(hull.size(), 40u) << "a round body keeps most of its 64 directions";
    for (const glm::dvec3& p : hull) EXPECT_LE(glm::length(p), 0.5 + 1e-12);
    EXPECT_TRUE(simplifiedHull({}).empty());
}

TEST(Physics, ConvexHullVolumeOfACubeAndOfASphere) {
    EXPECT_NEAR(convexHullVolume(freecut::test::makeBox({0, 0, 0}, {1, 2, 3}, 3).positions), 6.0, 1e-5);
    const Mesh sphere = freecut::test::makeIcosphere(1.0, 3);
    // Bullet's hull computer works in float and merges nearly coplanar faces: 1e-3 relative.
    EXPECT_NEAR(convexHullVolume(sphere.positions), computeMassProperties(sphere).volume, 1e-3 * 4.19);
    EXPECT_EQ(convexHullVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), 0.0);
}

TEST(Physics, StronglyConcaveBodiesGetACompoundOfHulls) {
    const Mesh torus = freecut::test::makeTorus(1.0, 0.25, 48, 16);
    const std::vector<std::vector<glm::dvec3>> hulls =
        colliderHulls(torus.positions, torus.indices, computeMassProperties(torus).volume);
    EXPECT_GT(hulls.size(), 4u);
    EXPECT_LE(hulls.size(), kMaxCompoundHulls);
    double hullVolume = 0.0;
    for (const std::vector<glm::dvec3>& hull : hulls) {
        EXPECT_LE(hull.size(), kMaxHullPoints);
        hullVolume += convexHullVolume(hull);
    }
    EXPECT_LT(hullVolume, kConcaveHullVolumeRatio * computeMassProperties(torus).volume)
        << "the compound hugs the torus far closer than its single hull";
    const Mesh box = freecut::test::makeBox({0, 0, 0}, {1, 1, 1}, 4);
    EXPECT_EQ(colliderHulls(box.positions, box.indices, 1.0).size(), 1u);
    EXPECT_TRUE(colliderHulls({}, {}, 0.0).empty());
}

TEST(Physics, ATorusRestsOnItsRingNotOnItsHull) {
    Registry registry;
    PhysicsWorld physics;
    // Stood on edge and tipped: it falls flat; resting on its single hull it would span the hole.
    const Entity e = spawnSliceable(registry, freecut::test::makeTorus(0.5, 0.12, 48, 16),
                                    placedAt({0.0f, 1.0f, 0.0f}, glm::angleAxis(0.2f, glm::vec3(1, 0, 0))))
                         .entity;
    ASSERT_GT(registry.get<Collider>(e).hulls.size(), 1u);
    simulate(registry, physics, 5.0);
    const double size = test::worldSize(registry, e);
    const double lowest = test::lowestWorldY(registry, e);
    EXPECT_GE(lowest, -0.01 * size) << "sank into the ground";
    EXPECT_LE(lowest, 0.05 * size) << "not on the ground";
}

TEST(Physics, ABoxFallsAndRestsOnTheGroundWithoutSinking) {
    Registry registry;
    PhysicsWorld physics;
    SpawnDesc desc = placedAt({0.0f, 1.5f, 0.0f}, glm::angleAxis(0.3f, glm::vec3(1, 0, 0)));
    const Entity e =
        spawnSliceable(registry, freecut::test::makeBox({-0.3, -0.2, -0.25}, {0.3, 0.2, 0.25}), desc).entity;
    simulate(registry, physics, 5.0);
    const double size = test::worldSize(registry, e);
    const double lowest = test::lowestWorldY(registry, e);
    EXPECT_GE(lowest, -0.01 * size) << "sank into the ground";
    EXPECT_LE(lowest, 0.05 * size) << "not on the ground";
    EXPECT_LT(glm::length(registry.get<RigidBody>(e).linearVelocity), 0.05f);
    EXPECT_NEAR(physics.simulatedSeconds(), 5.0, 0.02);
}

TEST(Physics, FixedStepsDoNotDependOnTheFrameRate) {
    auto dropAt = [](double frame, double seconds) {
        Registry registry;
        PhysicsWorld physics;
        const Entity e =
            spawnSliceable(registry, freecut::test::makeIcosphere(0.2, 2), placedAt({0.0f, 2.0f, 0.0f})).entity;
        int steps = 0;
        for (int i = 0; i < static_cast<int>(std::round(seconds / frame)); ++i)
            steps += physicsSystem(registry, physics, frame);
        return std::make_pair(steps, registry.get<Transform>(e).position);
    };
    const auto [steps30, position30] = dropAt(1.0 / 30.0, 0.5);
    const auto [steps120, position120] = dropAt(1.0 / 120.0, 0.5);
    EXPECT_EQ(steps30, steps120);
    EXPECT_EQ(position30, position120) << "the same steps give the same motion";
    EXPECT_LT(position30.y, 2.0f);
}

TEST(Physics, BodiesFollowTheRegistry) {
    Registry registry;
    PhysicsWorld physics;
    const Entity a =
        spawnSliceable(registry, freecut::test::makeBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}), placedAt({0, 3, 0}))
            .entity;
    const Entity b =
        spawnSliceable(registry, freecut::test::makeBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}), placedAt({5, 3, 0}))
            .entity;
    physicsSystem(registry, physics, 1.0 / 60.0);
    EXPECT_EQ(physics.bodyCount(), 2u);
    registry.destroy(a);
    physicsSystem(registry, physics, 1.0 / 60.0);
    EXPECT_EQ(physics.bodyCount(), 1u) << "a destroyed entity loses its body at once";
    registry.flush();
    // A teleport (a Transform written outside physics) moves the body.
    registry.get<Transform>(b).position = {-4.0f, 10.0f, 1.0f};
    registry.get<RigidBody>(b).linearVelocity = {0.0f, 0.0f, 0.0f};
    physicsSystem(registry, physics, 1.0 / 60.0);
    EXPECT_NEAR(registry.get<Transform>(b).position.x, -4.0f, 1e-4f);
    EXPECT_GT(registry.get<Transform>(b).position.y, 9.9f);
    EXPECT_EQ(physicsSystem(registry, physics, 0.0), 0);
    EXPECT_EQ(physicsSystem(registry, physics, std::nan("")), 0);
}

TEST(Physics, BadMeshesAreRefusedWithAStatus) {
    Registry registry;
    Mesh open = freecut::test::makeBox({0, 0, 0}, {1, 1, 1});
    open.indices.resize(open.indices.size() - 3);
    EXPECT_EQ(spawnSliceable(registry, open).status, PhysicalMeshStatus::NotClosed);
    EXPECT_EQ(spawnSliceable(registry, Mesh{}).status, PhysicalMeshStatus::InvalidMesh);
    EXPECT_EQ(
        spawnSliceable(registry, freecut::test::makeBox({0, 0, 0}, {1, 1, 1}), placedAt({}, {1, 0, 0, 0}, {0, 1, 1}))
            .status,
        PhysicalMeshStatus::InvalidScale);
    const SpawnResult missing = spawnSliceableFile(registry, "/nonexistent/file.glb");
    EXPECT_NE(missing.status, PhysicalMeshStatus::Ok);
    EXPECT_NE(missing.message.find("/nonexistent/file.glb"), std::string::npos) << missing.message;
    EXPECT_EQ(registry.aliveCount(), 0u) << "nothing is created on failure";
}

}  // namespace
}  // namespace freecut::engine
