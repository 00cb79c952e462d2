#include "freecut/cut/candidates.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace freecut {

namespace {

/// Image boxes grow by this fraction of the whole curve image's extent so
/// that rounding in the projection can never drop a touching triangle.
constexpr double kBoxPaddingRelative = 1e-9;

/// Each span's image is bounded by this many sub-boxes (Bézier subdivision):
/// a wavy span's single hull box would cover far more triangles than it touches.
constexpr int kPiecesPerSpan = 8;

using Bezier = std::array<glm::dvec3, 4>;

Bezier bezierOf(const PolynomialSpan& span) {
    const auto& a = span.coefficients;
    return {a[0], a[0] + a[1] / 3.0, a[0] + (2.0 * a[1] + a[2]) / 3.0, a[0] + a[1] + a[2] + a[3]};
}

// The control points of the part of a cubic Bézier curve on [s0, s1].
Bezier bezierPiece(const PolynomialSpan& span, double s0, double s1) {
    // Reparametrise the power basis to the sub-interval, then convert.
    PolynomialSpan piece;
    const double h = s1 - s0;
    const auto& a = span.coefficients;
    piece.coefficients[0] = a[0] + s0 * (a[1] + s0 * (a[2] + s0 * a[3]));
    piece.coefficients[1] = h * (a[1] + s0 * (2.0 * a[2] + 3.0 * s0 * a[3]));
    piece.coefficients[2] = h * h * (a[2] + 3.0 * s0 * a[3]);
    piece.coefficients[3] = h * h * h * a[3];
    return bezierOf(piece);
}

}  // namespace

