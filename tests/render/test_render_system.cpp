// The render system over a real registry: uploads follow MeshData versions,
// GPU meshes follow their entities' lifetimes, and the frame shows the scene.
#include <glm/gtc/matrix_transform.hpp>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"
#include "gl_fixture.h"
#include "primitives.h"

namespace freecut::test {
namespace {

using engine::Entity;
using engine::MeshData;
using engine::MeshRenderer;
using engine::RenderSystemState;
using engine::Transform;

class RenderSystemTest : public GlTest {
protected:
    Entity spawn(const Mesh& mesh, const glm::vec3& position, const glm::vec4& colour) {
        const Entity entity = registry.create();
        Transform& transform = registry.emplace<Transform>(entity);
        transform.position = position;
        transform.world = glm::translate(glm::mat4(1.0f), position);
        MeshData& data = registry.emplace<MeshData>(entity);
        data.mesh = std::make_shared<const Mesh>(mesh);
        data.version = engine::nextMeshVersion();
        MeshRenderer& looks = registry.emplace<MeshRenderer>(entity);
        looks.surface.baseColor = colour;
        looks.interior.baseColor = colour;
        return entity;
    }

    void frame() {
        engine::FrameSetup setup = engine::frameSetupFor(cameraFrom({0.0, 2.0, 8.0}));
        engine::renderSystem(registry, renderer(), state, setup);
    }

    engine::Registry registry;
    RenderSystemState state;
};

TEST_F(RenderSystemTest, UploadsOnlyEntitiesWhoseMeshVersionChanged) {
    const Mesh box = makeBox(glm::dvec3(-0.5), glm::dvec3(0.5));
    const Entity a = spawn(box, {-2, 0, 0}, {1, 0, 0, 1});
    const Entity b = spawn(box, {0, 0, 0}, {0, 1, 0, 1});
    const Entity c = spawn(box, {2, 0, 0}, {0, 0, 1, 1});
    frame();
    EXPECT_EQ(state.uploads, 3u);
    EXPECT_EQ(state.drawn, 3u);
    const std::uint32_t handleB = registry.get<MeshRenderer>(b).gpuMesh;
    for (int i = 0; i < 3; ++i) frame();
    EXPECT_EQ(state.uploads, 3u) << "unchanged meshes are not uploaded again";
    EXPECT_EQ(renderer().stats().uploads + renderer().stats().updates, 3u);

    MeshData& changed = registry.get<MeshData>(b);
    changed.mesh = std::make_shared<const Mesh>(makeUVSphere(0.6, 10, 12));
    changed.version = engine::nextMeshVersion();
    frame();
    EXPECT_EQ(state.uploads, 4u) << "only the changed entity";
    EXPECT_EQ(registry.get<MeshRenderer>(b).gpuMesh, handleB) << "refilled in place";
    EXPECT_EQ(registry.get<MeshRenderer>(b).uploadedVersion, changed.version);
    EXPECT_EQ(renderer().stats().updates, 1u);
    EXPECT_EQ(registry.get<MeshRenderer>(a).uploadedVersion, registry.get<MeshData>(a).version);
    EXPECT_EQ(registry.get<MeshRenderer>(c).uploadedVersion, registry.get<MeshData>(c).version);
}

TEST_F(RenderSystemTest, DestroyedEntitiesReleaseTheirGpuMeshes) {
    const Mesh box = makeBox(glm::dvec3(-0.5), glm::dvec3(0.5));
    spawn(box, {-1, 0, 0}, {1, 0, 0, 1});
    const Entity doomed = spawn(box, {1, 0, 0}, {0, 1, 0, 1});
    frame();
    ASSERT_EQ(renderer().stats().liveMeshes, 2u);
    registry.destroy(doomed);
    frame();
    EXPECT_EQ(state.releases, 1u) << "released as soon as the entity is destroyed";
    EXPECT_EQ(renderer().stats().liveMeshes, 1u);
    EXPECT_EQ(state.drawn, 1u);
    registry.flush();
    frame();
    EXPECT_EQ(state.releases, 1u);
    EXPECT_EQ(state.uploads, 2u);
}

// Undo restores a snapshot whose MeshRenderer still names a GPU mesh that
// was released (and a copied component names another entity's): both get
// their own fresh upload, and the original keeps its mesh.
TEST_F(RenderSystemTest, CopiedOrRestoredMeshRenderersGetTheirOwnGpuMesh) {
    const Entity original = spawn(makeBox(glm::dvec3(-0.5), glm::dvec3(0.5)), {0, 0, 0}, {1, 1, 1, 1});
    frame();
    const engine::EntitySnapshot snapshot = registry.snapshot(original);
    const Entity copy = registry.create();
    for (const auto& component : snapshot.components) component->emplaceInto(registry, copy);
    frame();
    EXPECT_EQ(state.uploads, 2u);
    EXPECT_NE(registry.get<MeshRenderer>(copy).gpuMesh, registry.get<MeshRenderer>(original).gpuMesh);
    EXPECT_TRUE(renderer().hasMesh(registry.get<MeshRenderer>(original).gpuMesh));

    registry.destroy(original);
    registry.destroy(copy);
    registry.flush();
    frame();
    EXPECT_EQ(renderer().stats().liveMeshes, 0u);
    const Entity restored = registry.restore(snapshot);
    frame();
    EXPECT_EQ(state.uploads, 3u);
    EXPECT_TRUE(renderer().hasMesh(registry.get<MeshRenderer>(restored).gpuMesh));
    EXPECT_EQ(state.drawn, 1u);
}

TEST_F(RenderSystemTest, FrameShowsEveryVisibleEntity) {
    const Mesh box = makeBox(glm::dvec3(-0.5), glm::dvec3(0.5));
    spawn(box, {-2, 0, 0}, {1, 0, 0, 1});
    spawn(box, {2, 0, 0}, {0, 0, 1, 1});
    const Entity hidden = spawn(box, {0, 0, 0}, {0, 1, 0, 1});
    registry.get<MeshRenderer>(hidden).visible = false;
    engine::DebugDraw debug;
    debug.line({-3, -1, 0}, {3, -1, 0}, {1, 1, 0, 1});
    engine::FrameSetup setup = engine::frameSetupFor(cameraFrom({0.0, 2.0, 8.0}));
    setup.clearColor = {0, 0, 0, 1};
    engine::renderSystem(registry, renderer(), state, setup, &debug);
    const engine::TextureImage image = window().readFramebuffer();
    EXPECT_EQ(state.drawn, 2u);
    std::size_t red = 0, green = 0, blue = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            red += dominated(pixelAt(image, x, y), 'r');
            green += dominated(pixelAt(image, x, y), 'g');
            blue += dominated(pixelAt(image, x, y), 'b');
        }
    }
    EXPECT_GT(red, 200u);
    EXPECT_GT(blue, 200u);
    EXPECT_EQ(green, 0u) << "the hidden entity is not drawn";
    EXPECT_GT(distinctColours(image), 8u);
}

}  // namespace
}  // namespace freecut::test
