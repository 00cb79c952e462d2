// The GL renderer under Xvfb + Mesa: frames are read back and their pixels checked.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "freecut/cut/cut.h"
#include "gl_fixture.h"
#include "primitives.h"
#include "test_support.h"

namespace freecut::test {
namespace {

using engine::DebugDraw;
using engine::FrameSetup;
using engine::MeshRenderer;
using engine::TextureImage;

constexpr glm::vec4 kGreen{0.05f, 0.8f, 0.05f, 1.0f};
constexpr glm::vec4 kRed{0.9f, 0.05f, 0.05f, 1.0f};
constexpr glm::vec4 kBlack{0.0f, 0.0f, 0.0f, 1.0f};

MeshRenderer looks(const glm::vec4& surface, const glm::vec4& interior, float opacity = 1.0f) {
    MeshRenderer renderer;
    renderer.surface.baseColor = surface;
    renderer.interior.baseColor = interior;
    renderer.opacity = opacity;
    return renderer;
}

FrameSetup frameOnBlack(const Camera& camera) {
    FrameSetup frame = engine::frameSetupFor(camera);
    frame.clearColor = kBlack;
    return frame;
}

TEST_F(GlTest, SmokeFrameOfTwoMaterialMeshAndDebugDrawIsNotOneColour) {
    Mesh box = makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 4);
    box.materials.assign(box.triangleCount(), MaterialSlot::Surface);
    for (std::size_t t = 0; t < box.triangleCount() / 2; ++t) box.materials[t] = MaterialSlot::Interior;
    const std::uint32_t gpu = renderer().uploadMesh(box);
    ASSERT_NE(gpu, 0u);

    const glm::mat4 world = glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0.3f, 1.0f, 0.1f));
    DebugDraw debug;
    debug.line({-2, -1.2f, 0}, {2, -1.2f, 0}, {1, 1, 0, 1});
    debug.polyline({{-1.5f, 1.3f, 0}, {0, 1.6f, 0}, {1.5f, 1.3f, 0}}, {0, 1, 1, 1});
    debug.point({0, 0, 1.5f}, {1, 0, 1, 1}, 10.0f);
    debug.triangle({-2, -2, 1}, {2, -2, 1}, {0, 0, 1}, {0.2f, 0.4f, 1.0f, 0.4f});
    debug.screenPolyline({{20, 20}, {300, 40}, {300, 220}}, {1, 1, 1, 1});

    renderer().beginFrame(engine::frameSetupFor(cameraFrom({0.0, 1.5, 5.0})));
    renderer().drawMesh(gpu, world, looks(kGreen, kRed));
    renderer().drawDebug(debug);
    renderer().endFrame();
    const TextureImage frame = window().readFramebuffer();

    ASSERT_EQ(frame.width, kWidth);
    ASSERT_EQ(frame.height, kHeight);
    EXPECT_TRUE(engine::writePng((scratchDir() / "render_smoke.png").string(), frame).ok);  // to look at
    EXPECT_GT(distinctColours(frame), 10u) << "lit faces, two materials, background and overlays";
    EXPECT_EQ(renderer().stats().drawCalls, 1u + 2u + 4u)
        << "the shadow map; two material slots; lines, points, triangles, screen lines";
    EXPECT_EQ(renderer().stats().triangles, box.triangleCount());
    std::size_t green = 0;
    std::size_t red = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            green += dominated(pixelAt(frame, x, y), 'g');
            red += dominated(pixelAt(frame, x, y), 'r');
        }
    }
    EXPECT_GT(green, 500u) << "surface material visible";
    EXPECT_GT(red, 500u) << "interior material visible";
}

