#include "freecut/cut/candidates.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "background.h"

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

void SurfaceImage::leavesOverlapping(const ImageBox& query, std::vector<std::uint32_t>& leaves) const {
    leaves.clear();
    forEachOverlappingLeaf(query, [&](std::uint32_t leaf) {
        leaves.push_back(leaf);
        return true;
    });
}

bool SurfaceImage::overlapsAnyOf(const ImageBox& query, const std::vector<std::uint32_t>& leaves) const {
    return std::any_of(leaves.begin(), leaves.end(), [&](std::uint32_t leaf) { return leafBoxes_[leaf].overlaps(query); });
}

namespace {

/// Triangles per leaf of a TriangleTree.
constexpr std::uint32_t kTrianglesPerLeaf = 16;
/// A tree node's image box grows by this fraction of its size (plus its
/// distance from the origin) so that rounding in projecting its corners can
/// never make it miss a vertex inside it: the tree prunes, the triangle test decides.
constexpr double kNodePaddingRelative = 1e-12;

// Whether a triangle is a candidate, from its corners' images (projected,
// in front of the apex, outcode).
struct CornerImage {
    glm::dvec2 point{0.0};
    bool inFront = false;
    std::uint8_t outcode = 0;
};

CornerImage cornerImage(const SurfaceImage& image, const glm::dvec3& p) {
    CornerImage c;
    c.inFront = image.project(p, c.point);
    if (c.inFront) c.outcode = image.outcode(c.point);
    return c;
}

// `leaves`: null, or the image's pieces near the triangle (overlapping a box that holds its image).
bool isCandidate(const SurfaceImage& image, const CornerImage& a, const CornerImage& b, const CornerImage& c,
                 const std::vector<std::uint32_t>* leaves = nullptr) {
    const int front = a.inFront + b.inFront + c.inFront;
    if (front == 0) return false;
    if (front < 3) return true;
    // Most triangles lie wholly to one side of the curve's image: one AND rejects them.
    if ((a.outcode & b.outcode & c.outcode) != 0) return false;
    ImageBox box;
    box.expand(a.point);
    box.expand(b.point);
    box.expand(c.point);
    return leaves != nullptr ? image.overlapsAnyOf(box, *leaves) : image.overlapsAny(box);
}

bool allCandidates(const Mesh& mesh, const SurfaceImage& image, CandidateResult& result) {
    if (mesh.empty() || image.spanCount() == 0) return true;
    if (!image.unbounded()) return false;
    // No sound image bound: every triangle is a candidate (correct, only slower).
    result.triangles.resize(mesh.triangleCount());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) result.triangles[t] = static_cast<std::uint32_t>(t);
    return true;
}

enum class BoxVerdict { None, Some, Unknown };

// Can a triangle in the box be a candidate? None only when the box lies
// wholly behind the apex or its image overlaps no part of the curve's.
// Some: its image (padded, holding every image of a point in the box)
// overlaps part of the curve's, and then, if `leaves` is given, the image
// pieces it overlaps are left there. Unknown: the box reaches behind a
// cone's apex, where a point's image is unbounded.
BoxVerdict boxMayHoldCandidates(const SurfaceImage& image, const glm::dvec3& lo, const glm::dvec3& hi,
                                std::vector<std::uint32_t>* leaves) {
    ImageBox box;
    int front = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
        glm::dvec2 q;
        if (!image.project(p, q)) continue;
        ++front;
        box.expand(q);
    }
    if (front == 0) return BoxVerdict::None;
    if (front < 8) return BoxVerdict::Unknown;  // partly behind a cone's apex: the triangles decide
    const glm::dvec2 pad = kNodePaddingRelative * (box.max - box.min + glm::abs(box.max) + glm::abs(box.min));
    box.min -= pad;
    box.max += pad;
    if (leaves == nullptr) return image.overlapsAny(box) ? BoxVerdict::Some : BoxVerdict::None;
    image.leavesOverlapping(box, *leaves);
    return leaves->empty() ? BoxVerdict::None : BoxVerdict::Some;
}

