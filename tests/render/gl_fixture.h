#pragma once
// A hidden GL window and a renderer for one test, on a private Xvfb when
// there is no display (xvfb_display.h). No GL: the test is skipped with the
// reason, or fails under CI=true.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>
#include <tuple>

#include "freecut/engine/render.h"
#include "xvfb_display.h"

namespace freecut::test {

struct Rgb {
    int r = 0, g = 0, b = 0;
};

inline Rgb pixelAt(const engine::TextureImage& image, int x, int y) {
    const std::size_t at =
        4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x));
    return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2]};
}

inline std::size_t distinctColours(const engine::TextureImage& image) {
    std::set<std::tuple<int, int, int>> colours;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        colours.emplace(image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]);
    }
    return colours.size();
}

/// True when channel `c` of `p` exceeds both other channels by `margin`.
inline bool dominated(const Rgb& p, char c, int margin = 40) {
    const int v = c == 'r' ? p.r : c == 'g' ? p.g : p.b;
    const int others = c == 'r' ? std::max(p.g, p.b) : c == 'g' ? std::max(p.r, p.b) : std::max(p.r, p.g);
    return v > others + margin;
}

class GlTest : public ::testing::Test {
protected:
    static constexpr int kWidth = 320;
    static constexpr int kHeight = 240;

    void SetUp() override {
        FREECUT_REQUIRE_DISPLAY();
        engine::WindowOptions options;
        options.width = kWidth;
        options.height = kHeight;
        options.title = "freecut render test";
        options.visible = false;
        options.vsync = false;
        opened_ = engine::Window::open(options);
        FREECUT_SKIP_OR_FAIL_IF(opened_.status != engine::WindowStatus::Ok, "no GL window: " << opened_.message);
        engine::Renderer::CreateResult created = engine::Renderer::create();
        ASSERT_EQ(created.status, engine::RendererStatus::Ok) << created.message;
        renderer_ = std::move(created.renderer);
    }

    void TearDown() override {
        renderer_.reset();  // its GL objects go while the context still exists
        opened_.window.reset();
    }

    /// Looking from `eye` at the origin, the test window's size.
    static Camera cameraFrom(const glm::dvec3& eye) {
        Camera camera;
        camera.eye = eye;
        camera.target = glm::dvec3(0.0);
        camera.up = glm::dvec3(0.0, 1.0, 0.0);
        camera.fovYDeg = 45.0;
        camera.viewport = glm::dvec2(kWidth, kHeight);
        return camera;
    }

    engine::Window& window() { return *opened_.window; }
    engine::Renderer& renderer() { return *renderer_; }

private:
    engine::Window::OpenResult opened_;
    std::unique_ptr<engine::Renderer> renderer_;
};

}  // namespace freecut::test
