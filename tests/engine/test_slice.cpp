// The slice system on live entities: a moving box (mass and momentum kept,
// pieces come to rest on the ground), eight recursive cuts of the knot asset,
// a failed cut that leaves its entity untouched, undo, the bounds test,
// non-uniform scale and tiny pieces fading out.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "engine_test_scene.h"
#include "freecut/cut/validate.h"
#include "freecut/engine/camera.h"
#include "freecut/engine/collider.h"
#include "freecut/engine/lifetime.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/scene.h"
#include "freecut/engine/slice.h"
#include "primitives.h"

namespace freecut::engine {
namespace {

/// Masses are sums of double volume integrals of pieces that tile the original exactly (to the cut's
/// rounding, 1e-9 relative in the cut tests).
constexpr double kMassRelative = 1e-8;
/// Velocities are stored as float: momentum sums agree to float rounding.
constexpr double kMomentumRelative = 1e-5;

CameraView frontCamera(glm::dvec3 target) {
    CameraView camera;
    camera.eye = target + glm::dvec3(0.0, 0.0, 4.0);
    camera.target = target;
    camera.up = {0.0, 1.0, 0.0};
    return camera;
}

Stroke lineStroke(const CameraView& camera, glm::dvec2 from, glm::dvec2 to) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    stroke.screen.camera = camera;
    stroke.screen.mode = StrokeMode::Line;
    stroke.screen.points = {from, to};
    return stroke;
}

/// A vertical screen line at horizontal pixel x, top to bottom.
Stroke verticalStroke(const CameraView& camera, double x) {
    return lineStroke(camera, {x, 20.0}, {x, 700.0});
}

const glm::vec3 kBoxPosition(0.0f, 1.5f, 0.0f);

Entity spawnMovingBox(Registry& registry, glm::vec3 scale = glm::vec3(1.0f), glm::quat rotation = {1, 0, 0, 0}) {
    SpawnDesc desc;
    desc.transform.position = kBoxPosition;
    desc.transform.rotation = rotation;
    desc.transform.scale = scale;
    desc.body.linearVelocity = {1.0f, 0.5f, -0.25f};
    desc.body.angularVelocity = {0.3f, 2.0f, -0.5f};
    const SpawnResult result =
        spawnSliceable(registry, freecut::test::makeBox({-0.5, -0.3, -0.4}, {0.5, 0.3, 0.4}, 2), desc);
    EXPECT_EQ(result.status, PhysicalMeshStatus::Ok) << result.message;
    return result.entity;
}

void expectValidPieceEntity(Registry& registry, Entity e, const std::string& label) {
    ASSERT_TRUE(registry.alive(e)) << label;
    const MeshData& data = registry.get<MeshData>(e);
    const MeshReport report = analyzeMesh(*data.mesh);
    EXPECT_TRUE(report.closed && report.manifold && report.oriented) << label;
    EXPECT_GT(report.volume, 0.0) << label;
    EXPECT_TRUE(registry.has<RigidBody>(e) && registry.has<Collider>(e)) << label << ": every piece has a body";
    EXPECT_GT(registry.get<RigidBody>(e).mass, 0.0) << label;
    const Collider& collider = registry.get<Collider>(e);
    EXPECT_GE(collider.hulls.size(), 1u) << label;
    EXPECT_LE(collider.hulls.size(), kMaxCompoundHulls) << label;
    for (const std::vector<glm::vec3>& hull : collider.hulls) {
        EXPECT_LE(hull.size(), kMaxHullPoints) << label;
        EXPECT_GE(hull.size(), 4u) << label;
    }
    EXPECT_TRUE(registry.has<Piece>(e) && registry.has<MeshRenderer>(e) && registry.has<Transform>(e)) << label;
    EXPECT_LE(glm::length(volumeCentroid(*data.mesh)), 1e-9 * (1.0 + glm::length(data.boundsMax - data.boundsMin)))
        << label << ": the piece's origin is its centre of mass";
}

void printCut(const char* scene, const SliceCut& cut) {
    std::size_t hull = 0, hulls = 0;
    for (std::size_t n : cut.hullPoints) hull += n;
    for (std::size_t n : cut.hulls) hulls += n;
    std::printf(
        "[slice %s] %zu pieces, %.2f ms (cut %.2f, spawn+hulls %.2f, bodies %.2f), cutMesh %.2f ms, %zu hulls of %zu "
        "points\n",
        scene, cut.pieces.size(), cut.totalMs, cut.cutMs, cut.spawnMs, cut.bodyMs, cut.stats.ms.total, hulls, hull);
}

TEST(Slice, MovingBoxKeepsMassAndMomentumAndPiecesComeToRest) {
    Registry registry;
    PhysicsWorld physics;
    const Entity box = spawnMovingBox(registry);
    const double mass = test::totalMass(registry);
    const glm::dvec3 momentum = test::totalMomentum(registry);

    SliceOptions noPush;
    noPush.separationSpeed = 0.0;
    const SliceReport report =
        sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 610.0), noPush, nullptr, &physics);
    ASSERT_EQ(report.strokeStatus, StrokeStatus::Ok);
    ASSERT_EQ(report.cuts.size(), 1u);
    const SliceCut& cut = report.cuts.front();
    ASSERT_TRUE(cut.cut) << cut.message;
    printCut("box", cut);
    EXPECT_EQ(cut.pieces.size(), 2u);
    EXPECT_FALSE(registry.alive(box));
    registry.flush();
    EXPECT_FALSE(registry.valid(box));
    for (Entity piece : cut.pieces) {
        expectValidPieceEntity(registry, piece, "box piece");
        EXPECT_EQ(registry.get<Piece>(piece).parent, box);
        EXPECT_EQ(registry.get<Piece>(piece).generation, 1u);
        EXPECT_TRUE(registry.has<Sliceable>(piece)) << "pieces can be cut again";
        EXPECT_EQ(registry.get<RigidBody>(piece).angularVelocity, glm::vec3(0.3f, 2.0f, -0.5f));
    }
    EXPECT_NEAR(test::totalMass(registry), mass, kMassRelative * mass);
    const glm::dvec3 after = test::totalMomentum(registry);
    EXPECT_LE(glm::distance(after, momentum), kMomentumRelative * glm::length(momentum))
        << "momentum before the separating impulse";
    EXPECT_EQ(physics.bodyCount(), 2u) << "the bodies were made in the slice step";

    // The pieces, still moving and spinning as the box did, fall and rest on the ground within 5 s.
    for (int frame = 0; frame < 300; ++frame) physicsSystem(registry, physics, 1.0 / 60.0);
    for (Entity piece : cut.pieces) {
        const double size = test::worldSize(registry, piece);
        const double lowest = test::lowestWorldY(registry, piece);
        EXPECT_GE(lowest, -0.01 * size) << "sank into the ground";
        EXPECT_LE(lowest, 0.05 * size) << "not resting on the ground";
        const RigidBody& body = registry.get<RigidBody>(piece);
        EXPECT_TRUE(body.sleeping || glm::length(body.linearVelocity) < 0.05f) << "still moving after 5 s";
    }
}