// A tree over groups of triangles (each leaf: up to `perLeaf` whole groups).
struct TreeBuilder {
    const Mesh& mesh;
    const std::vector<std::uint32_t>& groupBegin;
    const std::vector<std::uint32_t>& groupTriangles;
    std::uint32_t perLeaf;
    TriangleTree& tree;
    std::vector<glm::dvec3> low, high;            // per group: its triangles' box
    std::vector<std::array<double, 3>> centre;    // per group: its box's centre (by axis, without glm's per-index switch)
    std::vector<std::uint32_t> groups;            // in tree order

    void boxGroups() {
        const std::size_t count = groupBegin.size() - 1;
        low.assign(count, glm::dvec3(1e300));
        high.assign(count, glm::dvec3(-1e300));
        centre.resize(count);
        groups.resize(count);
        for (std::uint32_t g = 0; g < count; ++g) {
            groups[g] = g;
            for (std::uint32_t i = groupBegin[g]; i < groupBegin[g + 1]; ++i) {
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec3& p = mesh.positions[mesh.indices[3 * std::size_t{groupTriangles[i]} + k]];
                    low[g] = glm::min(low[g], p);
                    high[g] = glm::max(high[g], p);
                }
            }
            const glm::dvec3 c = 0.5 * (low[g] + high[g]);
            centre[g] = {c.x, c.y, c.z};
        }
    }

    // A node's box: its groups' at a leaf, its children's union above.
    void build(std::uint32_t begin, std::uint32_t end) {
        const auto index = static_cast<std::uint32_t>(tree.nodes.size());
        tree.nodes.emplace_back();
        if (end - begin <= perLeaf) {
            TriangleTree::Node node{glm::dvec3(1e300), glm::dvec3(-1e300), static_cast<std::uint32_t>(tree.order.size()), 0};
            for (std::uint32_t i = begin; i < end; ++i) {
                const std::uint32_t g = groups[i];
                node.min = glm::min(node.min, low[g]);
                node.max = glm::max(node.max, high[g]);
                tree.order.insert(tree.order.end(), groupTriangles.begin() + groupBegin[g], groupTriangles.begin() + groupBegin[g + 1]);
            }
            node.count = static_cast<std::uint32_t>(tree.order.size()) - node.first;
            tree.nodes[index] = node;
            return;
        }
        // Median split along the centres' longest extent.
        std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (std::uint32_t i = begin; i < end; ++i) {
            for (int axis = 0; axis < 3; ++axis) {
                lo[axis] = std::min(lo[axis], centre[groups[i]][axis]);
                hi[axis] = std::max(hi[axis], centre[groups[i]][axis]);
            }
        }
        const double ex = hi[0] - lo[0], ey = hi[1] - lo[1], ez = hi[2] - lo[2];
        const int axis = ex >= ey && ex >= ez ? 0 : (ey >= ez ? 1 : 2);
        const std::uint32_t middle = begin + (end - begin) / 2;
        std::nth_element(groups.begin() + begin, groups.begin() + middle, groups.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) { return centre[a][axis] < centre[b][axis]; });
        build(begin, middle);
        const auto right = static_cast<std::uint32_t>(tree.nodes.size());
        build(middle, end);
        TriangleTree::Node& node = tree.nodes[index];
        node.min = glm::min(tree.nodes[index + 1].min, tree.nodes[right].min);
        node.max = glm::max(tree.nodes[index + 1].max, tree.nodes[right].max);
        node.first = right;
        node.count = 0;
    }
};

TriangleTree buildTree(const Mesh& mesh, const std::vector<std::uint32_t>& groupBegin,
                       const std::vector<std::uint32_t>& groupTriangles, std::uint32_t perLeaf) {
    TriangleTree tree;
    if (mesh.empty() || groupBegin.size() < 2) return tree;
    TreeBuilder builder{mesh, groupBegin, groupTriangles, perLeaf, tree, {}, {}, {}, {}};
    builder.boxGroups();
    tree.order.reserve(mesh.triangleCount());
    tree.nodes.reserve(2 * (builder.groups.size() / perLeaf + 1));
    builder.build(0, static_cast<std::uint32_t>(builder.groups.size()));
    return tree;
}

}  // namespace

TriangleTree buildTriangleTree(const Mesh& mesh) {
    // Every triangle a group of its own.
    const auto triangles = static_cast<std::uint32_t>(mesh.triangleCount());
    std::vector<std::uint32_t> begin(std::size_t{triangles} + 1), each(triangles);
    for (std::uint32_t t = 0; t <= triangles; ++t) begin[t] = t;
    for (std::uint32_t t = 0; t < triangles; ++t) each[t] = t;
    return buildTree(mesh, begin, each, kTrianglesPerLeaf);
}