void ImageBox::expand(const glm::dvec2& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void ImageBox::expand(const ImageBox& b) {
    min = glm::min(min, b.min);
    max = glm::max(max, b.max);
}

SurfaceImage::SurfaceImage(const RuledSurface& surface)
    : kind_(surface.kind), apex_(surface.apex), spanCount_(surface.spans.size()) {
    if (surface.spans.empty()) return;
    if (kind_ == SurfaceKind::Cylinder) {
        axis_ = glm::normalize(surface.direction);
    } else {
        glm::dvec3 sum(0.0);
        for (const PolynomialSpan& span : surface.spans) sum += glm::normalize(evaluateSpan(span, 0.5) - apex_);
        axis_ = glm::normalize(sum);
    }
    const glm::dvec3 helper = std::abs(axis_.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1_ = glm::normalize(glm::cross(axis_, helper));
    e2_ = glm::cross(axis_, e1_);

    ImageBox all;
    for (std::uint32_t s = 0; s < surface.spans.size(); ++s) {
        for (int k = 0; k < kPiecesPerSpan; ++k) {
            ImageBox box;
            for (const glm::dvec3& control :
                 bezierPiece(surface.spans[s], double(k) / kPiecesPerSpan, double(k + 1) / kPiecesPerSpan)) {
                glm::dvec2 image;
                if (!project(control, image)) {
                    unbounded_ = true;
                    return;
                }
                box.expand(image);
            }
            leafBoxes_.push_back(box);
            leafSpan_.push_back(s);
            all.expand(box);
        }
    }
    const double padding = kBoxPaddingRelative * glm::length(all.max - all.min) + 1e-300;
    for (ImageBox& box : leafBoxes_) {
        box.min -= padding;
        box.max += padding;
    }
    build(0, static_cast<std::uint32_t>(leafBoxes_.size()));
}

// Pieces in curve order are spatially coherent, so halving the sequence
// gives tight boxes without sorting.
std::uint32_t SurfaceImage::build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    ImageBox box;
    for (std::uint32_t i = begin; i < end; ++i) box.expand(leafBoxes_[i]);
    nodes_[index].box = box;
    if (end - begin == 1) {
        nodes_[index].leaf = begin;
        return index;
    }
    const std::uint32_t middle = (begin + end) / 2;
    const std::uint32_t left = build(begin, middle);
    const std::uint32_t right = build(middle, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

bool SurfaceImage::project(const glm::dvec3& p, glm::dvec2& image) const {
    if (kind_ == SurfaceKind::Cylinder) {
        image = {glm::dot(p, e1_), glm::dot(p, e2_)};
        return true;
    }
    const glm::dvec3 q = p - apex_;
    const double depth = glm::dot(q, axis_);
    if (!(depth > 0.0)) return false;
    image = glm::dvec2(glm::dot(q, e1_), glm::dot(q, e2_)) / depth;
    return true;
}

// Visits the leaves overlapping `query` in curve order; stops when visit returns false.
template <typename Visit>
void SurfaceImage::forEachOverlappingLeaf(const ImageBox& query, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (!node.box.overlaps(query)) continue;
        if (node.leaf != ~0u) {
            if (!visit(node.leaf)) return;
            continue;
        }
        stack[top++] = node.right;
        stack[top++] = node.left;
    }
}

std::uint8_t SurfaceImage::outcode(const glm::dvec2& p) const {
    if (unbounded_ || nodes_.empty()) return 0;
    const ImageBox& all = nodes_[0].box;
    return static_cast<std::uint8_t>((p.x < all.min.x ? 1 : 0) | (p.x > all.max.x ? 2 : 0) |
                                     (p.y < all.min.y ? 4 : 0) | (p.y > all.max.y ? 8 : 0));
}

bool SurfaceImage::overlapsAny(const ImageBox& query) const {
    if (unbounded_) return true;
    bool found = false;
    forEachOverlappingLeaf(query, [&](std::uint32_t) { return !(found = true); });
    return found;
}

void SurfaceImage::spansOverlapping(const ImageBox& query, std::vector<std::uint32_t>& spans) const {
    if (unbounded_) {
        for (std::uint32_t s = 0; s < spanCount_; ++s) spans.push_back(s);
        return;
    }
    const std::size_t first = spans.size();
    forEachOverlappingLeaf(query, [&](std::uint32_t leaf) {
        // Leaves come out in curve order, so a repeat is always the last one.
        const std::uint32_t span = leafSpan_[leaf];
        if (spans.size() == first || spans.back() != span) spans.push_back(span);
        return true;
    });
}

CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image) {
    CandidateResult result;
    if (mesh.empty() || image.spanCount() == 0) return result;
    const std::size_t triangleCount = mesh.triangleCount();
    if (image.unbounded()) {
        // No sound image bound: every triangle is a candidate (correct, only slower).
        result.triangles.resize(triangleCount);
        for (std::size_t t = 0; t < triangleCount; ++t) result.triangles[t] = static_cast<std::uint32_t>(t);
        return result;
    }
    std::vector<glm::dvec2> projected(mesh.positions.size());
    std::vector<std::uint8_t> inFront(mesh.positions.size());
    std::vector<std::uint8_t> outcodes(mesh.positions.size(), 0);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        inFront[v] = image.project(mesh.positions[v], projected[v]);
        if (inFront[v]) outcodes[v] = image.outcode(projected[v]);
    }

    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t* corner = &mesh.indices[3 * t];
        const int front = inFront[corner[0]] + inFront[corner[1]] + inFront[corner[2]];
        if (front == 0) continue;
        bool candidate = front < 3;
        // Most triangles lie wholly to one side of the curve's image: one AND rejects them.
        if (!candidate && (outcodes[corner[0]] & outcodes[corner[1]] & outcodes[corner[2]]) != 0) continue;
        if (!candidate) {
            ImageBox box;
            for (int k = 0; k < 3; ++k) box.expand(projected[corner[k]]);
            candidate = image.overlapsAny(box);
        }
        if (candidate) result.triangles.push_back(static_cast<std::uint32_t>(t));
    }
    return result;
}

}  // namespace freecut
