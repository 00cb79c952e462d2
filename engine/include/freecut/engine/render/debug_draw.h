#pragma once
// Debug overlays as plain data: whoever wants something drawn this frame
// appends to a DebugDraw, the renderer draws it after the meshes, and the
// owner clears it for the next frame.
//   world lines and points: depth-tested, opaque;
//   world triangles: translucent (alpha from the colour), depth-tested, no depth write;
//   screen lines: pixels (origin top-left, y down), on top of everything (the stroke being drawn).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace freecut::engine {

struct DebugVertex {
    glm::vec3 position{0.0f};  ///< world units, or pixels (z unused) for screen lines
    glm::vec4 color{1.0f};     ///< linear RGBA
    float size = 1.0f;         ///< point diameter, pixels (points only)
};

struct DebugDraw {
    std::vector<DebugVertex> lines;  ///< pairs: segment endpoints
    std::vector<DebugVertex> points;
    std::vector<DebugVertex> triangles;    ///< triples
    std::vector<DebugVertex> screenLines;  ///< pairs, pixels
    float lineWidth = 1.5f;                ///< pixels, world and screen lines (clamped by the GL)

    void line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color);
    /// Consecutive points joined; `closed` joins the last to the first. Fewer than 2 points: nothing.
    void polyline(const std::vector<glm::vec3>& points, const glm::vec4& color, bool closed = false);
    void point(const glm::vec3& position, const glm::vec4& color, float sizePx = 6.0f);
    void triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec4& color);
    void screenLine(const glm::vec2& a, const glm::vec2& b, const glm::vec4& color);
    /// Screen-space polyline in pixels. Fewer than 2 points: nothing.
    void screenPolyline(const std::vector<glm::vec2>& points, const glm::vec4& color);
    [[nodiscard]] bool empty() const;
    void clear();
};

}  // namespace freecut::engine