// A real cut: the box is cut by the plane x = 0 and the piece on the x < 0
// side is looked at from +x, straight at its cap.
TEST_F(GlTest, CutPieceInteriorSlotRendersInInteriorColourAtKnownPixel) {
    const Mesh box = makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 3);
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.curve = {{0.0, -3.0, 3.0}, {0.0, 3.0, 3.0}};
    stroke.world.direction = {0.0, 0.0, -1.0};
    stroke.world.mode = StrokeMode::Line;
    const CutResult cut = cutMesh(box, stroke);
    ASSERT_EQ(cut.status, CutStatus::Cut) << cut.message;
    ASSERT_EQ(cut.pieces.size(), 2u);
    const Piece& left = cut.pieces[0].centroid.x < 0.0 ? cut.pieces[0] : cut.pieces[1];
    ASSERT_GT(left.capTriangles, 0u);
    const std::uint32_t gpu = renderer().uploadMesh(left.mesh);

    const auto centreOf = [&](const glm::dvec3& eye) {
        renderer().beginFrame(frameOnBlack(cameraFrom(eye)));
        renderer().drawMesh(gpu, glm::mat4(1.0f), looks(kGreen, kRed));
        renderer().endFrame();
        const TextureImage frame = window().readFramebuffer();
        return std::make_pair(pixelAt(frame, kWidth / 2, kHeight / 2), pixelAt(frame, 2, 2));
    };
    const auto [capSide, capCorner] = centreOf({5.0, 0.0, 0.0});
    EXPECT_TRUE(dominated(capSide, 'r')) << "cap " << capSide.r << "," << capSide.g << "," << capSide.b;
    EXPECT_EQ(capCorner.r + capCorner.g + capCorner.b, 0) << "background outside the piece";
    const auto [outerSide, outerCorner] = centreOf({-5.0, 0.0, 0.0});
    EXPECT_TRUE(dominated(outerSide, 'g')) << "surface " << outerSide.r << "," << outerSide.g << "," << outerSide.b;
}

// What the renderer draws at a world point lands on the pixel camera.h (the
// cutter's mapping) gives for it.
TEST_F(GlTest, DebugPointLandsOnTheCameraPixelOfItsWorldPosition) {
    const Camera camera = cameraFrom({1.0, 2.0, 6.0});
    const glm::dvec3 world(0.7, -0.4, 0.3);
    const glm::dvec3 pixel = engine::worldToPixel(camera, world);
    DebugDraw debug;
    debug.point(glm::vec3(world), {1, 1, 1, 1}, 3.0f);
    renderer().beginFrame(frameOnBlack(camera));
    renderer().drawDebug(debug);
    renderer().endFrame();
    const TextureImage frame = window().readFramebuffer();
    const Rgb hit = pixelAt(frame, static_cast<int>(pixel.x), static_cast<int>(pixel.y));
    EXPECT_GT(hit.r + hit.g + hit.b, 600) << "at pixel " << pixel.x << ", " << pixel.y;
}

// A box floating over a ground quad: the ground where the light's ray
// through the box's centre lands is dark with shadows and lit without.
TEST_F(GlTest, OpaqueMeshesCastShadowsOnTheGround) {
    Mesh ground;
    ground.positions = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
    ground.indices = {0, 2, 1, 0, 3, 2};
    const std::uint32_t groundGpu = renderer().uploadMesh(ground);
    const std::uint32_t boxGpu = renderer().uploadMesh(makeBox({-0.5, 1.0, -0.5}, {0.5, 2.0, 0.5}));
    FrameSetup frame = frameOnBlack(cameraFrom({-3.0, 6.0, -4.0}));
    const glm::vec3 toGround = glm::normalize(frame.light.direction);
    const glm::vec3 shadowPoint = glm::vec3(0.0f, 1.5f, 0.0f) + (1.5f / -toGround.y) * toGround;
    Camera camera = cameraFrom({-3.0, 6.0, -4.0});
    camera.target = glm::dvec3(shadowPoint);
    const auto groundAtShadow = [&](bool shadows) {
        FrameSetup setup = frameOnBlack(camera);
        setup.shadow.enabled = shadows;
        renderer().beginFrame(setup);
        renderer().drawMesh(groundGpu, glm::mat4(1.0f), looks(glm::vec4(1.0f), glm::vec4(1.0f)));
        renderer().drawMesh(boxGpu, glm::mat4(1.0f), looks(kGreen, kGreen));
        renderer().endFrame();
        return pixelAt(window().readFramebuffer(), kWidth / 2, kHeight / 2);
    };
    const Rgb lit = groundAtShadow(false);
    const Rgb shadowed = groundAtShadow(true);
    EXPECT_LT(shadowed.g, lit.g - 40) << "lit " << lit.g << ", shadowed " << shadowed.g;
    EXPECT_GT(shadowed.g, 20) << "ambient light remains";
}

