#include "freecut/cut/candidates.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"

#include "background.h"
#include "radix_sort.h"

namespace freecut {

namespace {

/// Image boxes grow by this fraction of the whole curve image's extent so
/// that rounding in the projection can never drop a touching triangle.
constexpr double kBoxPaddingRelative = 1e-9;

/// Each span's image is bounded by this many sub-boxes (Bézier subdivision):
/// a wavy span's single hull box would cover far more triangles than it touches.
constexpr int kPiecesPerSpan = 8;

/// The image's grid has at most this many words of leaf bits per cell (1,024
/// leaves, 128 spans); a longer curve is searched through its tree alone.
constexpr std::size_t kGridWordsMost = 16;
/// The grid's words in all (32 KiB): a curve of many spans gets fewer cells.
constexpr std::size_t kGridWordBudget = 4096;
/// Cells along each axis per square root of the leaf count: a cell then
/// holds a few leaves, and an edge's box one or two cells.
constexpr int kGridCellsPerRootLeaf = 2;
/// A query covering more cells than this walks the tree instead (a large
/// box, e.g. a node of the mesh's tree, costs fewer node tests than cells).
constexpr int kGridCellsPerQueryMost = 4;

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
    buildGrid();
}

void SurfaceImage::buildGrid() {
    const std::size_t leaves = leafBoxes_.size();
    gridWords_ = (leaves + 63) / 64;
    if (gridWords_ > kGridWordsMost) return;
    const int bySpread = kGridCellsPerRootLeaf * static_cast<int>(std::ceil(std::sqrt(static_cast<double>(leaves))));
    const int byBudget = static_cast<int>(std::sqrt(static_cast<double>(kGridWordBudget / gridWords_)));
    gridSize_ = std::max(1, std::min(bySpread, byBudget));
    const ImageBox& all = nodes_[0].box;
    const glm::dvec2 extent = all.max - all.min;
    const double sx = gridSize_ / extent.x, sy = gridSize_ / extent.y;
    // A degenerate extent (a straight stroke seen along itself) puts every leaf in one row or column.
    gridScale_ = {extent.x > 0.0 && std::isfinite(sx) ? sx : 0.0, extent.y > 0.0 && std::isfinite(sy) ? sy : 0.0};
    grid_.assign(static_cast<std::size_t>(gridSize_) * gridSize_ * gridWords_, 0);
    for (std::uint32_t leaf = 0; leaf < leaves; ++leaf) {
        const ImageBox& box = leafBoxes_[leaf];
        int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
        cellRange(0, box.min.x, box.max.x, x0, x1);
        cellRange(1, box.min.y, box.max.y, y0, y1);
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                grid_[(static_cast<std::size_t>(y) * gridSize_ + x) * gridWords_ + leaf / 64] |= std::uint64_t{1} << (leaf % 64);
            }
        }
    }
}

