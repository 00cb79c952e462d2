#pragma once
// Stage 3: candidate triangles — an exact superset of the triangles the ruled
// surface can touch, found without testing any edge against the surface.
//
// Every generator projects to a single point along the view: parallel
// projection along r for a cylinder, central projection through the apex for
// a cone. The surface projects onto the directrix's own image, and each
// B-spline span's image lies in the convex hull of its projected Bézier
// control points (central projection keeps convex hulls while all points are
// in front of the apex). Spans are subdivided (de Casteljau) for tight boxes;
// a triangle can meet the surface only if its projected bounding box overlaps
// one of them. The same index tells the intersection stage which spans an
// edge can cross, so an edge never solves a span it cannot touch.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/mesh.h"
#include "freecut/cut/ruled_surface.h"

namespace freecut {

struct ImageBox {
    glm::dvec2 min{1e300};
    glm::dvec2 max{-1e300};
    void expand(const glm::dvec2& p);
    void expand(const ImageBox& b);
    [[nodiscard]] bool overlaps(const ImageBox& b) const {
        return min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y && b.min.y <= max.y;
    }
    /// Which sides of this box `p` lies beyond (bits: left, right, below,
    /// above): boxes of points that share a bit do not overlap it.
    [[nodiscard]] std::uint8_t outcode(const glm::dvec2& p) const {
        return static_cast<std::uint8_t>((p.x < min.x ? 1 : 0) | (p.x > max.x ? 2 : 0) | (p.y < min.y ? 4 : 0) |
                                         (p.y > max.y ? 8 : 0));
    }
};

/// The ruled surface as seen along its generators: a 2D curve image with a
/// bounding-box tree over pieces of its spans.
class SurfaceImage {
public:
    /// Precondition: surface.spans filled (makeCylinder / makeCone).
    explicit SurfaceImage(const RuledSurface& surface);

    /// Image of a world point; false when it is not strictly in front of a cone's apex.
    bool project(const glm::dvec3& p, glm::dvec2& image) const;
    /// True when no sound image exists (the curve reaches behind the apex):
    /// then every triangle and every span must be considered.
    [[nodiscard]] bool unbounded() const { return unbounded_; }
    [[nodiscard]] bool overlapsAny(const ImageBox& box) const;
    /// Which sides of the whole image's box an image point lies beyond
    /// (bits: left, right, below, above; 0 inside or when unbounded). Boxes
    /// of points that share a bit overlap nothing (overlapsAny is false).
    [[nodiscard]] std::uint8_t outcode(const glm::dvec2& p) const;
    /// Indices of the spans whose image may overlap `box`, increasing, appended to `spans`.
    void spansOverlapping(const ImageBox& box, std::vector<std::uint32_t>& spans) const;
    /// The pieces of the image (leaves) that overlap `box`, in curve order,
    /// in place of `leaves`' contents; returns the union of their boxes. A
    /// caller testing many boxes that lie inside `box` scans these with
    /// overlapsAnyOf instead of walking the tree for each (and a box beyond
    /// the union's outcode overlaps none). Precondition: !unbounded().
    ImageBox leavesOverlapping(const ImageBox& box, std::vector<std::uint32_t>& leaves) const;
    /// overlapsAny(box) for a box inside the one `leaves` was found for.
    [[nodiscard]] bool overlapsAnyOf(const ImageBox& box, const std::vector<std::uint32_t>& leaves) const;
    [[nodiscard]] std::size_t spanCount() const { return spanCount_; }

private:
    struct Node {
        ImageBox box;
        std::uint32_t left = 0, right = 0;
        std::uint32_t leaf = ~0u;  ///< leaf: index into leafSpan_
    };
    std::uint32_t build(std::uint32_t begin, std::uint32_t end);
    void buildGrid();
    /// The cells a coordinate range covers along one axis (axis 0: x, 1: y).
    void cellRange(int axis, double low, double high, int& first, int& last) const;
    template <typename Visit>
    void forEachOverlappingLeaf(const ImageBox& query, Visit&& visit) const;