TEST_F(GlTest, FadedMeshBlendsWithTheBackground) {
    const std::uint32_t gpu = renderer().uploadMesh(makeBox(glm::dvec3(-1.0), glm::dvec3(1.0)));
    const auto centre = [&](float opacity) {
        renderer().beginFrame(frameOnBlack(cameraFrom({0.0, 0.0, 5.0})));
        renderer().drawMesh(gpu, glm::mat4(1.0f), looks(glm::vec4(1.0f), glm::vec4(1.0f), opacity));
        renderer().endFrame();
        return pixelAt(window().readFramebuffer(), kWidth / 2, kHeight / 2);
    };
    const Rgb opaque = centre(1.0f);
    const Rgb half = centre(0.5f);
    const Rgb gone = centre(0.0f);
    ASSERT_GT(opaque.g, 60);
    EXPECT_LT(half.g, opaque.g - 20);
    EXPECT_GT(half.g, 20);
    EXPECT_EQ(gone.r + gone.g + gone.b, 0);
}

TEST_F(GlTest, TexturedSurfaceShowsItsTexelsTheGltfWayUp) {
    Mesh quad;
    quad.positions = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
    quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // glTF: v = 0 is the image's top row
    quad.indices = {0, 3, 2, 0, 2, 1};
    const std::uint32_t gpu = renderer().uploadMesh(quad);
    auto texture = std::make_shared<TextureImage>();
    texture->width = 2;
    texture->height = 2;
    texture->rgba = {255, 0, 0,   255, 0,   0, 255, 255,   // top row: red, blue
                     0,   0, 255, 255, 255, 0, 0,   255};  // bottom row: blue, red
    MeshRenderer textured = looks(glm::vec4(1.0f), glm::vec4(1.0f));
    textured.surface.texture = texture;

    renderer().beginFrame(frameOnBlack(cameraFrom({0.0, 0.0, 3.0})));
    renderer().drawMesh(gpu, glm::mat4(1.0f), textured);
    renderer().endFrame();
    const TextureImage frame = window().readFramebuffer();
    EXPECT_EQ(renderer().stats().liveTextures, 1u);
    // World (+-0.5, +-0.5) are the texel centres; 1 world unit is 120 / tan(22.5 deg) / 3 pixels here.
    const int offset = static_cast<int>(std::lround(0.5 * kHeight / 2 / (3.0 * std::tan(glm::radians(22.5)))));
    EXPECT_TRUE(dominated(pixelAt(frame, kWidth / 2 - offset, kHeight / 2 - offset), 'r'));
    EXPECT_TRUE(dominated(pixelAt(frame, kWidth / 2 + offset, kHeight / 2 - offset), 'b'));
    EXPECT_TRUE(dominated(pixelAt(frame, kWidth / 2 - offset, kHeight / 2 + offset), 'b'));
    EXPECT_TRUE(dominated(pixelAt(frame, kWidth / 2 + offset, kHeight / 2 + offset), 'r'));
    texture.reset();
    textured.surface.texture.reset();
    renderer().beginFrame(frameOnBlack(cameraFrom({0.0, 0.0, 3.0})));
    renderer().endFrame();
    EXPECT_EQ(renderer().stats().liveTextures, 0u) << "the texture goes with its image";
}

TEST_F(GlTest, ScreenLinesUseTopLeftPixelCoordinates) {
    DebugDraw debug;
    debug.screenLine({10.0f, 100.5f}, {310.0f, 100.5f}, {1, 1, 0, 1});
    renderer().beginFrame(frameOnBlack(cameraFrom({0.0, 0.0, 3.0})));
    renderer().drawDebug(debug);
    renderer().endFrame();
    const TextureImage frame = window().readFramebuffer();
    const Rgb onLine = pixelAt(frame, 150, 100);
    EXPECT_GT(onLine.r, 200);
    EXPECT_GT(onLine.g, 200);
    EXPECT_LT(onLine.b, 60);
    const Rgb mirrored = pixelAt(frame, 150, kHeight - 1 - 100);
    EXPECT_EQ(mirrored.r + mirrored.g + mirrored.b, 0) << "row 0 is the top";
}

