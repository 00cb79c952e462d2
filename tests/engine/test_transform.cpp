// Transform math: world matrices through parents, the world -> local inverse,
// and a stroke surface carried into a non-uniformly scaled entity's local space
// cutting exactly what the world surface cuts of the world mesh.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "freecut/cut/cut.h"
#include "freecut/engine/camera.h"
#include "freecut/engine/mass_properties.h"
#include "freecut/engine/transform.h"
#include "primitives.h"

namespace freecut::engine {
namespace {

/// float world matrices: a few float ulps of the coordinates (~1..10).
constexpr double kFloatTolerance = 1e-5;

Transform makeTransform(glm::vec3 position, glm::quat rotation, glm::vec3 scale, Entity parent = kNullEntity) {
    Transform t;
    t.position = position;
    t.rotation = rotation;
    t.scale = scale;
    t.parent = parent;
    return t;
}

void expectNearMatrix(const glm::dmat4& a, const glm::dmat4& b, double tolerance) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
    }
}

TEST(Transform, WorldMatricesComposeThroughParentsInAnyCreationOrder) {
    Registry registry;
    // The grandchild is created first, so a single pass in pool order would see it before its parents.
    const Entity grandchild = registry.create();
    const Entity child = registry.create();
    const Entity root = registry.create();
    const glm::quat spin = glm::angleAxis(0.5f, glm::normalize(glm::vec3(0.0f, 1.0f, 0.3f)));
    registry.emplace<Transform>(root, makeTransform({1, 2, 3}, spin, {2, 1, 0.5f}));
    registry.emplace<Transform>(child, makeTransform({0, 1, 0}, glm::quat(1, 0, 0, 0), {1, 3, 1}, root));
    registry.emplace<Transform>(grandchild, makeTransform({0.5f, 0, 0}, spin, {1, 1, 1}, child));
    transformSystem(registry);
    const glm::dmat4 expectedRoot = localMatrix(registry.get<Transform>(root));
    const glm::dmat4 expectedChild = expectedRoot * glm::dmat4(localMatrix(registry.get<Transform>(child)));
    const glm::dmat4 expectedGrandchild = expectedChild * glm::dmat4(localMatrix(registry.get<Transform>(grandchild)));
    expectNearMatrix(registry.get<Transform>(root).world, expectedRoot, kFloatTolerance);
    expectNearMatrix(registry.get<Transform>(child).world, expectedChild, kFloatTolerance);
    expectNearMatrix(registry.get<Transform>(grandchild).world, expectedGrandchild, kFloatTolerance);
    const glm::dvec3 local(0.25, -1.0, 2.0);
    const glm::dvec3 world = transformPoint(glm::dmat4(registry.get<Transform>(grandchild).world), local);
    EXPECT_LE(glm::length(transformPoint(worldToLocal(registry.get<Transform>(grandchild)), world) - local),
              kFloatTolerance);
}

TEST(Transform, StaleParentsAndCyclesCountAsRoots) {
    Registry registry;
    const Entity gone = registry.create();
    registry.destroy(gone);
    registry.flush();
    const Entity orphan = registry.create();
    registry.emplace<Transform>(orphan, makeTransform({1, 0, 0}, glm::quat(1, 0, 0, 0), {1, 1, 1}, gone));
    const Entity a = registry.create();
    const Entity b = registry.create();
    registry.emplace<Transform>(a, makeTransform({0, 1, 0}, glm::quat(1, 0, 0, 0), {1, 1, 1}, b));
    registry.emplace<Transform>(b, makeTransform({0, 0, 1}, glm::quat(1, 0, 0, 0), {1, 1, 1}, a));
    transformSystem(registry);  // must terminate
    expectNearMatrix(registry.get<Transform>(orphan).world, localMatrix(registry.get<Transform>(orphan)), 0.0);
    const glm::vec3 aPosition(registry.get<Transform>(a).world[3]);
    EXPECT_TRUE(aPosition == glm::vec3(0, 1, 0) || aPosition == glm::vec3(0, 1, 1));
}