TriangleTree buildTriangleTree(const Mesh& mesh, const std::vector<std::uint32_t>& groupBegin,
                               const std::vector<std::uint32_t>& groupTriangles) {
    return buildTree(mesh, groupBegin, groupTriangles, 1);
}

CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image) {
    CandidateResult result;
    if (allCandidates(mesh, image, result)) return result;
    std::vector<CornerImage> corners(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) corners[v] = cornerImage(image, mesh.positions[v]);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t* c = &mesh.indices[3 * t];
        if (isCandidate(image, corners[c[0]], corners[c[1]], corners[c[2]])) result.triangles.push_back(static_cast<std::uint32_t>(t));
    }
    return result;
}

namespace {

// The candidates among the triangles under tree node `root`, appended to `out` (unsorted).
void collectCandidates(const Mesh& mesh, const SurfaceImage& image, const TriangleTree& tree, std::uint32_t root,
                       std::vector<std::uint32_t>& out) {
    std::uint32_t stack[64];
    std::size_t top = 0;
    stack[top++] = root;
    std::vector<std::uint32_t> leaves;  // the image pieces near the node being tested
    leaves.reserve(image.spanCount() * kPiecesPerSpan);
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const TriangleTree::Node& node = tree.nodes[index];
        const BoxVerdict verdict = boxMayHoldCandidates(image, node.min, node.max, node.count > 0 ? &leaves : nullptr);
        if (verdict == BoxVerdict::None) continue;
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = index + 1;
            continue;
        }
        // A leaf's triangles are tested against the few image pieces near it, not the whole image tree.
        const std::vector<std::uint32_t>* near = verdict == BoxVerdict::Some ? &leaves : nullptr;
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            const std::uint32_t t = tree.order[i];
            const std::uint32_t* c = &mesh.indices[3 * std::size_t{t}];
            if (isCandidate(image, cornerImage(image, mesh.positions[c[0]]), cornerImage(image, mesh.positions[c[1]]),
                            cornerImage(image, mesh.positions[c[2]]), near)) {
                out.push_back(t);
            }
        }
    }
}

/// Subtrees a parallel search shares between the threads: enough that the
/// few the surface passes through are spread over both (the helper takes
/// them as it is free), few enough that each is worth a task (~15 us).
constexpr std::size_t kParallelSubtrees = 16;

// The tree's nodes at the first depth with at least kParallelSubtrees of them (a leaf above it stands for itself).
std::vector<std::uint32_t> subtreeRoots(const TriangleTree& tree) {
    std::vector<std::uint32_t> roots{0};
    for (bool split = true; split && roots.size() < kParallelSubtrees;) {
        split = false;
        std::vector<std::uint32_t> next;
        for (std::uint32_t index : roots) {
            const TriangleTree::Node& node = tree.nodes[index];
            if (node.count > 0) {
                next.push_back(index);
                continue;
            }
            next.push_back(index + 1);
            next.push_back(node.first);
            split = true;
        }
        roots = std::move(next);
    }
    return roots;
}

}  // namespace

CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image, const TriangleTree& tree, bool parallel) {
    CandidateResult result;
    if (allCandidates(mesh, image, result) || tree.nodes.empty()) return result;
    if (!parallel) {
        collectCandidates(mesh, image, tree, 0, result.triangles);
    } else {
        const std::vector<std::uint32_t> roots = subtreeRoots(tree);
        std::vector<std::vector<std::uint32_t>> found(roots.size());
        detail::TaskGroup tasks(true);
        for (std::size_t i = 0; i < roots.size(); ++i) {
            tasks.run([&, i] { collectCandidates(mesh, image, tree, roots[i], found[i]); });
        }
        tasks.wait();
        std::size_t count = 0;
        for (const auto& part : found) count += part.size();
        result.triangles.reserve(count);
        for (const auto& part : found) result.triangles.insert(result.triangles.end(), part.begin(), part.end());
    }
    std::sort(result.triangles.begin(), result.triangles.end());
    return result;
}

}  // namespace freecut
