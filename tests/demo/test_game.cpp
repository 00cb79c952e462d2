// The demo's game logic without a window: the arena, strokes through the
// input path, edit-before-cut, undo and toss.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes

#include "freecut/engine/camera.h"
#include "export_pieces.h"
#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "game.h"
#include "test_support.h"

namespace freecut::demo {
namespace {

using engine::InputState;
using engine::MouseButton;

class GameTest : public ::testing::Test {
protected:
    void SetUp() override {
        game.assetsDir = FREECUT_ASSETS_DIR;
        resetGame(game);
        ASSERT_TRUE(game.warnings.empty()) << game.warnings.front();
    }

    /// One frame of input: the cursor at `cursor`, the left button as given, maybe a key.
    void frame(const glm::dvec2& cursor, bool leftDown, int key = -1) {
        engine::beginInputFrame(input);
        input.cursor = cursor;
        input.buttons[static_cast<std::size_t>(MouseButton::Left)] = leftDown;
        if (key >= 0) input.keys[static_cast<std::size_t>(key)] = true;
        handleInput(game, input);
        if (key >= 0) input.keys[static_cast<std::size_t>(key)] = false;
        stepGame(game, 1.0 / 60.0);
    }

    /// A left-drag through `points`, released at the last.
    void drag(const std::vector<glm::dvec2>& points) {
        for (const glm::dvec2& p : points) frame(p, true);
        frame(points.back(), false);
    }

    std::size_t sliceables() { return game.registry.entitiesWith<engine::Sliceable>().size(); }

    Game game;
    InputState input;
};

const std::vector<glm::dvec2> kAcrossTheMiddle = {{80, 360}, {400, 360}, {640, 360}, {900, 360}, {1200, 360}};

TEST_F(GameTest, ArenaHasTheSixObjectsOnATable) {
    EXPECT_EQ(sliceables(), 6u);
    EXPECT_EQ(game.registry.aliveCount(), 8u) << "ground and table too";
}

TEST_F(GameTest, AStrokeAcrossTheMiddleOfTheDefaultViewCuts) {
    drag(kAcrossTheMiddle);
    ASSERT_TRUE(game.lastCut.has_value());
    EXPECT_GE(game.lastCut->report.cutCount(), 1u);
    EXPECT_GE(pieceCount(game), 2u);
    EXPECT_FALSE(game.lastCut->preview.loops.empty()) << "the cut polylines shown by the debug view";
    EXPECT_TRUE(undoCut(game));
    stepGame(game, 1.0 / 60.0);
    EXPECT_EQ(pieceCount(game), 0u);
    EXPECT_EQ(sliceables(), 6u);
    EXPECT_FALSE(undoCut(game)) << "nothing left to undo";
}

TEST_F(GameTest, AClickSelectsThePieceUnderTheCursorAndExportsIt) {
    drag(kAcrossTheMiddle);
    ASSERT_GE(pieceCount(game), 2u);
    // A piece's own centroid, seen from the camera, lies on that piece or on
    // one in front of it: the click picks a piece, and an empty sky picks nothing.
    engine::Entity target = engine::kNullEntity;
    game.registry.each<engine::Piece, engine::Transform>(
        [&](engine::Entity e, const engine::Piece&, const engine::Transform&) { target = e; });
    ASSERT_TRUE(game.registry.alive(target));
    const glm::dvec3 centre(game.registry.get<engine::Transform>(target).world[3]);
    const glm::dvec2 pixel(engine::worldToPixel(gameCamera(game), centre));
    frame(pixel, true);
    frame(pixel, false);
    ASSERT_TRUE(game.registry.alive(game.selected)) << "a click is no stroke: it selects";
    EXPECT_NE(game.registry.tryGet<engine::MeshData>(game.selected), nullptr);
    frame({640.0, 5.0}, true);
    frame({640.0, 5.0}, false);
    EXPECT_FALSE(game.registry.alive(game.selected)) << "the sky above the arena";

    frame(pixel, true);
    frame(pixel, false);
    ASSERT_TRUE(game.registry.alive(game.selected));
    const auto path = test::scratchDir() / "selected.glb";
    const ExportOutcome one = exportEntity(game.registry, game.selected, path.string());
    ASSERT_TRUE(one.ok) << one.error;
    EXPECT_EQ(one.pieces, 1u);
    const gltf::ReadNodesResult read = gltf::readGltfNodes(path.string());
    ASSERT_TRUE(read.ok) << read.error;
    ASSERT_EQ(read.nodes.size(), 1u);
    EXPECT_TRUE(isClosed(read.nodes[0].mesh));
    EXPECT_FALSE(exportEntity(game.registry, engine::kNullEntity, path.string()).ok) << "nothing selected";
}

TEST_F(GameTest, EditBeforeCutWaitsForEnterAndUsesTheDraggedCurve) {
    game.settings.editBeforeCut = true;
    drag(kAcrossTheMiddle);
    ASSERT_TRUE(game.edit.has_value());
    EXPECT_EQ(game.entitiesCut, 0u) << "nothing is cut before Enter";
    ASSERT_TRUE(game.livePreview.has_value());
    EXPECT_GT(game.livePreview->objectsTouched, 0u);

    // Drag the first control point 40 pixels up.
    const engine::CameraView camera = gameCamera(game);
    const glm::dvec3 before = game.edit->surface.curve.control.front();
    const glm::dvec2 grab(engine::worldToPixel(camera, before));
    frame(grab, true);
    EXPECT_EQ(game.edit->dragged, 0);
    frame(grab + glm::dvec2(0, -40), true);
    frame(grab + glm::dvec2(0, -40), false);
    const glm::dvec3 moved = game.edit->surface.curve.control.front();
    EXPECT_NEAR(engine::worldToPixel(camera, moved).y, grab.y - 40.0, 1e-6);
    EXPECT_NEAR(engine::worldToPixel(camera, moved).x, grab.x, 1e-6);
    EXPECT_EQ(game.edit->dragged, -1);

    frame(grab, false, GLFW_KEY_ENTER);
    EXPECT_FALSE(game.edit.has_value());
    EXPECT_GE(game.entitiesCut, 1u);
    ASSERT_TRUE(game.lastCut.has_value());
    EXPECT_EQ(game.lastCut->surface.curve.control.front(), moved) << "the edited curve cut";
}

TEST_F(GameTest, EscapeDropsAnEditedStroke) {
    game.settings.editBeforeCut = true;
    drag(kAcrossTheMiddle);
    ASSERT_TRUE(game.edit.has_value());
    frame({10, 10}, false, GLFW_KEY_ESCAPE);
    EXPECT_FALSE(game.edit.has_value());
    EXPECT_EQ(game.entitiesCut, 0u);
}

TEST_F(GameTest, TossThrowsTheDynamicBodiesUp) {
    tossObjects(game);
    std::size_t thrown = 0;
    game.registry.each<engine::RigidBody>([&](engine::Entity, const engine::RigidBody& body) {
        if (body.mass > 0.0) {
            EXPECT_GT(body.linearVelocity.y, 0.0f);
            ++thrown;
        } else {
            EXPECT_EQ(body.linearVelocity.y, 0.0f) << "the table stays";
        }
    });
    EXPECT_EQ(thrown, 6u);
}

}  // namespace
}  // namespace freecut::demo