TEST(Slice, SeparatingImpulsePushesPiecesApartAlongTheSurfaceNormal) {
    Registry registry;
    spawnMovingBox(registry);
    SliceOptions options;
    options.separationSpeed = 2.0;
    const SliceReport report =
        sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 640.0), options);
    ASSERT_EQ(report.cutCount(), 1u);
    const std::vector<Entity>& pieces = report.cuts.front().pieces;
    ASSERT_EQ(pieces.size(), 2u);
    // The vertical stroke's surface is (almost) the plane x = 0: pieces move apart along x.
    const Transform& left = registry.get<Transform>(pieces[0]);
    const Transform& right = registry.get<Transform>(pieces[1]);
    const float side = left.position.x < right.position.x ? 1.0f : -1.0f;
    const float leftPush = registry.get<RigidBody>(pieces[0]).linearVelocity.x;
    const float rightPush = registry.get<RigidBody>(pieces[1]).linearVelocity.x;
    EXPECT_GT(side * (rightPush - leftPush), 3.0f) << "about 2 m/s each, away from each other";
}

TEST(Slice, EightRecursiveCutsOfTheKnotKeepEveryPieceValidAndTheMass) {
    const std::string path = std::string(FREECUT_ASSETS_DIR) + "/knot.glb";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    Registry registry;
    PhysicsWorld physics;
    SpawnDesc desc;
    desc.transform.position = {0.0f, 1.0f, 0.0f};
    desc.transform.rotation = glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
    const SpawnResult knot = spawnSliceableFile(registry, path, desc);
    ASSERT_EQ(knot.status, PhysicalMeshStatus::Ok) << knot.message;
    const double mass = test::totalMass(registry);
    CameraView camera = frontCamera({0.0, 1.0, 0.0});
    camera.eye = {0.4, 1.6, 2.4};
    std::size_t entitiesCut = 0;
    for (int k = 0; k < 8; ++k) {
        const double angle = std::numbers::pi * (k + 0.37) / 8.0;
        const glm::dvec2 centre(640.0 + 9.0 * k - 30.0, 360.0 - 7.0 * k + 20.0);
        const glm::dvec2 half = 380.0 * glm::dvec2(std::cos(angle), std::sin(angle));
        const SliceReport report =
            sliceSystem(registry, lineStroke(camera, centre - half, centre + half), {}, nullptr, &physics);
        registry.flush();
        ASSERT_EQ(report.strokeStatus, StrokeStatus::Ok);
        for (const SliceCut& cut : report.cuts) {
            if (!cut.cut) {
                EXPECT_TRUE(registry.alive(cut.original)) << "a failed cut keeps its entity: " << cut.message;
                continue;
            }
            ++entitiesCut;
            if (entitiesCut <= 3) printCut("knot", cut);
            for (Entity piece : cut.pieces) expectValidPieceEntity(registry, piece, "knot stroke " + std::to_string(k));
        }
        EXPECT_NEAR(test::totalMass(registry), mass, kMassRelative * mass) << "after stroke " << k;
    }
    std::size_t pieces = 0, maxGeneration = 0;
    registry.each<Piece, RigidBody>([&](Entity, const Piece& piece, const RigidBody&) {
        ++pieces;
        maxGeneration = std::max<std::size_t>(maxGeneration, piece.generation);
    });
    std::printf("[slice knot] 8 strokes: %zu entity cuts, %zu pieces, deepest generation %zu, %zu bodies\n",
                entitiesCut, pieces, maxGeneration, physics.bodyCount());
    EXPECT_GE(entitiesCut, 8u);
    EXPECT_GE(maxGeneration, 3u) << "pieces of pieces were cut";
    EXPECT_EQ(physics.bodyCount(), pieces) << "every piece has a Bullet body";
}