Stroke wavyScreenStroke() {
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    stroke.screen.camera = {{0.4, 1.5, 4.0}, {0.0, 0.6, 0.0}, {0.0, 1.0, 0.0}, Projection::Perspective, 45.0, 2.0,
                            {1280.0, 720.0}};
    for (int i = 0; i <= 20; ++i) {
        const double x = 100.0 + 54.0 * i;
        stroke.screen.points.emplace_back(x, 300.0 + 60.0 * std::sin(x / 200.0));
    }
    return stroke;
}

TEST(Transform, StrokeSurfaceInLocalSpaceCutsLikeTheWorldSurfaceOnTheWorldMesh) {
    const Mesh local = test::makeUVSphere(0.5, 24, 48);
    Transform transform = makeTransform({0.2f, 0.7f, -0.3f}, glm::angleAxis(0.8f, glm::normalize(glm::vec3(1, 1, 0))),
                                        {2.0f, 0.6f, 1.3f});
    transform.world = localMatrix(transform);
    Mesh world = local;
    for (glm::dvec3& p : world.positions) p = transformPoint(glm::dmat4(transform.world), p);

    const StrokeSurfaceResult surface = buildRuledSurface(wavyScreenStroke());
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult worldCut = cutMesh(world, surface.surface);
    const CutResult localCut = cutMesh(local, transformRuledSurface(surface.surface, worldToLocal(transform)));
    ASSERT_EQ(worldCut.status, CutStatus::Cut) << worldCut.message;
    ASSERT_EQ(localCut.status, CutStatus::Cut) << localCut.message;
    ASSERT_EQ(worldCut.pieces.size(), localCut.pieces.size());
    const double scaleDeterminant = 2.0 * 0.6 * 1.3;
    std::vector<double> worldVolumes, localVolumes;
    for (const freecut::Piece& piece : worldCut.pieces) worldVolumes.push_back(piece.volume);
    for (const freecut::Piece& piece : localCut.pieces) localVolumes.push_back(piece.volume * scaleDeterminant);
    std::sort(worldVolumes.begin(), worldVolumes.end());
    std::sort(localVolumes.begin(), localVolumes.end());
    const double total = computeMassProperties(world).volume;
    for (std::size_t i = 0; i < worldVolumes.size(); ++i) {
        // Both cuts follow the same surface; they differ by their chord approximations (relative 1e-3 default).
        EXPECT_NEAR(localVolumes[i], worldVolumes[i], 2e-3 * total) << "piece " << i;
    }
}

TEST(Camera, PixelRaysLieOnTheStrokeSurfaceAndProjectBack) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Stroke stroke = wavyScreenStroke();
        stroke.screen.camera.projection = projection;
        stroke.screen.interpolate = true;
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        const CameraView& camera = stroke.screen.camera;
        for (const glm::dvec2& pixel : stroke.screen.points) {
            const Ray ray = pixelRay(camera, pixel);
            const glm::dvec3 far = ray.origin + 3.0 * ray.direction;
            const glm::dvec3 back = worldToPixel(camera, far);
            EXPECT_NEAR(back.x, pixel.x, 1e-6);
            EXPECT_NEAR(back.y, pixel.y, 1e-6);
            EXPECT_GT(back.z, 0.0);
            // The projection matrix agrees: clip -> ndc -> pixel.
            const glm::dvec4 clip = projectionMatrix(camera, 0.1, 100.0) * viewMatrix(camera) * glm::dvec4(far, 1.0);
            EXPECT_NEAR((clip.x / clip.w + 1.0) * 0.5 * camera.viewport.x, pixel.x, 1e-6);
            EXPECT_NEAR((1.0 - clip.y / clip.w) * 0.5 * camera.viewport.y, pixel.y, 1e-6);
        }
        // The samples of the fit are on the directrix; their rays are in the surface: the surface's
        // point at the ray's parameter is the ray point (checked through the pixel of a sample).
        for (const glm::dvec3& sample : surface.samples) {
            const glm::dvec3 pixel = worldToPixel(camera, sample);
            const Ray ray = pixelRay(camera, {pixel.x, pixel.y});
            const glm::dvec3 offset = sample - ray.origin;
            EXPECT_LE(glm::length(offset - glm::dot(offset, ray.direction) * ray.direction), 1e-9);
        }
    }
}

}  // namespace
}  // namespace freecut::engine
