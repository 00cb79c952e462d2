#include "freecut/engine/render/debug_draw.h"

namespace freecut::engine {

void DebugDraw::line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color) {
    lines.push_back({a, color});
    lines.push_back({b, color});
}

void DebugDraw::polyline(const std::vector<glm::vec3>& polylinePoints, const glm::vec4& color, bool closed) {
    if (polylinePoints.size() < 2) return;
    for (std::size_t i = 0; i + 1 < polylinePoints.size(); ++i) line(polylinePoints[i], polylinePoints[i + 1], color);
    if (closed) line(polylinePoints.back(), polylinePoints.front(), color);
}

void DebugDraw::point(const glm::vec3& position, const glm::vec4& color, float sizePx) {
    points.push_back({position, color, sizePx});
}

void DebugDraw::triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec4& color) {
    triangles.push_back({a, color});
    triangles.push_back({b, color});
    triangles.push_back({c, color});
}

void DebugDraw::screenLine(const glm::vec2& a, const glm::vec2& b, const glm::vec4& color) {
    screenLines.push_back({glm::vec3(a, 0.0f), color});
    screenLines.push_back({glm::vec3(b, 0.0f), color});
}

void DebugDraw::screenPolyline(const std::vector<glm::vec2>& polylinePoints, const glm::vec4& color) {
    for (std::size_t i = 0; i + 1 < polylinePoints.size(); ++i) {
        screenLine(polylinePoints[i], polylinePoints[i + 1], color);
    }
}

bool DebugDraw::empty() const {
    return lines.empty() && points.empty() && triangles.empty() && screenLines.empty();
}

void DebugDraw::clear() {
    lines.clear();
    points.clear();
    triangles.clear();
    screenLines.clear();
}

}  // namespace freecut::engine