TEST(Slice, AFailedCutLeavesTheEntityUntouchedAndSaysWhy) {
    Registry registry;
    const Entity box = spawnMovingBox(registry);
    const MeshData data = registry.get<MeshData>(box);
    const Transform transform = registry.get<Transform>(box);
    // Ends at the middle of the box's silhouette: an open path.
    const SliceReport report =
        sliceSystem(registry, lineStroke(frontCamera(glm::dvec3(kBoxPosition)), {300, 360}, {640, 365}));
    ASSERT_EQ(report.cuts.size(), 1u);
    const SliceCut& cut = report.cuts.front();
    EXPECT_FALSE(cut.cut);
    EXPECT_EQ(cut.cutStatus, CutStatus::EndsInsideMesh);
    EXPECT_FALSE(cut.message.empty());
    EXPECT_TRUE(cut.pieces.empty());
    registry.flush();
    ASSERT_TRUE(registry.alive(box));
    EXPECT_EQ(registry.get<MeshData>(box).mesh, data.mesh);
    EXPECT_EQ(registry.get<MeshData>(box).version, data.version);
    EXPECT_EQ(registry.get<Transform>(box).position, transform.position);
    EXPECT_EQ(registry.aliveCount(), 1u);
    // A stroke that makes no surface is reported, nothing is tried.
    const SliceReport bad = sliceSystem(registry, lineStroke(frontCamera(glm::dvec3(kBoxPosition)), {5, 5}, {5, 5}));
    EXPECT_NE(bad.strokeStatus, StrokeStatus::Ok);
    EXPECT_FALSE(bad.message.empty());
}

TEST(Slice, UndoRestoresTheReplacedEntities) {
    Registry registry;
    PhysicsWorld physics;
    const Entity box = spawnMovingBox(registry);
    physicsSystem(registry, physics, 1.0 / 60.0);
    const MeshData data = registry.get<MeshData>(box);
    const Transform transform = registry.get<Transform>(box);
    const RigidBody body = registry.get<RigidBody>(box);
    SliceHistory history;
    const SliceReport report =
        sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 650.0), {}, &history, &physics);
    ASSERT_EQ(report.cutCount(), 1u);
    ASSERT_EQ(history.records.size(), 1u);
    registry.flush();

    const std::vector<Entity> restored = undoLastSlice(registry, history);
    registry.flush();
    ASSERT_EQ(restored.size(), 1u);
    EXPECT_TRUE(history.records.empty());
    for (Entity piece : report.cuts.front().pieces) EXPECT_FALSE(registry.valid(piece)) << "pieces are gone";
    const Entity e = restored.front();
    EXPECT_EQ(registry.aliveCount(), 1u);
    EXPECT_EQ(registry.get<MeshData>(e).mesh, data.mesh) << "the very same mesh";
    EXPECT_EQ(registry.get<MeshData>(e).version, data.version);
    EXPECT_EQ(registry.get<Transform>(e).position, transform.position);
    EXPECT_EQ(registry.get<Transform>(e).rotation, transform.rotation);
    EXPECT_EQ(registry.get<RigidBody>(e).mass, body.mass);
    EXPECT_EQ(registry.get<RigidBody>(e).linearVelocity, body.linearVelocity);
    EXPECT_EQ(registry.get<RigidBody>(e).bodyId, 0u) << "physics makes a new body";
    EXPECT_TRUE(registry.has<Sliceable>(e));
    EXPECT_FALSE(registry.has<Piece>(e));
    physicsSystem(registry, physics, 1.0 / 60.0);
    EXPECT_EQ(physics.bodyCount(), 1u);
    EXPECT_TRUE(undoLastSlice(registry, history).empty()) << "nothing left to undo";
}

