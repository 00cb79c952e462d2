#include "freecut/cut/candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace freecut {

namespace {

/// Span boxes grow by this fraction of the curve image's extent so that
/// rounding in the projection can never drop a touching triangle.
constexpr double kBoxPaddingRelative = 1e-9;

struct Box2 {
    glm::dvec2 min{std::numeric_limits<double>::max()};
    glm::dvec2 max{std::numeric_limits<double>::lowest()};
    void expand(const glm::dvec2& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void expand(const Box2& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    [[nodiscard]] bool overlaps(const Box2& b) const {
        return min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y && b.min.y <= max.y;
    }
};

// Projects world points along the generators onto a 2D image plane.
class ViewProjection {
public:
    explicit ViewProjection(const RuledSurface& surface) : surface_(surface) {
        if (surface.kind == SurfaceKind::Cylinder) {
            axis_ = glm::normalize(surface.direction);
        } else {
            glm::dvec3 sum(0.0);
            for (const PolynomialSpan& span : surface.spans) sum += glm::normalize(evaluateSpan(span, 0.5) - surface.apex);
            axis_ = glm::normalize(sum);
        }
        const glm::dvec3 helper = std::abs(axis_.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        e1_ = glm::normalize(glm::cross(axis_, helper));
        e2_ = glm::cross(axis_, e1_);
    }

    /// False when the point is not strictly in front of a cone's apex.
    bool project(const glm::dvec3& p, glm::dvec2& out) const {
        if (surface_.kind == SurfaceKind::Cylinder) {
            out = {glm::dot(p, e1_), glm::dot(p, e2_)};
            return true;
        }
        const glm::dvec3 q = p - surface_.apex;
        const double depth = glm::dot(q, axis_);
        if (!(depth > 0.0)) return false;
        out = glm::dvec2(glm::dot(q, e1_), glm::dot(q, e2_)) / depth;
        return true;
    }

private:
    const RuledSurface& surface_;
    glm::dvec3 axis_{0.0, 0.0, 1.0}, e1_{1.0, 0.0, 0.0}, e2_{0.0, 1.0, 0.0};
};

std::array<glm::dvec3, 4> bezierControlPoints(const PolynomialSpan& span) {
    const auto& a = span.coefficients;
    return {a[0], a[0] + a[1] / 3.0, a[0] + (2.0 * a[1] + a[2]) / 3.0, a[0] + a[1] + a[2] + a[3]};
}

// Binary tree over consecutive spans: neighbours along the curve are close in
// the image, so halving the sequence gives tight boxes without sorting.
class SpanTree {
public:
    explicit SpanTree(std::vector<Box2> leaves) : leaves_(std::move(leaves)) {
        if (!leaves_.empty()) build(0, leaves_.size());
    }

    [[nodiscard]] bool overlapsAny(const Box2& query) const {
        if (nodes_.empty()) return false;
        std::size_t stack[64];
        std::size_t top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            if (!node.box.overlaps(query)) continue;
            if (node.count == 1) return true;
            stack[top++] = node.right;
            stack[top++] = node.left;
        }
        return false;
    }

private:
    struct Node {
        Box2 box;
        std::size_t left = 0, right = 0, count = 0;
    };

    std::size_t build(std::size_t begin, std::size_t end) {
        const std::size_t index = nodes_.size();
        nodes_.emplace_back();
        Box2 box;
        for (std::size_t i = begin; i < end; ++i) box.expand(leaves_[i]);
        nodes_[index].box = box;
        nodes_[index].count = end - begin;
        if (end - begin > 1) {
            const std::size_t middle = (begin + end) / 2;
            const std::size_t left = build(begin, middle);
            const std::size_t right = build(middle, end);
            nodes_[index].left = left;
            nodes_[index].right = right;
        }
        return index;
    }

    std::vector<Box2> leaves_;
    std::vector<Node> nodes_;
};

}  // namespace

CandidateResult findCandidates(const Mesh& mesh, const RuledSurface& surface) {
    CandidateResult result;
    if (mesh.empty() || surface.spans.empty()) return result;
    const ViewProjection projection(surface);

    std::vector<Box2> spanBoxes;
    spanBoxes.reserve(surface.spans.size());
    Box2 all;
    bool anyBehind = false;
    for (const PolynomialSpan& span : surface.spans) {
        Box2 box;
        for (const glm::dvec3& control : bezierControlPoints(span)) {
            glm::dvec2 image;
            if (!projection.project(control, image)) {
                anyBehind = true;
                continue;
            }
            box.expand(image);
        }
        spanBoxes.push_back(box);
        all.expand(box);
    }
    const std::size_t triangleCount = mesh.triangleCount();
    if (anyBehind) {
        // The curve's hull reaches behind the apex: no sound image bound, so
        // every triangle is a candidate (correct, only slower).
        result.triangles.resize(triangleCount);
        for (std::size_t t = 0; t < triangleCount; ++t) result.triangles[t] = static_cast<std::uint32_t>(t);
        return result;
    }
    const double padding = kBoxPaddingRelative * (glm::length(all.max - all.min) + 1e-300);
    for (Box2& box : spanBoxes) {
        box.min -= padding;
        box.max += padding;
    }
    const SpanTree tree(std::move(spanBoxes));

    std::vector<glm::dvec2> image(mesh.positions.size());
    std::vector<std::uint8_t> inFront(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) inFront[v] = projection.project(mesh.positions[v], image[v]);

    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t* corner = &mesh.indices[3 * t];
        const int front = inFront[corner[0]] + inFront[corner[1]] + inFront[corner[2]];
        if (front == 0) continue;
        bool candidate = front < 3;
        if (!candidate) {
            Box2 box;
            for (int k = 0; k < 3; ++k) box.expand(image[corner[k]]);
            candidate = tree.overlapsAny(box);
        }
        if (candidate) result.triangles.push_back(static_cast<std::uint32_t>(t));
    }
    return result;
}

}  // namespace freecut