    SurfaceKind kind_;
    glm::dvec3 apex_{0.0};
    glm::dvec3 axis_{0.0, 0.0, 1.0}, e1_{1.0, 0.0, 0.0}, e2_{0.0, 1.0, 0.0};
    bool unbounded_ = false;
    std::size_t spanCount_ = 0;
    std::vector<ImageBox> leafBoxes_;
    std::vector<std::uint32_t> leafSpan_;
    std::vector<Node> nodes_;
    /// A uniform grid over the image's box: per cell, a bit per leaf whose
    /// box reaches into it, so that a small query (an edge's box) reads a
    /// cell or two instead of walking the tree. Empty when there are too
    /// many leaves for it.
    int gridSize_ = 0;                ///< cells along each axis
    std::size_t gridWords_ = 0;       ///< 64-bit words per cell
    glm::dvec2 gridScale_{0.0};       ///< cells per unit along x, y
    std::vector<std::uint64_t> grid_;  ///< cell (x + y * gridSize_) at word gridWords_ * cell
};

struct CandidateResult {
    std::vector<std::uint32_t> triangles;  ///< increasing triangle indices
};

/// A bounding-box tree over a mesh's triangles, built once per mesh
/// (prepareMesh), so that a cut tests the few boxes near the surface's image
/// instead of every vertex. Each leaf lists its triangles' distinct corners,
/// so that a cut projects a vertex once per leaf, not once per triangle
/// around it (about 6). About 11 bytes per triangle and a node (64 bytes)
/// per leaf and inner node (17.8 bytes per triangle in all on bunny-8k).
struct TriangleTree {
    struct Node {
        glm::dvec3 min{0.0}, max{0.0};
        std::uint32_t first = 0;  ///< leaf: first index into `order`; inner: the right child (the left is next)
        std::uint32_t count = 0;  ///< leaf: how many triangles; 0 for an inner node
        std::uint32_t firstVertex = 0;  ///< leaf: first index into `vertices`
        std::uint32_t vertexCount = 0;  ///< leaf: how many distinct corners its triangles have
    };
    /// A leaf holds at most this many triangles, so that its distinct corners
    /// are numbered by a byte (a larger group is split into leaves of this size).
    static constexpr std::uint32_t kMaxLeafTriangles = 85;
    std::vector<Node> nodes;            ///< depth first; node 0 is the root (none for an empty mesh)
    std::vector<std::uint32_t> order;   ///< triangles, each leaf's contiguous
    std::vector<std::uint32_t> vertices;  ///< mesh vertex ids, each leaf's distinct corners contiguous
    /// Per entry of `order`, its three corners (mesh.indices order) as
    /// offsets into its leaf's range of `vertices`.
    std::vector<std::array<std::uint8_t, 3>> corners;
};
/// Precondition: checkMeshData(mesh) == None.
[[nodiscard]] TriangleTree buildTriangleTree(const Mesh& mesh);
/// The same over given groups of nearby triangles, one group per leaf (CSR:
/// group g is groupTriangles[groupBegin[g] .. groupBegin[g + 1]), every
/// triangle in one group): prepareMesh passes the split's patches, so the
/// tree sorts a few boxes per 64 triangles instead of every triangle.
[[nodiscard]] TriangleTree buildTriangleTree(const Mesh& mesh, const std::vector<std::uint32_t>& groupBegin,
                                             const std::vector<std::uint32_t>& groupTriangles);

/// Preconditions: checkMeshData(mesh) == None. Empty mesh: no candidates.
/// Triangles partly behind a cone's apex are always candidates
/// (conservative); wholly behind, never.
[[nodiscard]] CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image);
/// The same set, found through the mesh's tree (tree = buildTriangleTree(mesh)).
/// parallel: the subtrees are shared with the module's helper thread (the
/// same set either way; see CutOptions::parallel).
[[nodiscard]] CandidateResult findCandidates(const Mesh& mesh, const SurfaceImage& image, const TriangleTree& tree,
                                             bool parallel = false);

}  // namespace freecut