TEST(Slice, PiecesOfPiecesCountGenerationsAndUndoGoesBackStepByStep) {
    Registry registry;
    const Entity box = spawnMovingBox(registry);
    const CameraView camera = frontCamera(glm::dvec3(kBoxPosition));
    SliceHistory history;
    // Off the view centre: a cap in the plane x = 0 through the eye (x = 0 too) is seen exactly edge-on, and
    // the cutter then reports EndsInsideMesh for the second stroke (a modules/cut limitation, reported).
    const SliceReport first = sliceSystem(registry, verticalStroke(camera, 650.0), {}, &history);
    registry.flush();
    ASSERT_EQ(first.cutCount(), 1u);
    // A horizontal stroke across both halves cuts each of them again.
    const SliceReport second = sliceSystem(registry, lineStroke(camera, {300, 350}, {980, 352}), {}, &history);
    registry.flush();
    for (const SliceCut& cut : second.cuts) EXPECT_TRUE(cut.cut) << cut.message;
    ASSERT_EQ(second.cutCount(), 2u) << second.cuts.size() << " crossed, " << second.missed << " missed, "
                                     << second.outsideBounds << " outside";
    for (const SliceCut& cut : second.cuts) {
        for (Entity piece : cut.pieces) {
            EXPECT_EQ(registry.get<Piece>(piece).generation, 2u);
            EXPECT_EQ(registry.get<Piece>(piece).parent, cut.original);
        }
    }
    EXPECT_EQ(registry.aliveCount(), 4u);
    EXPECT_EQ(undoLastSlice(registry, history).size(), 2u);
    registry.flush();
    EXPECT_EQ(registry.aliveCount(), 2u);
    registry.each<Piece>([](Entity, const Piece& piece) { EXPECT_EQ(piece.generation, 1u); });
    EXPECT_EQ(undoLastSlice(registry, history).size(), 1u);
    registry.flush();
    EXPECT_EQ(registry.aliveCount(), 1u);
    EXPECT_TRUE(registry.entitiesWith<Piece>().empty()) << "back to the original box (new id)";
    EXPECT_FALSE(registry.valid(box));
}

// A scene's mesh is prepared for cutting when spawned; a cut's pieces only
// when a stroke first reaches them (their spawn skips the cutting topology).
TEST(Slice, PiecesArePreparedWhenAStrokeFirstReachesThem) {
    Registry registry;
    const Entity box = spawnMovingBox(registry);
    EXPECT_NE(registry.get<MeshData>(box).prepared, nullptr);
    const CameraView camera = frontCamera(glm::dvec3(kBoxPosition));
    const SliceReport first = sliceSystem(registry, verticalStroke(camera, 650.0), {});
    registry.flush();
    ASSERT_EQ(first.cutCount(), 1u);
    ASSERT_EQ(first.cuts[0].pieces.size(), 2u);
    for (Entity piece : first.cuts[0].pieces) EXPECT_EQ(registry.get<MeshData>(piece).prepared, nullptr);
    EXPECT_EQ(first.cuts[0].prepareMs, 0.0) << "the box was prepared at spawn";
    // Across both halves: each is prepared, then cut into valid pieces.
    const SliceReport second = sliceSystem(registry, lineStroke(camera, {300, 350}, {980, 352}), {});
    registry.flush();
    ASSERT_EQ(second.cutCount(), 2u);
    for (const SliceCut& cut : second.cuts) {
        EXPECT_GT(cut.prepareMs, 0.0);
        for (Entity piece : cut.pieces) expectValidPieceEntity(registry, piece, "second-generation piece");
    }
}