TEST_F(GlTest, UploadsUpdatesAndReleasesAreCounted) {
    const Mesh box = makeBox(glm::dvec3(0.0), glm::dvec3(1.0));
    const std::uint32_t a = renderer().uploadMesh(box);
    const std::uint32_t b = renderer().uploadMesh(box);
    EXPECT_NE(a, b);
    EXPECT_EQ(renderer().uploadMesh(Mesh{}), 0u) << "an empty mesh uploads nothing";
    Mesh broken = box;
    broken.indices.push_back(0);
    EXPECT_EQ(renderer().uploadMesh(broken), 0u) << "an invalid mesh uploads nothing";
    EXPECT_TRUE(renderer().updateMesh(a, makeUVSphere(1.0, 8, 8)));
    EXPECT_FALSE(renderer().updateMesh(a, Mesh{}));
    EXPECT_FALSE(renderer().updateMesh(9999, box));
    renderer().releaseMesh(b);
    renderer().releaseMesh(b);
    renderer().releaseMesh(0);
    EXPECT_FALSE(renderer().hasMesh(b));
    EXPECT_TRUE(renderer().hasMesh(a));
    const engine::RendererStats& stats = renderer().stats();
    EXPECT_EQ(stats.uploads, 2u);
    EXPECT_EQ(stats.updates, 1u);
    EXPECT_EQ(stats.releases, 1u);
    EXPECT_EQ(stats.liveMeshes, 1u);
}

TEST_F(GlTest, ScreenshotIsWrittenAsPng) {
    renderer().beginFrame(engine::frameSetupFor(cameraFrom({0.0, 0.0, 3.0})));
    renderer().endFrame();
    const std::filesystem::path path = scratchDir() / "render_screenshot.png";
    std::filesystem::remove(path);
    const engine::ImageWriteResult written = engine::writePng(path.string(), window().readFramebuffer());
    ASSERT_TRUE(written.ok) << written.error;
    std::ifstream in(path, std::ios::binary);
    char signature[8] = {};
    in.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
    EXPECT_GT(std::filesystem::file_size(path), 100u);
    EXPECT_FALSE(engine::writePng((scratchDir() / "empty.png").string(), TextureImage{}).ok);
}

TEST_F(GlTest, PollInputStartsAnInputFrameAndReadsTheWindow) {
    engine::InputState input;
    input.buttons[0] = true;  // as if the left button had been held last frame
    input.keys['Z'] = true;
    input.scroll = 3.0;
    window().pollInput(input);
    EXPECT_TRUE(input.previousButtons[0]);
    EXPECT_FALSE(input.buttons[0]) << "nobody presses a button on this X server";
    EXPECT_TRUE(engine::released(input, engine::MouseButton::Left));
    EXPECT_TRUE(input.previousKeys['Z']);
    EXPECT_FALSE(engine::keyHeld(input, 'Z'));
    EXPECT_EQ(input.scroll, 0.0);
    EXPECT_TRUE(std::isfinite(input.cursor.x) && std::isfinite(input.cursor.y));
    EXPECT_EQ(window().framebufferSize(), glm::ivec2(kWidth, kHeight));
    EXPECT_EQ(window().windowSize(), glm::ivec2(kWidth, kHeight));
}

TEST(Window, WithoutDisplayItSaysSoAndHowToRunHeadless) {
    const char* saved = std::getenv("DISPLAY");
    const std::string display = saved ? saved : "";
    unsetenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const std::string savedWayland = wayland ? wayland : "";
    unsetenv("WAYLAND_DISPLAY");
    const engine::Window::OpenResult opened = engine::Window::open();
    if (!display.empty()) setenv("DISPLAY", display.c_str(), 1);
    if (!savedWayland.empty()) setenv("WAYLAND_DISPLAY", savedWayland.c_str(), 1);
    EXPECT_EQ(opened.status, engine::WindowStatus::NoDisplay);
    EXPECT_EQ(opened.window, nullptr);
    EXPECT_NE(opened.message.find("xvfb-run"), std::string::npos) << opened.message;
    EXPECT_EQ(engine::Window::open({.width = 0}).status, engine::WindowStatus::BadOptions);
}

TEST(Renderer, WithoutAContextSaysSo) {
    const engine::Renderer::CreateResult created = engine::Renderer::create();
    EXPECT_EQ(created.status, engine::RendererStatus::NoContext);
    EXPECT_EQ(created.renderer, nullptr);
    EXPECT_FALSE(created.message.empty());
}

}  // namespace
}  // namespace freecut::test