// Rounding is monotonic, so the cell of a larger coordinate is never a
// smaller one: two overlapping ranges always share a cell.
void SurfaceImage::cellRange(int axis, double low, double high, int& first, int& last) const {
    const double origin = axis == 0 ? nodes_[0].box.min.x : nodes_[0].box.min.y;
    const double scale = axis == 0 ? gridScale_.x : gridScale_.y;
    const double lastCell = gridSize_ - 1;
    auto cell = [&](double value) {
        const double c = (value - origin) * scale;
        return static_cast<int>(c > 0.0 ? std::min(c, lastCell) : 0.0);
    };
    first = cell(low);
    last = cell(high);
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

// Visits the leaves overlapping `query` in curve order; stops when visit
// returns false. The grid and the tree give the same leaves: a leaf's node
// box is its own, and every node above holds it.
template <typename Visit>
void SurfaceImage::forEachOverlappingLeaf(const ImageBox& query, Visit&& visit) const {
    if (nodes_.empty() || !nodes_[0].box.overlaps(query)) return;
    if (gridSize_ > 0) {
        int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
        cellRange(0, query.min.x, query.max.x, x0, x1);
        cellRange(1, query.min.y, query.max.y, y0, y1);
        if ((x1 - x0 + 1) * (y1 - y0 + 1) <= kGridCellsPerQueryMost) {
            const std::uint64_t* row = grid_.data() + (static_cast<std::size_t>(y0) * gridSize_ + x0) * gridWords_;
            const std::size_t rowStride = static_cast<std::size_t>(gridSize_) * gridWords_;
            for (std::size_t w = 0; w < gridWords_; ++w) {
                std::uint64_t bits = 0;
                for (int y = 0; y <= y1 - y0; ++y) {
                    for (int x = 0; x <= x1 - x0; ++x) bits |= row[y * rowStride + x * gridWords_ + w];
                }
                for (; bits != 0; bits &= bits - 1) {
                    const auto leaf = static_cast<std::uint32_t>(64 * w + std::countr_zero(bits));
                    if (leafBoxes_[leaf].overlaps(query) && !visit(leaf)) return;
                }
            }
            return;
        }
    }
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
    return nodes_[0].box.outcode(p);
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

ImageBox SurfaceImage::leavesOverlapping(const ImageBox& query, std::vector<std::uint32_t>& leaves) const {
    leaves.clear();
    ImageBox found;
    forEachOverlappingLeaf(query, [&](std::uint32_t leaf) {
        leaves.push_back(leaf);
        found.expand(leafBoxes_[leaf]);
        return true;
    });
    return found;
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

// The same with the outcode against `near`, a box holding every image piece
// that a triangle with this corner could overlap.
CornerImage cornerImage(const SurfaceImage& image, const glm::dvec3& p, const ImageBox& near) {
    CornerImage c;
    c.inFront = image.project(p, c.point);
    if (c.inFront) c.outcode = near.outcode(c.point);
    return c;
}

// `leaves`: null, or the image's pieces near the triangle (overlapping a box
// that holds its image); the corners' outcodes are against the whole image's
// box, or against the union of `leaves`' boxes.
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
// pieces it overlaps are left there and their boxes' union in `near`. Unknown: the box reaches behind a
// cone's apex, where a point's image is unbounded.
BoxVerdict boxMayHoldCandidates(const SurfaceImage& image, const glm::dvec3& lo, const glm::dvec3& hi,
                                std::vector<std::uint32_t>* leaves, ImageBox* near) {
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
    *near = image.leavesOverlapping(box, *leaves);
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
    std::vector<std::uint32_t> leafOf, localOf;   // per mesh vertex: the last leaf that numbered it, its number there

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

    // A leaf's distinct corners, numbered in the order its triangles use them.
    void numberCorners(std::uint32_t leaf, TriangleTree::Node& node) {
        if (leafOf.empty()) leafOf.assign(mesh.positions.size(), ~0u), localOf.resize(mesh.positions.size());
        node.firstVertex = static_cast<std::uint32_t>(tree.vertices.size());
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            std::array<std::uint8_t, 3>& local = tree.corners.emplace_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.indices[3 * std::size_t{tree.order[i]} + k];
                if (leafOf[v] != leaf) {
                    leafOf[v] = leaf;
                    localOf[v] = static_cast<std::uint32_t>(tree.vertices.size()) - node.firstVertex;
                    tree.vertices.push_back(v);
                }
                local[k] = static_cast<std::uint8_t>(localOf[v]);
            }
        }
        node.vertexCount = static_cast<std::uint32_t>(tree.vertices.size()) - node.firstVertex;
        FREECUT_ASSERT(node.vertexCount <= 256, "a leaf of at most kMaxLeafTriangles numbers its corners in a byte");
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
            numberCorners(index, node);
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

// The groups cut into runs of at most `most` triangles, when one has more.
std::vector<std::uint32_t> limitGroups(const std::vector<std::uint32_t>& groupBegin, std::uint32_t most) {
    std::vector<std::uint32_t> limited{0};
    for (std::size_t g = 0; g + 1 < groupBegin.size(); ++g) {
        for (std::uint32_t begin = groupBegin[g]; begin < groupBegin[g + 1]; begin += most) {
            limited.push_back(std::min(groupBegin[g + 1], begin + most));
        }
    }
    return limited;
}

TriangleTree buildTree(const Mesh& mesh, const std::vector<std::uint32_t>& groupBegin,
                       const std::vector<std::uint32_t>& groupTriangles, std::uint32_t perLeaf) {
    TriangleTree tree;
    if (mesh.empty() || groupBegin.size() < 2) return tree;
    const std::uint32_t most = std::max<std::uint32_t>(1, TriangleTree::kMaxLeafTriangles / perLeaf);
    bool tooLarge = false;
    for (std::size_t g = 0; g + 1 < groupBegin.size(); ++g) tooLarge = tooLarge || groupBegin[g + 1] - groupBegin[g] > most;
    const std::vector<std::uint32_t> limited = tooLarge ? limitGroups(groupBegin, most) : std::vector<std::uint32_t>{};
    TreeBuilder builder{mesh, tooLarge ? limited : groupBegin, groupTriangles, perLeaf, tree, {}, {}, {}, {}, {}, {}};
    builder.boxGroups();
    tree.order.reserve(mesh.triangleCount());
    tree.corners.reserve(mesh.triangleCount());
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
    ImageBox nearBox;                         // their union
    std::array<CornerImage, 256> corners;     // a leaf's distinct corners (TriangleTree::kMaxLeafTriangles)
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const TriangleTree::Node& node = tree.nodes[index];
        const BoxVerdict verdict =
            boxMayHoldCandidates(image, node.min, node.max, node.count > 0 ? &leaves : nullptr, &nearBox);
        if (verdict == BoxVerdict::None) continue;
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = index + 1;
            continue;
        }
        // A leaf's triangles are tested against the few image pieces near
        // it, not the whole image tree, each corner projected once.
        const std::vector<std::uint32_t>* near = verdict == BoxVerdict::Some ? &leaves : nullptr;
        for (std::uint32_t k = 0; k < node.vertexCount; ++k) {
            const glm::dvec3& p = mesh.positions[tree.vertices[node.firstVertex + k]];
            corners[k] = near != nullptr ? cornerImage(image, p, nearBox) : cornerImage(image, p);
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            const std::array<std::uint8_t, 3>& c = tree.corners[i];
            if (isCandidate(image, corners[c[0]], corners[c[1]], corners[c[2]], near)) out.push_back(tree.order[i]);
        }
    }
}

/// Subtrees a parallel search shares between the threads: enough that the
/// work is spread over both (the helper takes them as it is free), few
/// enough that each is worth a task (~5-15 us).
constexpr std::size_t kParallelSubtrees = 16;

// The subtrees whose boxes the surface's image may meet, split level by
// level until there are kParallelSubtrees of them (or only leaves): a task
// per subtree the surface passes through, so that the work is spread by
// where the candidates are, not by the tree's shape (with the tree's first
// 16 nodes, bunny-8k's candidates ended on one thread's ~17 us subtree while
// the other waited 14 us).
std::vector<std::uint32_t> subtreeRoots(const TriangleTree& tree, const SurfaceImage& image) {
    std::vector<std::uint32_t> roots{0}, next;
    for (;;) {
        next.clear();
        for (std::uint32_t index : roots) {
            const TriangleTree::Node& node = tree.nodes[index];
            if (boxMayHoldCandidates(image, node.min, node.max, nullptr, nullptr) != BoxVerdict::None) next.push_back(index);
        }
        roots.swap(next);
        if (roots.size() >= kParallelSubtrees) return roots;
        next.clear();
        bool split = false;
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
        if (!split) return roots;
        roots.swap(next);
    }
}

}  // namespace

CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image, const TriangleTree& tree, bool parallel) {
    CandidateResult result;
    if (allCandidates(mesh, image, result) || tree.nodes.empty()) return result;
    if (!parallel) {
        collectCandidates(mesh, image, tree, 0, result.triangles);
    } else {
        const std::vector<std::uint32_t> roots = subtreeRoots(tree, image);
        std::vector<detail::CacheLinePadded<std::vector<std::uint32_t>>> found(roots.size());
        detail::TaskGroup tasks(true);
        for (std::size_t i = 0; i < roots.size(); ++i) {
            tasks.run([&, i] { collectCandidates(mesh, image, tree, roots[i], found[i].value); });
        }
        tasks.wait();
        std::size_t count = 0;
        for (const auto& [part] : found) count += part.size();
        result.triangles.reserve(count);
        for (const auto& [part] : found) result.triangles.insert(result.triangles.end(), part.begin(), part.end());
    }
    // A radix sort: the indices agree in their upper bytes, so a few linear passes.
    std::vector<std::uint32_t> scratch;
    detail::radixSort(result.triangles, scratch, [](std::uint32_t t) { return std::uint64_t{t}; });
    return result;
}

}  // namespace freecut