TEST(Slice, TheBoundsTestSkipsFarEntitiesAndNeverMissesATouchingOne) {
    Registry registry;
    spawnMovingBox(registry);
    SpawnDesc far;
    far.transform.position = {30.0f, 1.5f, 0.0f};
    ASSERT_EQ(spawnSliceable(registry, freecut::test::makeBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}), far).status,
              PhysicalMeshStatus::Ok);
    const SliceReport report = sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 640.0));
    EXPECT_EQ(report.sliceables, 2u);
    EXPECT_EQ(report.outsideBounds, 1u);
    EXPECT_EQ(report.cutCount(), 1u);

    // Boxes around points of the surface must always pass, for both kinds of surface.
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Stroke stroke = lineStroke(frontCamera({0, 0, 0}), {100, 600}, {1100, 150});
        stroke.screen.camera.projection = projection;
        stroke.screen.mode = StrokeMode::Freeform;
        stroke.screen.points = {{100, 600}, {400, 100}, {800, 500}, {1100, 150}};
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        for (int i = 0; i <= 50; ++i) {
            const glm::dvec3 p = surface.surface.point(i / 50.0, 2.0 + 0.05 * i);
            EXPECT_TRUE(surfaceMayTouchBox(surface.surface, p - 1e-3, p + 1e-3)) << i;
        }
        EXPECT_FALSE(surfaceMayTouchBox(surface.surface, {50.0, 50.0, -3.0}, {51.0, 51.0, -2.0}));
    }
}

TEST(Slice, NonUniformlyScaledEntitiesKeepTheirMass) {
    Registry registry;
    spawnMovingBox(registry, {2.0f, 0.5f, 1.5f}, glm::angleAxis(0.5f, glm::normalize(glm::vec3(1, 1, 0))));
    const double mass = test::totalMass(registry);
    const SliceReport report = sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 600.0));
    ASSERT_EQ(report.cutCount(), 1u) << (report.cuts.empty() ? "" : report.cuts.front().message);
    registry.flush();
    EXPECT_NEAR(test::totalMass(registry), mass, kMassRelative * mass);
    for (Entity piece : report.cuts.front().pieces) {
        expectValidPieceEntity(registry, piece, "scaled piece");
        EXPECT_EQ(registry.get<Transform>(piece).scale, glm::vec3(2.0f, 0.5f, 1.5f));
    }
}

TEST(Slice, EntitiesWithoutABodyGivePiecesWithoutABody) {
    Registry registry;
    SpawnDesc desc;
    desc.transform.position = kBoxPosition;
    desc.withBody = false;
    const Entity box =
        spawnSliceable(registry, freecut::test::makeBox({-0.5, -0.3, -0.4}, {0.5, 0.3, 0.4}), desc).entity;
    ASSERT_TRUE(registry.alive(box));
    EXPECT_FALSE(registry.has<RigidBody>(box));
    const SliceReport report = sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 640.0));
    ASSERT_EQ(report.cutCount(), 1u);
    for (Entity piece : report.cuts.front().pieces) {
        EXPECT_FALSE(registry.has<RigidBody>(piece) || registry.has<Collider>(piece));
        EXPECT_TRUE(registry.has<Sliceable>(piece) && registry.has<MeshData>(piece) && registry.has<Piece>(piece));
    }
}

TEST(Slice, PiecesBelowTheMinimumVolumeFadeOutAndDespawn) {
    Registry registry;
    const Entity box = spawnMovingBox(registry);
    registry.get<Sliceable>(box).minPieceVolume = 0.05;  // the box is 0.48 m^3; the sliver below is ~0.02
    registry.get<Sliceable>(box).fadeSeconds = 1.0f;
    const SliceReport report = sliceSystem(registry, verticalStroke(frontCamera(glm::dvec3(kBoxPosition)), 738.0));
    ASSERT_EQ(report.cutCount(), 1u);
    registry.flush();
    Entity sliver = kNullEntity, kept = kNullEntity;
    for (Entity piece : report.cuts.front().pieces) (registry.has<FadeOut>(piece) ? sliver : kept) = piece;
    ASSERT_TRUE(registry.valid(sliver) && registry.valid(kept));
    EXPECT_FALSE(registry.has<Sliceable>(sliver)) << "a fading piece is not cut again";
    EXPECT_TRUE(registry.has<Sliceable>(kept));
    EXPECT_EQ(lifetimeSystem(registry, 0.5), 0);
    EXPECT_NEAR(registry.get<MeshRenderer>(sliver).opacity, 0.5f, 1e-6f);
    EXPECT_EQ(registry.get<MeshRenderer>(kept).opacity, 1.0f);
    EXPECT_EQ(lifetimeSystem(registry, 0.6), 1);
    registry.flush();
    EXPECT_FALSE(registry.valid(sliver));
    EXPECT_TRUE(registry.alive(kept));
}

}  // namespace
}  // namespace freecut::engine
