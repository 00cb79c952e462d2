#include "freecut/cut/split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/validate.h"
#include "background.h"
#include "edge_key_table.h"
#include "polygon_triangulate.h"
#include "polyline_crossings.h"
#include "radix_sort.h"
#include "ring_index.h"
#include "union_find.h"

namespace freecut {

namespace {

std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// The mesh being built: the input's vertices (read in place, never copied)
// followed by the new ones, with a topological (welded) id per vertex.
// Vertex v < input.vertexCount() is the input's; later ones are in `added`.
class RefinedMesh {
public:
    RefinedMesh(const Mesh& input, const Welding& welding, const CutPaths& paths)
        : input_(input),
          paths_(paths),
          inputVertices_(static_cast<std::uint32_t>(input.vertexCount())),
          canonical_(welding.canonical),
          firstCopy_(paths.crossings.size(), ~0u) {
        crossingWeldedBase_ = welding.weldedCount;
        interiorWeldedBase_ = crossingWeldedBase_ + static_cast<std::uint32_t>(paths.crossings.size());
        weldedCount = interiorWeldedBase_ + static_cast<std::uint32_t>(paths.interior.size());
    }

    [[nodiscard]] std::uint32_t weldedOf(const PathNode& node) const {
        switch (node.kind) {
            case PathNode::Kind::Vertex: return node.id;
            case PathNode::Kind::Edge: return crossingWeldedBase_ + node.id;
            case PathNode::Kind::Interior: return interiorWeldedBase_ + node.id;
        }
        return 0;
    }

    [[nodiscard]] std::size_t vertexCount() const { return inputVertices_ + added.positions.size(); }
    [[nodiscard]] std::uint32_t inputVertexCount() const { return inputVertices_; }
    [[nodiscard]] const Mesh& input() const { return input_; }
    [[nodiscard]] std::uint32_t welded(std::uint32_t v) const {
        return v < inputVertices_ ? canonical_[v] : addedWelded_[v - inputVertices_];
    }
    [[nodiscard]] const glm::dvec3& position(std::uint32_t v) const { return at(&Mesh::positions, v); }
    /// The attribute array `member` of vertex v (present when the input has it).
    template <typename T>
    [[nodiscard]] const T& at(std::vector<T> Mesh::*member, std::uint32_t v) const {
        return v < inputVertices_ ? (input_.*member)[v] : (added.*member)[v - inputVertices_];
    }

    /// The vertex for an edge crossing as seen from one triangle, whose
    /// corners on that edge are the stored vertices `fromLow`, `fromHigh`
    /// (at the crossing's low and high welded ends). Seams get one vertex per
    /// attribute pair; all share the crossing's exact position.
    std::uint32_t crossingVertex(std::uint32_t crossing, std::uint32_t fromLow, std::uint32_t fromHigh) {
        std::uint32_t* link = &firstCopy_[crossing];
        for (; *link != ~0u; link = &copies_[*link].next) {
            const SeamCopy& copy = copies_[*link];
            if (copy.fromLow == fromLow && copy.fromHigh == fromHigh) return copy.vertex;
        }
        const EdgeCrossing& c = paths_.crossings[crossing];
        const double t = c.hit.t;
        const std::uint32_t v = addVertex(c.hit.point, weldedOf({PathNode::Kind::Edge, crossing}));
        interpolate(v, {fromLow, fromHigh}, {1.0 - t, t});
        *link = static_cast<std::uint32_t>(copies_.size());
        copies_.push_back({fromLow, fromHigh, v, ~0u});
        return v;
    }

    std::uint32_t interiorVertex(std::uint32_t interior, const std::uint32_t corners[3]) {
        const InteriorPoint& p = paths_.interior[interior];
        const std::uint32_t v = addVertex(p.position, weldedOf({PathNode::Kind::Interior, interior}));
        interpolate3(v, corners, p.barycentric);
        return v;
    }

    /// Room for `count` more vertices (and as many seam copies) before an array grows.
    void reserve(std::size_t count) {
        const std::size_t total = added.positions.size() + count;
        added.positions.reserve(total);
        addedWelded_.reserve(total);
        if (input_.hasNormals()) added.normals.reserve(total);
        if (input_.hasUVs()) added.uvs.reserve(total);
        if (input_.hasTangents()) added.tangents.reserve(total);
        if (input_.hasColors()) added.colors.reserve(total);
        copies_.reserve(copies_.size() + count);
    }

    /// A copy of vertex v with the same attributes and a new topological id.
    std::uint32_t cloneVertex(std::uint32_t v, std::uint32_t topologicalId) {
        const std::uint32_t copy = addVertex(position(v), topologicalId);
        copyAttributes(copy, v);
        return copy;
    }

    Mesh added;  ///< the new vertices' positions and attributes (no triangles)
    std::uint32_t weldedCount = 0;

private:
    std::uint32_t addVertex(const glm::dvec3& position, std::uint32_t topologicalId) {
        const auto v = static_cast<std::uint32_t>(vertexCount());
        added.positions.push_back(position);
        addedWelded_.push_back(topologicalId);
        if (input_.hasNormals()) added.normals.emplace_back(0.0f);
        if (input_.hasUVs()) added.uvs.emplace_back(0.0f);
        if (input_.hasTangents()) added.tangents.emplace_back(0.0f);
        if (input_.hasColors()) added.colors.emplace_back(0.0f);
        return v;
    }

    template <typename T>
    T& addedAt(std::vector<T> Mesh::*member, std::uint32_t v) {
        return (added.*member)[v - inputVertices_];
    }

    void copyAttributes(std::uint32_t to, std::uint32_t from) {
        if (input_.hasNormals()) addedAt(&Mesh::normals, to) = at(&Mesh::normals, from);
        if (input_.hasUVs()) addedAt(&Mesh::uvs, to) = at(&Mesh::uvs, from);
        if (input_.hasTangents()) addedAt(&Mesh::tangents, to) = at(&Mesh::tangents, from);
        if (input_.hasColors()) addedAt(&Mesh::colors, to) = at(&Mesh::colors, from);
    }

    void interpolate(std::uint32_t v, std::pair<std::uint32_t, std::uint32_t> from, std::pair<double, double> w) {
        const std::uint32_t corners[3] = {from.first, from.second, from.second};
        interpolate3(v, corners, {w.first, w.second, 0.0});
    }

    // Corners are input vertices (the crossed triangle's own).
    template <typename T>
    static T blend(const std::vector<T>& values, const std::uint32_t corners[3], const glm::dvec3& w) {
        return static_cast<float>(w.x) * values[corners[0]] + static_cast<float>(w.y) * values[corners[1]] +
               static_cast<float>(w.z) * values[corners[2]];
    }

    void interpolate3(std::uint32_t v, const std::uint32_t corners[3], const glm::dvec3& w) {
        if (input_.hasNormals()) {
            const glm::vec3 n = blend(input_.normals, corners, w);
            const float length = glm::length(n);
            addedAt(&Mesh::normals, v) = length > 0.0f ? n / length : input_.normals[corners[0]];
        }
        if (input_.hasUVs()) addedAt(&Mesh::uvs, v) = blend(input_.uvs, corners, w);
        if (input_.hasColors()) addedAt(&Mesh::colors, v) = blend(input_.colors, corners, w);
        if (input_.hasTangents()) {
            glm::vec4 tangent = blend(input_.tangents, corners, w);
            const glm::vec3 xyz(tangent);
            const float length = glm::length(xyz);
            const glm::vec4& fallback = input_.tangents[corners[0]];
            addedAt(&Mesh::tangents, v) = length > 0.0f ? glm::vec4(xyz / length, fallback.w) : fallback;
        }
    }

    const Mesh& input_;
    const CutPaths& paths_;
    std::uint32_t inputVertices_ = 0;
    // Per vertex: its topological id, the welding's for the input's (not
    // copied: the copy and its growth were 0.17x the knot's mesh at the
    // cut's peak), then the new ones'.
    const std::vector<std::uint32_t>& canonical_;
    std::vector<std::uint32_t> addedWelded_;
    std::uint32_t crossingWeldedBase_ = 0;
    std::uint32_t interiorWeldedBase_ = 0;
    // A crossing's vertices, one per pair of stored vertices it is seen
    // from (several only on a seam): a chain per crossing through copies_.
    struct SeamCopy {
        std::uint32_t fromLow, fromHigh, vertex;
        std::uint32_t next;  // the crossing's next copy in copies_, ~0u: none
    };
    std::vector<std::uint32_t> firstCopy_;  // per crossing: its first copy in copies_, ~0u: none yet
    std::vector<SeamCopy> copies_;
};

// Crossings on each edge, found by their (low, high) pair: crossings of one
// edge are stored contiguously by the intersection stage. Only crossings a
// chord ends at become vertices: one no loop uses (a tangential touch, or
// the ends of a two-node loop of no area, see cut_paths.cpp) would otherwise
// be a vertex on the edge in one of its triangles and not in the other when
// only one of them is subdivided.
class CrossingsByEdge {
public:
    explicit CrossingsByEdge(const CutPaths& paths) : used_(paths.crossings.size(), 0), ranges_(paths.crossings.size()) {
        for (const TriangleChord& chord : paths.chords) {
            for (const PathNode& node : {chord.start, chord.end}) {
                if (node.kind == PathNode::Kind::Edge) used_[node.id] = 1;
            }
        }
        // Keys are unique: the intersection stage crosses each edge once, into one range.
        for (std::uint32_t c = 0; c < paths.crossings.size();) {
            std::uint32_t end = c + 1;
            while (end < paths.crossings.size() && paths.crossings[end].low == paths.crossings[c].low &&
                   paths.crossings[end].high == paths.crossings[c].high) {
                ++end;
            }
            *ranges_.tryEmplace(pairKey(paths.crossings[c].low, paths.crossings[c].high)).first = {c, end};
            c = end;
        }
    }
    /// The crossings on the edge between welded vertices a != b: [first, second), empty when none.
    [[nodiscard]] std::pair<std::uint32_t, std::uint32_t> find(std::uint32_t a, std::uint32_t b) const {
        const Range* range = ranges_.find(pairKey(a, b));
        return range == nullptr ? std::pair{0u, 0u} : std::pair{range->begin, range->end};
    }
    [[nodiscard]] bool used(std::uint32_t crossing) const { return used_[crossing] != 0; }

private:
    struct Range {
        std::uint32_t begin = 0, end = 0;
    };
    std::vector<std::uint8_t> used_;  // per crossing: a chord ends there
    // By pairKey of the edge's welded ends (never 0: the ends differ). A
    // crossed triangle looks up its three edges: a table, not a bisection
    // of the sorted edges (bunny-8k's rings, 260 k instructions a cut, were
    // mostly those bisections).
    detail::EdgeKeyTable<Range> ranges_;
};

struct HalfEdge {
    int from, to;
};

// What the subdivision of one crossed triangle works in: owned by the split
// and reused from triangle to triangle (cleared, never shrunk), so that once
// the buffers have grown a crossed triangle allocates nothing.
struct SubdivisionScratch {
    struct LocalNode {
        PathNode node;
        int corner = -1;  // 0..2 for the triangle's corners
    };
    std::vector<LocalNode> nodes;            // the ring (corners and edge crossings in order), then interior points
    std::vector<glm::dvec2> planar;          // per node: its place in the triangle's plane
    std::vector<std::uint8_t> onPath;        // per node: on a cut path
    std::vector<int> chordNodes;             // the chords' nodes, chord after chord
    std::vector<std::uint32_t> chordBegin;   // per chord, and one past the last: offsets into chordNodes
    std::vector<std::uint32_t> walkChords;   // chords that subdivide (not along an edge)
    std::vector<std::pair<double, std::uint32_t>> along;  // one edge's crossings by position along it
    std::vector<HalfEdge> halfEdges;
    std::vector<int> outgoingBegin;          // per node, and one past the last: offsets into outgoing
    std::vector<int> outgoing;               // half-edges by their start node, increasing within each
    std::vector<std::uint8_t> used;          // per half-edge: walked
    std::vector<int> regionNodes;            // the regions' node cycles, region after region
    std::vector<std::uint32_t> regionBegin;  // per region, and one past the last
    std::vector<int> ring;                   // triangulatePolygon's working ring
    std::vector<std::array<int, 3>> triangles;  // local node indices
};

// One crossed triangle, subdivided along its chords (in `scratch`).
class TriangleSubdivision {
public:
    using LocalNode = SubdivisionScratch::LocalNode;

    TriangleSubdivision(const Mesh& mesh, const Welding& welding, const CutPaths& paths,
                        const CrossingsByEdge& byEdge, std::uint32_t triangle, SubdivisionScratch& scratch)
        : paths_(paths), s_(scratch) {
        for (int k = 0; k < 3; ++k) {
            stored_[k] = mesh.indices[3 * triangle + k];
            welded_[k] = welding.canonical[stored_[k]];
            corner_[k] = mesh.positions[stored_[k]];
        }
        origin_ = corner_[0];
        const glm::dvec3 normal = glm::cross(corner_[1] - corner_[0], corner_[2] - corner_[0]);
        axisX_ = glm::normalize(corner_[1] - corner_[0]);
        axisY_ = glm::normalize(glm::cross(normal, axisX_));
        s_.nodes.clear();
        s_.planar.clear();
        s_.chordNodes.clear();
        s_.chordBegin.assign(1, 0);
        s_.walkChords.clear();
        buildRing(byEdge);
    }

    /// Adds the chords [begin, end) of this triangle; false if a chord end is not on the ring.
    bool addChords(std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c) {
            const TriangleChord& chord = paths_.chords[c];
            const int from = ringIndexOf(chord.start), to = ringIndexOf(chord.end);
            if (from < 0 || to < 0) return false;
            s_.chordNodes.push_back(from);
            for (std::uint32_t i = chord.interiorBegin; i < chord.interiorEnd; ++i) {
                const InteriorPoint& p = paths_.interior[i];
                s_.chordNodes.push_back(addNode({PathNode::Kind::Interior, i}, p.position, -1));
            }
            s_.chordNodes.push_back(to);
            // A cut along one of the triangle's own edges marks that edge but
            // does not subdivide the triangle.
            const bool straight = chord.interiorBegin == chord.interiorEnd;
            const bool alongEdge = straight && (to == ringAfter(from) || from == ringAfter(to));
            if (!alongEdge) s_.walkChords.push_back(chordCount());
            s_.chordBegin.push_back(static_cast<std::uint32_t>(s_.chordNodes.size()));
        }
        return true;
    }

    /// Two chords crossing each other (other than at shared nodes), or one
    /// crossing itself: a stroke that loops inside one triangle (without it
    /// the face walk found a region bounded by one chord on both sides, and
    /// the caps a region with no piece).
    [[nodiscard]] bool chordsCross() const {
        for (std::uint32_t a = 0; a < chordCount(); ++a) {
            // Most chords turn within a half turn, and those cannot cross themselves.
            const int* nodes = chordNodes(a);
            const auto count = static_cast<std::size_t>(chordNodes(a + 1) - nodes);
            if (count >= 4 && !detail::turnsWithinHalfTurn(s_.planar.data(), nodes, count) && polylinesCross(a, a)) {
                return true;
            }
            for (std::uint32_t b = a + 1; b < chordCount(); ++b) {
                if (polylinesCross(a, b)) return true;
            }
        }
        return false;
    }

    /// Regions as node cycles (counter-clockwise), triangulated into scratch.triangles (local node indices).
    bool triangulate() const {
        s_.triangles.clear();
        if (!traceRegions()) return false;
        // An edge between two cut-path points may also be an edge of the cap
        // (and three such points a cap triangle): the piece's surface and its
        // cap would then touch along it. Avoid such diagonals when possible.
        s_.onPath.resize(s_.nodes.size());
        for (std::size_t i = 0; i < s_.nodes.size(); ++i) s_.onPath[i] = s_.nodes[i].corner < 0;
        for (int node : s_.chordNodes) s_.onPath[node] = 1;
        for (std::size_t r = 0; r + 1 < s_.regionBegin.size(); ++r) {
            if (!detail::triangulatePolygon(s_.planar.data(), s_.regionNodes.data() + s_.regionBegin[r],
                                            s_.regionBegin[r + 1] - s_.regionBegin[r], s_.triangles, s_.ring,
                                            s_.onPath.data())) {
                return false;
            }
        }
        return true;
    }

    [[nodiscard]] const std::vector<LocalNode>& nodes() const { return s_.nodes; }
    [[nodiscard]] std::uint32_t chordCount() const { return static_cast<std::uint32_t>(s_.chordBegin.size() - 1); }
    /// Chord c's nodes: [chordNodes(c), chordNodes(c + 1)).
    [[nodiscard]] const int* chordNodes(std::uint32_t c) const { return s_.chordNodes.data() + s_.chordBegin[c]; }
private:
    int addNode(const PathNode& node, const glm::dvec3& position, int corner) {
        const glm::dvec3 r = position - origin_;
        s_.nodes.push_back({node, corner});
        s_.planar.emplace_back(glm::dot(r, axisX_), glm::dot(r, axisY_));
        return static_cast<int>(s_.nodes.size()) - 1;
    }

    void buildRing(const CrossingsByEdge& byEdge) {
        for (int k = 0; k < 3; ++k) {
            addNode({PathNode::Kind::Vertex, welded_[k]}, corner_[k], k);
            const std::uint32_t a = welded_[k], b = welded_[(k + 1) % 3];
            if (a == b) continue;
            const auto [begin, end] = byEdge.find(a, b);
            s_.along.clear();
            for (std::uint32_t c = begin; c < end; ++c) {
                const double t = paths_.crossings[c].hit.t;
                if (t == 0.0 || t == 1.0) continue;  // snapped: that is the corner itself
                if (!byEdge.used(c)) continue;
                s_.along.emplace_back(a < b ? t : 1.0 - t, c);
            }
            std::sort(s_.along.begin(), s_.along.end());
            for (const auto& [along, c] : s_.along) addNode({PathNode::Kind::Edge, c}, paths_.crossings[c].hit.point, -1);
        }
        ringSize_ = static_cast<int>(s_.nodes.size());
    }

    // Ring node i's neighbours (i in [0, ringSize_)).
    [[nodiscard]] int ringAfter(int i) const { return detail::nextInRing(i, ringSize_); }
    [[nodiscard]] int ringBefore(int i) const { return detail::previousInRing(i, ringSize_); }

    int ringIndexOf(const PathNode& node) const {
        for (int i = 0; i < ringSize_; ++i) {
            if (s_.nodes[i].node == node) return i;
        }
        return -1;
    }

    static double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

    bool segmentsCross(int a0, int a1, int b0, int b1) const {
        if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) return false;
        const glm::dvec2 p = s_.planar[a0], q = s_.planar[a1], r = s_.planar[b0], s = s_.planar[b1];
        const double d1 = cross2(q - p, r - p), d2 = cross2(q - p, s - p);
        const double d3 = cross2(s - r, p - r), d4 = cross2(s - r, q - r);
        return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
    }

    bool polylinesCross(std::uint32_t a, std::uint32_t b) const {
        const int *pa = chordNodes(a), *pb = chordNodes(b);
        const std::ptrdiff_t na = chordNodes(a + 1) - pa, nb = chordNodes(b + 1) - pb;
        for (std::ptrdiff_t i = 0; i + 1 < na; ++i) {
            for (std::ptrdiff_t j = 0; j + 1 < nb; ++j) {
                if (segmentsCross(pa[i], pa[i + 1], pb[j], pb[j + 1])) return true;
            }
        }
        return false;
    }

    // Face walk: with every face on the left of its boundary, the next
    // half-edge at a node is the first one clockwise from the way back.
    bool traceRegions() const {
        if (traceOneChord()) return true;
        std::vector<HalfEdge>& halfEdges = s_.halfEdges;
        halfEdges.clear();
        for (int i = 0; i < ringSize_; ++i) halfEdges.push_back({i, ringAfter(i)});
        for (std::uint32_t c : s_.walkChords) {
            const int* chord = chordNodes(c);
            const std::ptrdiff_t n = chordNodes(c + 1) - chord;
            for (std::ptrdiff_t i = 0; i + 1 < n; ++i) {
                halfEdges.push_back({chord[i], chord[i + 1]});
                halfEdges.push_back({chord[i + 1], chord[i]});
            }
        }
        // Outgoing half-edges per node by a counting sort (increasing within each node).
        const std::size_t nodeCount = s_.nodes.size();
        s_.outgoingBegin.assign(nodeCount + 1, 0);
        for (const HalfEdge& e : halfEdges) ++s_.outgoingBegin[e.from + 1];
        for (std::size_t i = 0; i < nodeCount; ++i) s_.outgoingBegin[i + 1] += s_.outgoingBegin[i];
        s_.outgoing.resize(halfEdges.size());
        for (int h = 0; h < static_cast<int>(halfEdges.size()); ++h) s_.outgoing[s_.outgoingBegin[halfEdges[h].from]++] = h;
        for (std::size_t i = nodeCount; i > 0; --i) s_.outgoingBegin[i] = s_.outgoingBegin[i - 1];
        s_.outgoingBegin[0] = 0;
        s_.used.assign(halfEdges.size(), 0);
        s_.regionNodes.clear();
        s_.regionBegin.assign(1, 0);
        for (int start = 0; start < static_cast<int>(halfEdges.size()); ++start) {
            if (s_.used[start]) continue;
            const std::size_t regionStart = s_.regionNodes.size();
            int h = start;
            for (std::size_t steps = 0; !s_.used[h]; ++steps) {
                if (steps > halfEdges.size()) return false;
                s_.used[h] = 1;
                s_.regionNodes.push_back(halfEdges[h].from);
                h = nextHalfEdge(h);
                if (h < 0) return false;
            }
            if (h != start) return false;
            if (s_.regionNodes.size() - regionStart >= 3) {
                s_.regionBegin.push_back(static_cast<std::uint32_t>(s_.regionNodes.size()));
            } else {
                s_.regionNodes.resize(regionStart);
            }
        }
        return true;
    }

    // The face walk's regions when one chord subdivides the triangle (most
    // crossed triangles), without the walk: the ring up to the chord's first
    // end, the chord, the ring on; then the ring between its ends and the
    // chord back, node for node as the walk gives them. The only choice the
    // walk makes is at a chord end reached along the ring (the chord or the
    // ring on): false, for the walk, unless both ends take the chord.
    bool traceOneChord() const {
        if (s_.walkChords.size() != 1) return false;
        const int* chord = chordNodes(s_.walkChords[0]);
        const auto n = static_cast<int>(chordNodes(s_.walkChords[0] + 1) - chord);
        const int from = chord[0], to = chord[n - 1];
        if (from == to || from >= ringSize_ || to >= ringSize_) return false;
        // Whether the walk, reaching ring node `at` from the node before it, turns into the chord toward `next`.
        auto takesChord = [&](int at, int next) {
            const glm::dvec2 back = s_.planar[ringBefore(at)] - s_.planar[at];
            return turnFrom(back, s_.planar[next] - s_.planar[at], false)
                .before(turnFrom(back, s_.planar[ringAfter(at)] - s_.planar[at], false));
        };
        const int lo = std::min(from, to), hi = std::max(from, to);
        const int afterLo = from == lo ? chord[1] : chord[n - 2];   // the chord's node next to lo
        const int afterHi = from == hi ? chord[1] : chord[n - 2];
        if (!takesChord(lo == 0 ? hi : lo, lo == 0 ? afterHi : afterLo) || !takesChord(lo == 0 ? 0 : hi, lo == 0 ? afterLo : afterHi)) {
            return false;
        }
        // The chord's interior nodes from end `start` to the other.
        auto interior = [&](int start, std::vector<int>& out) {
            if (start == from) {
                for (int i = 1; i + 1 < n; ++i) out.push_back(chord[i]);
            } else {
                for (int i = n - 2; i > 0; --i) out.push_back(chord[i]);
            }
        };
        std::vector<int>& nodes = s_.regionNodes;
        nodes.clear();
        s_.regionBegin.assign(1, 0);
        auto close = [&](std::size_t start) {
            if (nodes.size() - start >= 3) {
                s_.regionBegin.push_back(static_cast<std::uint32_t>(nodes.size()));
            } else {
                nodes.resize(start);
            }
        };
        if (lo != 0) {
            for (int i = 0; i <= lo; ++i) nodes.push_back(i);
            interior(lo, nodes);
            for (int i = hi; i < ringSize_; ++i) nodes.push_back(i);
            close(0);
            const std::size_t second = nodes.size();
            for (int i = lo; i <= hi; ++i) nodes.push_back(i);
            interior(hi, nodes);
            close(second);
        } else {
            for (int i = 0; i <= hi; ++i) nodes.push_back(i);
            interior(hi, nodes);
            close(0);
            const std::size_t second = nodes.size();
            for (int i = hi; i < ringSize_; ++i) nodes.push_back(i);
            nodes.push_back(0);
            interior(0, nodes);
            close(second);
        }
        return true;
    }

    // How far clockwise a half-edge turns from the way back, ordered without
    // an angle: the turn atan2(y, x) (x = dot(out, back), y = cross(out,
    // back)) taken in (0, 2pi] is in the first half-turn (0, pi] when y > 0
    // or y is a zero with x negative, in (pi, 2pi] otherwise; within a
    // half-turn the cross product of the (x, y) pairs orders them. The way
    // back itself comes last.
    struct Turn {
        int rank;  // 0: first half-turn, 1: second, 2: the way back
        double x, y;
        [[nodiscard]] bool before(const Turn& o) const {
            if (rank != o.rank) return rank < o.rank;
            return rank < 2 && x * o.y - y * o.x > 0.0;
        }
    };

    static Turn turnFrom(const glm::dvec2& back, const glm::dvec2& out, bool wayBack) {
        Turn turn{0, glm::dot(out, back), cross2(out, back)};
        if (wayBack) {
            turn.rank = 2;
        } else if (!(turn.y > 0.0 || (turn.y == 0.0 && std::signbit(turn.x)))) {
            turn.rank = 1;
        }
        return turn;
    }

    int nextHalfEdge(int h) const {
        const std::vector<HalfEdge>& halfEdges = s_.halfEdges;
        const int at = halfEdges[h].to;
        const glm::dvec2 back = s_.planar[halfEdges[h].from] - s_.planar[at];
        int best = -1;
        Turn bestTurn{};
        for (int i = s_.outgoingBegin[at]; i < s_.outgoingBegin[at + 1]; ++i) {
            const int candidate = s_.outgoing[i];
            const glm::dvec2 out = s_.planar[halfEdges[candidate].to] - s_.planar[at];
            const Turn turn = turnFrom(back, out, halfEdges[candidate].to == halfEdges[h].from);
            if (best < 0 || turn.before(bestTurn)) {
                best = candidate;
                bestTurn = turn;
            }
        }
        return best;
    }

    const CutPaths& paths_;
    SubdivisionScratch& s_;
    std::uint32_t stored_[3]{};
    std::uint32_t welded_[3]{};
    glm::dvec3 corner_[3];
    glm::dvec3 origin_{0.0}, axisX_{1.0, 0.0, 0.0}, axisY_{0.0, 1.0, 0.0};
    int ringSize_ = 0;
};

}  // namespace

namespace {

struct SplitContext {
    const Mesh& input;
    const CutPaths& paths;
    RefinedMesh refined;
    std::vector<std::uint8_t> replaced;       // per input triangle
    std::vector<std::uint32_t> newIndices;     // triangles from subdivisions
    std::vector<MaterialSlot> newMaterials;
    std::vector<std::uint64_t> markedEdges;    // welded pairs along the cut (sorted, unique at the end)
    std::vector<std::int64_t> vertexOf;        // per node of the triangle being output: its vertex, -1 until made
};

// The subdivisions of a run of crossed triangles, in order, as local node
// indices: what subdividing a triangle needs of nothing but its inputs, so
// that runs are subdivided on both threads; their vertices and triangles
// are then made in order on one (emitSubdivision), as if done one by one.
struct SubdivisionRun {
    using LocalNode = SubdivisionScratch::LocalNode;
    struct Triangle {
        std::uint32_t triangle = 0;
        SplitStatus status = SplitStatus::Ok;
        std::uint32_t degenerate = 0;  // its new triangles below the degenerate area
        // One past its last element in each array below (it begins where the previous ends).
        std::uint32_t nodeEnd = 0, triangleEnd = 0, chordEnd = 0;
    };
    std::vector<Triangle> triangles;
    std::vector<LocalNode> nodes;
    std::vector<std::array<int, 3>> faces;   // local node indices
    std::vector<std::uint32_t> chordEnds;    // per chord: one past its last node in chordNodes
    std::vector<int> chordNodes;

    /// Room for `crossed` crossed triangles of the usual kind (one chord
    /// between two edges: a ring of five, three new triangles), so that the
    /// arrays rarely grow.
    void reserve(std::size_t crossed) {
        triangles.reserve(crossed);
        nodes.reserve(kTypicalNodes * crossed);
        faces.reserve(kTypicalFaces * crossed);
        chordEnds.reserve(crossed);
        chordNodes.reserve(kTypicalChordNodes * crossed);
    }
    static constexpr std::size_t kTypicalNodes = 5, kTypicalFaces = 3, kTypicalChordNodes = 2;
};

/// The fewest crossed triangles one task subdivides (bunny-8k: 303 in all,
/// about 1 us each; detail::guidedPartEnds: long runs first, short last),
/// each run long against the ~1 us of queuing it.
constexpr std::size_t kMinRunTriangles = 8;

// Where a node of crossed triangle t is: the position its output vertex gets (outputVertex).
const glm::dvec3& nodePosition(const Mesh& mesh, const CutPaths& paths, std::uint32_t t,
                               const SubdivisionRun::LocalNode& node) {
    switch (node.node.kind) {
        case PathNode::Kind::Edge: return paths.crossings[node.node.id].hit.point;
        case PathNode::Kind::Interior: return paths.interior[node.node.id].position;
        case PathNode::Kind::Vertex: break;
    }
    return mesh.positions[mesh.indices[3 * std::size_t{t} + static_cast<std::size_t>(node.corner)]];
}

// Subdivides the crossed triangle of chords [chordBegin, chordEnd) into `run`,
// counting its new triangles smaller than `degenerateArea` (world units squared).
void subdivideTriangle(const Mesh& mesh, const Welding& welding, const CutPaths& paths, const CrossingsByEdge& byEdge,
                       std::size_t chordBegin, std::size_t chordEnd, double degenerateArea, SubdivisionScratch& scratch,
                       SubdivisionRun& run) {
    SubdivisionRun::Triangle record;
    record.triangle = paths.chords[chordBegin].triangle;
    TriangleSubdivision sub(mesh, welding, paths, byEdge, record.triangle, scratch);
    if (!sub.addChords(chordBegin, chordEnd)) {
        record.status = SplitStatus::TopologyFailure;
    } else if (sub.chordsCross()) {
        record.status = SplitStatus::SelfIntersecting;
    } else if (!sub.triangulate()) {
        record.status = SplitStatus::TopologyFailure;
    } else {
        run.nodes.insert(run.nodes.end(), sub.nodes().begin(), sub.nodes().end());
        run.faces.insert(run.faces.end(), scratch.triangles.begin(), scratch.triangles.end());
        for (const std::array<int, 3>& tri : scratch.triangles) {
            const glm::dvec3& pa = nodePosition(mesh, paths, record.triangle, sub.nodes()[tri[0]]);
            const glm::dvec3& pb = nodePosition(mesh, paths, record.triangle, sub.nodes()[tri[1]]);
            const glm::dvec3& pc = nodePosition(mesh, paths, record.triangle, sub.nodes()[tri[2]]);
            if (0.5 * glm::length(glm::cross(pb - pa, pc - pa)) < degenerateArea) ++record.degenerate;
        }
        for (std::uint32_t c = 0; c < sub.chordCount(); ++c) {
            run.chordNodes.insert(run.chordNodes.end(), sub.chordNodes(c), sub.chordNodes(c + 1));
            run.chordEnds.push_back(static_cast<std::uint32_t>(run.chordNodes.size()));
        }
    }
    record.nodeEnd = static_cast<std::uint32_t>(run.nodes.size());
    record.triangleEnd = static_cast<std::uint32_t>(run.faces.size());
    record.chordEnd = static_cast<std::uint32_t>(run.chordEnds.size());
    run.triangles.push_back(record);
}

// The output vertex of a node of crossed triangle t (stored corners `stored`).
std::uint32_t outputVertex(SplitContext& ctx, const Welding& welding, const std::uint32_t stored[3],
                           const SubdivisionRun::LocalNode& node) {
    switch (node.node.kind) {
        case PathNode::Kind::Vertex: return stored[node.corner];
        case PathNode::Kind::Edge: {
            // The stored vertices of this triangle at the crossing's low and high ends.
            const EdgeCrossing& c = ctx.paths.crossings[node.node.id];
            std::uint32_t low = stored[0], high = stored[0];
            for (int k = 0; k < 3; ++k) {
                if (welding.canonical[stored[k]] == c.low) low = stored[k];
                if (welding.canonical[stored[k]] == c.high) high = stored[k];
            }
            return ctx.refined.crossingVertex(node.node.id, low, high);
        }
        case PathNode::Kind::Interior: return ctx.refined.interiorVertex(node.node.id, stored);
    }
    return 0;
}

// The vertices, triangles and marked edges of run's triangle i.
void emitSubdivision(SplitContext& ctx, const Welding& welding, const SubdivisionRun& run, std::size_t i,
                     SplitResult& result) {
    const SubdivisionRun::Triangle& record = run.triangles[i];
    const SubdivisionRun::Triangle from = i == 0 ? SubdivisionRun::Triangle{} : run.triangles[i - 1];  // where its elements begin
    const std::uint32_t t = record.triangle;
    const std::uint32_t stored[3] = {ctx.input.indices[3 * std::size_t{t}], ctx.input.indices[3 * std::size_t{t} + 1],
                                     ctx.input.indices[3 * std::size_t{t} + 2]};
    const SubdivisionRun::LocalNode* nodes = run.nodes.data() + from.nodeEnd;
    std::vector<std::int64_t>& vertexOf = ctx.vertexOf;
    vertexOf.assign(record.nodeEnd - from.nodeEnd, -1);
    auto vertexFor = [&](int n) {
        if (vertexOf[n] < 0) vertexOf[n] = outputVertex(ctx, welding, stored, nodes[n]);
        return static_cast<std::uint32_t>(vertexOf[n]);
    };
    const MaterialSlot material = ctx.input.material(t);
    const RefinedMesh& refined = ctx.refined;
    for (std::uint32_t f = from.triangleEnd; f < record.triangleEnd; ++f) {
        const std::array<int, 3>& tri = run.faces[f];
        const std::uint32_t a = vertexFor(tri[0]), b = vertexFor(tri[1]), c = vertexFor(tri[2]);
        ctx.newIndices.insert(ctx.newIndices.end(), {a, b, c});
        ctx.newMaterials.push_back(material);
    }
    result.degenerateTriangles += record.degenerate;
    std::uint32_t chordStart = from.chordEnd == 0 ? 0 : run.chordEnds[from.chordEnd - 1];
    for (std::uint32_t c = from.chordEnd; c < record.chordEnd; ++c) {
        for (std::uint32_t k = chordStart; k + 1 < run.chordEnds[c]; ++k) {
            const std::uint32_t wa = refined.weldedOf(nodes[run.chordNodes[k]].node);
            const std::uint32_t wb = refined.weldedOf(nodes[run.chordNodes[k + 1]].node);
            ctx.markedEdges.push_back(pairKey(wa, wb));
        }
        chordStart = run.chordEnds[c];
    }
    ctx.replaced[t] = 1;
    result.newTriangles += record.triangleEnd - from.triangleEnd;
    ++result.boundary.splitTriangles;
}

// Every crossed triangle subdivided (runs of them on both threads when
// parallel), then output in order. Returns the first failed triangle's
// status, as a one-by-one subdivision stopping there would.
SplitStatus subdivideCrossedTriangles(SplitContext& ctx, const Welding& welding, double degenerateArea, bool parallel,
                                      const std::function<void()>& onQueued, SplitResult& result) {
    const CutPaths& paths = ctx.paths;
    // Each crossed triangle's chords are contiguous: the first of each.
    std::vector<std::uint32_t> firstChord;
    firstChord.reserve(paths.chords.size() + 1);
    for (std::uint32_t c = 0; c < paths.chords.size(); ++c) {
        if (c == 0 || paths.chords[c].triangle != paths.chords[c - 1].triangle) firstChord.push_back(c);
    }
    firstChord.push_back(static_cast<std::uint32_t>(paths.chords.size()));
    const std::size_t crossed = firstChord.size() - 1;
    const CrossingsByEdge byEdge(paths);
    const detail::PartRanges runRanges(crossed, kMinRunTriangles, parallel);
    std::vector<detail::CacheLinePadded<SubdivisionRun>> runs(runRanges.size());
    {
        detail::TaskGroup tasks(parallel && runs.size() > 1);
        for (std::size_t r = 0; r < runs.size(); ++r) {
            tasks.run([&, r] {
                // Kept by each thread from run to run and cut to cut: once grown, a subdivision allocates nothing.
                thread_local SubdivisionScratch scratch;
                SubdivisionRun& run = runs[r].value;
                run.reserve(runRanges.end(r) - runRanges.begin(r));
                for (std::size_t i = runRanges.begin(r); i < runRanges.end(r); ++i) {
                    subdivideTriangle(ctx.input, welding, paths, byEdge, firstChord[i], firstChord[i + 1], degenerateArea,
                                      scratch, run);
                }
            });
        }
        if (onQueued) onQueued();
        tasks.wait();
    }
    // The emit's arrays sized once: at most a vertex per node off the corners, a marked edge per chord segment.
    std::size_t offCorners = 0, faces = 0, segments = 0;
    for (const auto& [run] : runs) {
        for (const SubdivisionRun::LocalNode& node : run.nodes) offCorners += node.corner < 0 ? 1 : 0;
        faces += run.faces.size();
        segments += run.chordNodes.size() - run.chordEnds.size();
    }
    ctx.refined.reserve(offCorners);
    ctx.newIndices.reserve(3 * faces);
    ctx.newMaterials.reserve(faces);
    ctx.markedEdges.reserve(segments);
    for (const auto& [run] : runs) {
        for (std::size_t i = 0; i < run.triangles.size(); ++i) {
            if (run.triangles[i].status != SplitStatus::Ok) return run.triangles[i].status;
            emitSubdivision(ctx, welding, run, i, result);
        }
    }
    return SplitStatus::Ok;
}

/// Fan edge groups beyond half the fan edges that their table holds before
/// it grows (a few edges of one loop triangle each, on a mesh with a boundary).
constexpr std::size_t kFanGroupSlack = 16;

/// Triangles one task of the pieces' clean-patch copy handles at most:
/// bunny-8k's larger piece makes several, so both threads share it, and
/// each is ~5 us of work against the ~0.3 us of queuing it.
constexpr std::uint32_t kPieceChunkTriangles = 2048;

// Opens the refined mesh along the marked edges and takes it apart.
class PieceSeparator {
public:
    /// Triangles are numbered as the input's (those in `replaced` are gone)
    /// followed by the subdivisions' (`newIndices`, `newMaterials`): the
    /// input's are read in place, never copied.
    PieceSeparator(RefinedMesh& refined, const SplitTopology& topology, const std::vector<std::uint8_t>& replaced,
                   const std::vector<std::uint32_t>& newIndices, const std::vector<MaterialSlot>& newMaterials,
                   const std::vector<std::uint64_t>& marked, std::vector<std::uint32_t> replacedList)
        : replacedList_(std::move(replacedList)), refined_(refined), input_(refined.input()), topology_(topology), replaced_(replaced),
          newIndices_(newIndices), newMaterials_(newMaterials), marked_(marked),
          inputTriangles_(static_cast<std::uint32_t>(refined.input().triangleCount())),
          inputWelded_(static_cast<std::uint32_t>(topology.aroundBegin.size() - 1)),
          triangleCount_(inputTriangles_ + static_cast<std::uint32_t>(newIndices.size() / 3)) {}

    void run(const CutPaths& paths, const PieceRoom& room, const SplitBoundaryCallback& onBoundary, bool parallel,
             SplitResult& result) {
        findLoopTriangles();
        indexLocalTriangles();
        // The triangles off the loops are joined without the fans: the
        // clean patches' flood by the other thread (the caps', when they
        // reach the boundary) as this one joins the dirty patches' triangles
        // (in its warm cache: 45 us here against 112 us there in a traced
        // bunny-8k cut) and splits the fans.
        prepareLabels();
        // The loop point edges too, first: the caps need them with the
        // boundary, and they read only what is made by now (nothing this
        // thread writes until the fans clone vertices). When this thread is
        // the slower one (the caps waiting 50-80 us for the boundary in
        // traced bunny-8k cuts), the caps' thread makes them meanwhile.
        detail::TaskGroup pointEdges(parallel);
        pointEdges.run([&] { findLoopPointEdges(paths, result.boundary); });
        detail::TaskGroup offLoops(parallel);
        offLoops.run([this] { floodCleanPatches(); });
        joinDirtyPatchTriangles();
        collectFanEdges();
        findSegmentNormals(paths, result.boundary);
        pointEdges.wait();
        if (onBoundary) onBoundary(result.boundary);
        splitFans();
        offLoops.wait();
        labelPieces();
        releaseLabelling();
        buildPieces(paths, room, parallel, result);
    }

private:
    // 16 bytes: a cut's fan edges are among its largest temporaries.
    struct FanEdge {
        std::uint64_t key;
        std::uint32_t localTriangle;
        std::uint8_t corner;   // the edge runs from this corner to the next
        std::uint8_t fromLow;  // 1: it runs from the key's lower welded id (before any vertex is cloned)
        /// The welded id the edge runs from.
        [[nodiscard]] std::uint32_t from() const {
            return fromLow ? static_cast<std::uint32_t>(key >> 32) : static_cast<std::uint32_t>(key);
        }
    };

    /// Corner k of triangle t as made (before the separator clones any vertex).
    [[nodiscard]] std::uint32_t madeCorner(std::uint32_t t, int k) const {
        return t < inputTriangles_ ? input_.indices[3 * t + k] : newIndices_[3 * (t - inputTriangles_) + k];
    }
    /// Corner k of triangle t, whose index in loopTriangles_ is `local` (-1: not on a loop).
    [[nodiscard]] std::uint32_t corner(std::uint32_t t, int k, std::int64_t local) const {
        return local >= 0 ? loopCorners_[3 * local + k] : madeCorner(t, k);
    }
    [[nodiscard]] std::uint32_t weldedAtLoop(std::uint32_t local, int k) const {
        return refined_.welded(loopCorners_[3 * local + k]);
    }
    [[nodiscard]] MaterialSlot materialOf(std::uint32_t t) const {
        return t < inputTriangles_ ? input_.material(t) : newMaterials_[t - inputTriangles_];
    }

    // Triangles with a corner on a loop: the input's found around the loop's
    // input vertices (never by a pass over the mesh), then the new ones.
    void findLoopTriangles() {
        onLoop_.assign(refined_.weldedCount, 0);
        for (std::uint64_t key : marked_) {
            onLoop_[static_cast<std::uint32_t>(key >> 32)] = 1;
            onLoop_[static_cast<std::uint32_t>(key)] = 1;
        }
        for (std::uint64_t key : marked_) {
            for (const std::uint32_t w : {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)}) {
                if (w >= inputWelded_) continue;
                for (std::uint32_t i = topology_.aroundBegin[w]; i < topology_.aroundBegin[w + 1]; ++i) {
                    if (!replaced_[topology_.around[i]]) loopTriangles_.push_back(topology_.around[i]);
                }
            }
        }
        std::sort(loopTriangles_.begin(), loopTriangles_.end());
        loopTriangles_.erase(std::unique(loopTriangles_.begin(), loopTriangles_.end()), loopTriangles_.end());
        loopCorners_.reserve(3 * (loopTriangles_.size() + (triangleCount_ - inputTriangles_)));
        for (std::uint32_t t : loopTriangles_) {
            for (int k = 0; k < 3; ++k) loopCorners_.push_back(madeCorner(t, k));
        }
        for (std::uint32_t t = inputTriangles_; t < triangleCount_; ++t) {
            const std::uint32_t a = madeCorner(t, 0), b = madeCorner(t, 1), c = madeCorner(t, 2);
            if (!onLoop_[refined_.welded(a)] && !onLoop_[refined_.welded(b)] && !onLoop_[refined_.welded(c)]) continue;
            loopTriangles_.push_back(t);
            loopCorners_.insert(loopCorners_.end(), {a, b, c});
        }
    }

    void collectFanEdges() {
        // Each loop triangle's welded corners and their loop flags read once
        // (an edge is a fan edge when either end is on a loop); at most three
        // edges a triangle, reserved so rather than counted in a pass first.
        fanEdges_.reserve(3 * loopTriangles_.size());
        for (std::uint32_t local = 0; local < loopTriangles_.size(); ++local) {
            std::array<std::uint32_t, 3> welded{};
            std::array<bool, 3> onLoop{};
            for (int k = 0; k < 3; ++k) {
                welded[k] = weldedAtLoop(local, k);
                onLoop[k] = onLoop_[welded[k]] != 0;
            }
            for (int k = 0; k < 3; ++k) {
                const int k1 = k == 2 ? 0 : k + 1;
                if (!onLoop[k] && !onLoop[k1]) continue;
                const std::uint32_t a = welded[k], b = welded[k1];
                fanEdges_.push_back({pairKey(a, b), local, static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(a < b ? 1 : 0)});
            }
        }
        // Grouped by key (no sort: a table), each group's edges in the order made.
        // On a closed mesh each fan edge is one of two (its edge's two loop
        // triangles): half as many groups (the table grows if not), and a
        // table half the size to fill (bunny-8k's: 64 KiB, not 128).
        const std::size_t groups = fanEdges_.size() / 2 + kFanGroupSlack;
        fanGroupOf_ = detail::EdgeKeyTable<std::uint32_t>(groups);
        fanGroups_.reserve(groups);
        for (std::uint32_t i = 0; i < fanEdges_.size(); ++i) {
            auto [group, inserted] = fanGroupOf_.tryEmplace(fanKey(fanEdges_[i].key));
            if (inserted) {
                *group = static_cast<std::uint32_t>(fanGroups_.size());
                fanGroups_.push_back({i, 0, 0, false});
            }
            FanEdgeGroup& g = fanGroups_[*group];
            if (g.count++ == 1) g.second = i;
        }
        for (std::uint64_t key : marked_) {
            if (const std::uint32_t* group = fanGroupOf_.find(fanKey(key))) fanGroups_[*group].marked = true;
        }
    }

    // Corners around a path vertex stay together across every unmarked
    // manifold edge; each resulting group is one side of the cut there.
    void splitFans() {
        detail::UnionFind& corners = fanCorners_;
        corners.reset(3 * loopTriangles_.size());
        // The groups are not in key order, but the fans (the sets joined) do not depend on the order.
        for (const FanEdgeGroup& group : fanGroups_) {
            if (group.count != 2 || group.marked) continue;
            const FanEdge& e1 = fanEdges_[group.first];
            const FanEdge& e2 = fanEdges_[group.second];
            for (int end = 0; end < 2; ++end) {
                const std::uint32_t vertex = weldedAtLoop(e1.localTriangle, (e1.corner + end) % 3);
                if (!onLoop_[vertex]) continue;
                const int k2 = weldedAtLoop(e2.localTriangle, e2.corner) == vertex ? e2.corner : (e2.corner + 1) % 3;
                corners.unite(3 * e1.localTriangle + (e1.corner + end) % 3, 3 * e2.localTriangle + k2);
            }
        }
        // One topological id per group, numbered in corner order.
        const auto cornerCount = static_cast<std::uint32_t>(3 * loopTriangles_.size());
        std::vector<std::uint32_t> groupOfRoot(cornerCount, ~0u);
        std::vector<std::uint64_t> vertexCorners;  // (stored vertex << 32 | corner) of every corner on a loop
        vertexCorners.reserve(cornerCount);
        cornerTopology_.assign(cornerCount, ~0u);
        std::uint32_t nextId = refined_.weldedCount;
        for (std::uint32_t c = 0; c < cornerCount; ++c) {
            const std::uint32_t vertex = loopCorners_[c];
            if (!onLoop_[refined_.welded(vertex)]) continue;
            std::uint32_t& group = groupOfRoot[corners.find(c)];
            if (group == ~0u) group = nextId++;
            cornerTopology_[c] = group;
            vertexCorners.push_back((static_cast<std::uint64_t>(vertex) << 32) | c);
        }
        // A stored vertex used by several groups stays with the group of its
        // first corner and is cloned once for each other group. The corners
        // were listed in order, so a stable sort by vertex alone keeps them
        // in order within each vertex (two byte passes, not four).
        detail::radixSort(vertexCorners, sortScratch_, [](std::uint64_t entry) { return entry >> 32; });
        std::vector<std::pair<std::uint32_t, std::uint32_t>> clones;  // one vertex's (group, clone)
        for (std::size_t i = 0; i < vertexCorners.size();) {
            const auto vertex = static_cast<std::uint32_t>(vertexCorners[i] >> 32);
            const std::uint32_t owner = cornerTopology_[static_cast<std::uint32_t>(vertexCorners[i])];
            clones.clear();
            for (++i; i < vertexCorners.size() && (vertexCorners[i] >> 32) == vertex; ++i) {
                const auto c = static_cast<std::uint32_t>(vertexCorners[i]);
                const std::uint32_t group = cornerTopology_[c];
                if (group == owner) continue;
                auto clone = std::find_if(clones.begin(), clones.end(), [&](const auto& g) { return g.first == group; });
                if (clone == clones.end()) clone = clones.insert(clones.end(), {group, refined_.cloneVertex(vertex, group)});
                loopCorners_[c] = clone->second;
            }
        }
        topologyCount_ = nextId;
    }

    [[nodiscard]] std::uint32_t topologyOf(std::uint32_t triangle, int k, std::int64_t local) const {
        if (local >= 0 && cornerTopology_[3 * local + k] != ~0u) return cornerTopology_[3 * local + k];
        return refined_.welded(corner(triangle, k, local));
    }

    // loopTriangles_ index of triangle t, advancing `next` (triangles visited in increasing order).
    [[nodiscard]] std::int64_t loopIndexOf(std::uint32_t t, std::size_t& next) const {
        return next < loopTriangles_.size() && loopTriangles_[next] == t ? static_cast<std::int64_t>(next++) : -1;
    }

    // Local triangles: the input's on a loop, then every new one. Only these
    // can meet at a new or cloned vertex, or at an input vertex through a new
    // triangle; every other triangle keeps the input's connections.
    [[nodiscard]] std::uint32_t localTriangle(std::uint32_t local) const {
        return local < inputLoopTriangles_ ? loopTriangles_[local] : inputTriangles_ + (local - inputLoopTriangles_);
    }

    void indexLocalTriangles() {
        inputLoopTriangles_ = static_cast<std::uint32_t>(
            std::lower_bound(loopTriangles_.begin(), loopTriangles_.end(), inputTriangles_) - loopTriangles_.begin());
        localCount_ = inputLoopTriangles_ + (triangleCount_ - inputTriangles_);
    }

    // Local triangles sharing a topological id joined, through a table of
    // each id's first local triangle (a sort of their corners by id cost
    // bunny-8k 0.35 M instructions); at an input vertex off the loops, the
    // first is also joined with every triangle around it.
    void uniteLocalTriangles(detail::UnionFind& nodes, std::uint32_t patches) const {
        std::vector<std::uint32_t> firstAt(topologyCount_, ~0u);
        std::size_t next = inputLoopTriangles_;  // the new triangles are visited in the order loopTriangles_ has them
        for (std::uint32_t local = 0; local < localCount_; ++local) {
            const std::uint32_t t = localTriangle(local);
            const std::int64_t onLoop = local < inputLoopTriangles_ ? std::int64_t{local} : loopIndexOf(t, next);
            const std::uint32_t node = patches + local;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t id = topologyOf(t, k, onLoop);
                std::uint32_t& first = firstAt[id];
                if (first != ~0u) {
                    nodes.unite(first, node);
                    continue;
                }
                first = node;
                if (id < inputWelded_ && !onLoop_[id]) forEachNodeAround(id, [&](std::uint32_t n) { nodes.unite(node, n); });
            }
        }
    }

    // Node of an input triangle in the union-find: its patch while the patch
    // is clean, else its own (a local triangle's, or one per slot of a dirty
    // patch); ~0u when replaced.
    [[nodiscard]] std::uint32_t nodeOf(std::uint32_t t) const { return nodeAt(topology_.patchOf[t], topology_.patchSlot[t]); }
    /// The node of the triangle in slot `slot` of patch `patch`.
    [[nodiscard]] std::uint32_t nodeAt(std::uint32_t patch, std::uint8_t slot) const {
        const std::uint32_t offset = slotOffset_[patch];
        return offset == ~0u ? patch : slotNode_[offset + slot];
    }

    [[nodiscard]] std::uint32_t patchCount() const { return static_cast<std::uint32_t>(topology_.patchBegin.size() - 1); }

    // `join(n)` for the node of every triangle around input vertex w that is not replaced.
    template <typename Join>
    void forEachNodeAround(std::uint32_t w, const Join& join) const {
        for (std::uint32_t k = topology_.aroundBegin[w]; k < topology_.aroundBegin[w + 1]; ++k) {
            const std::uint32_t n = nodeAt(topology_.aroundPatch[k], topology_.aroundSlot[k]);
            if (n != ~0u) join(n);
        }
    }

    // Pieces: sets of nodes joined where they share a topological id. The
    // mesh is cut into small edge-connected patches once (splitTopology); a
    // patch with no replaced or loop triangle (clean) is one node joined to
    // its neighbour patches as in the input, so the labels cost a pass over
    // the patches plus the triangles of the few patches the cut touches
    // (dirty). The first part joins the clean patches and the dirty
    // patches' triangles with no loop vertex: it needs the loop triangles but
    // not the fans, and touches nothing splitFans does (its own union-find;
    // refined_.welded of an input vertex reads the input's welding, which
    // splitFans' clones leave alone), so it runs beside the fans:
    // floodCleanPatches as a task, joinDirtyPatchTriangles on the cutting
    // thread. They touch disjoint nodes of the one union-find (the clean
    // patches' / the slots' and local triangles'), so they run at once; a
    // dirty triangle's joins with clean patches wait in deferredUnions_.
    // labelPieces joins the local triangles and numbers the pieces.
    //
    // This part, on the cutting thread: the dirty patches, their slots' nodes.
    void prepareLabels() {
        const std::uint32_t patches = patchCount();
        slotOffset_.assign(patches, ~0u);
        std::vector<std::uint32_t> dirty;
        auto markDirty = [&](std::uint32_t t) {
            std::uint32_t& offset = slotOffset_[topology_.patchOf[t]];
            if (offset != ~0u) return;
            offset = 0;
            dirty.push_back(topology_.patchOf[t]);
        };
        for (std::uint32_t t : replacedList_) markDirty(t);
        for (std::uint32_t l = 0; l < inputLoopTriangles_; ++l) markDirty(loopTriangles_[l]);
        std::sort(dirty.begin(), dirty.end());
        std::uint32_t slots = 0;
        for (std::uint32_t p : dirty) {
            slotOffset_[p] = slots;
            slots += topology_.patchBegin[p + 1] - topology_.patchBegin[p];
        }
        // Slot nodes: after the patches' and the local triangles'.
        const std::uint32_t slotBase = patches + localCount_;
        slotNode_.resize(slots);
        for (std::uint32_t p : dirty) {
            for (std::uint32_t i = topology_.patchBegin[p]; i < topology_.patchBegin[p + 1]; ++i) {
                const std::uint32_t s = slotOffset_[p] + (i - topology_.patchBegin[p]);
                slotNode_[s] = replaced_[topology_.patchTriangles[i]] ? ~0u : slotBase + s;
            }
        }
        for (std::uint32_t l = 0; l < inputLoopTriangles_; ++l) {
            const std::uint32_t t = loopTriangles_[l];
            slotNode_[slotOffset_[topology_.patchOf[t]] + topology_.patchSlot[t]] = patches + l;
        }
        pieceNodes_.reset(slotBase + slots);
        deferredUnions_.clear();
        dirty_ = std::move(dirty);
    }

    // Clean patches with their clean neighbours, by a flood over the patch
    // graph: each patch joins its first patch's set directly (a union per
    // adjacency cost bunny-8k ~0.2 M instructions). Touches patch nodes only.
    void floodCleanPatches() {
        const std::uint32_t patches = patchCount();
        detail::UnionFind& nodes = pieceNodes_;
        {
            std::vector<std::uint8_t> seen(patches, 0);
            std::vector<std::uint32_t> stack;
            for (std::uint32_t first = 0; first < patches; ++first) {
                if (slotOffset_[first] != ~0u || seen[first]) continue;
                seen[first] = 1;
                stack.assign(1, first);
                while (!stack.empty()) {
                    const std::uint32_t p = stack.back();
                    stack.pop_back();
                    for (std::uint32_t i = topology_.patchNeighbourBegin[p]; i < topology_.patchNeighbourBegin[p + 1]; ++i) {
                        const std::uint32_t q = topology_.patchNeighbours[i];
                        if (slotOffset_[q] != ~0u || seen[q]) continue;
                        seen[q] = 1;
                        nodes.attach(q, first);
                        stack.push_back(q);
                    }
                }
            }
        }
    }

    // The other triangles of dirty patches, across their edges (they have no
    // loop vertex, so the cut separates no edge of theirs) and pinches: by
    // the patches' edge lists, an edge inside a patch once, its triangles'
    // nodes read from the patch's slots (against each triangle's three
    // neighbours, each looked up in the patches: bunny-8k's ~45 us here).
    // Touches slot and local nodes only: joins with a clean patch's node are
    // listed in deferredUnions_ (labelPieces makes them).
    void joinDirtyPatchTriangles() {
        const std::uint32_t patches = patchCount();
        const std::uint32_t slotBase = patches + localCount_;
        detail::UnionFind& nodes = pieceNodes_;
        auto join = [&](std::uint32_t node, std::uint32_t n) {
            if (n < patches) {
                deferredUnions_.push_back({node, n});
            } else {
                nodes.unite(node, n);
            }
        };
        const bool pinches = !topology_.pinchedCorners.empty();
        for (std::uint32_t p : dirty_) {
            const std::uint32_t* slots = slotNode_.data() + slotOffset_[p];
            // An edge between two triangles the cut leaves (neither replaced), unless both are
            // local: their joins are by topological id (labelPieces).
            for (std::uint32_t e = topology_.patchInnerEdgeBegin[p]; e < topology_.patchInnerEdgeBegin[p + 1]; ++e) {
                const std::uint32_t a = slots[topology_.patchInnerEdges[e][0]], b = slots[topology_.patchInnerEdges[e][1]];
                if (a == ~0u || b == ~0u || (a < slotBase && b < slotBase)) continue;
                nodes.unite(a, b);
            }
            for (std::uint32_t e = topology_.patchOuterEdgeBegin[p]; e < topology_.patchOuterEdgeBegin[p + 1]; ++e) {
                const SplitTopology::OuterEdge& edge = topology_.patchOuterEdges[e];
                const std::uint32_t node = slots[edge.slot];
                if (node == ~0u || node < slotBase) continue;  // replaced or local
                const std::uint32_t n = nodeAt(edge.neighbourPatch, edge.neighbourSlot);
                if (n != ~0u) join(node, n);
            }
            if (!pinches) continue;
            for (std::uint32_t i = topology_.patchBegin[p]; i < topology_.patchBegin[p + 1]; ++i) {
                const std::uint32_t t = topology_.patchTriangles[i];
                const std::uint32_t node = slots[i - topology_.patchBegin[p]];
                if (node == ~0u || node < slotBase || topology_.pinchedCorners[t] == 0) continue;
                for (int k = 0; k < 3; ++k) {
                    if (((topology_.pinchedCorners[t] >> k) & 1u) == 0) continue;
                    forEachNodeAround(refined_.welded(input_.indices[3 * std::size_t{t} + k]), [&](std::uint32_t n) { join(node, n); });
                }
            }
        }
    }

    // The rest of the labels, once the fans are split: the local triangles
    // joined by topological id, and one piece per set.
    void labelPieces() {
        const std::uint32_t patches = patchCount();
        const std::uint32_t slotBase = patches + localCount_;
        const auto slots = static_cast<std::uint32_t>(slotNode_.size());
        detail::UnionFind& nodes = pieceNodes_;
        for (const auto& [a, b] : deferredUnions_) nodes.unite(a, b);
        uniteLocalTriangles(nodes, patches);
        // One piece per set; its triangles: clean patches whole, local and dirty-patch triangles one each.
        pieceOfNode_.assign(slotBase + slots, ~0u);
        std::vector<std::uint32_t> pieceOfRoot(slotBase + slots, ~0u);
        // Each piece's volume moments too: a clean patch's were summed once
        // (splitTopology); the other triangles add their own when the piece
        // is built (gatherOthers, on both threads).
        const glm::dvec3& reference = topology_.momentReference;
        // And its first triangle (a patch's is its seed, the smallest), by which the pieces are numbered.
        auto pieceFor = [&](std::uint32_t n, std::uint32_t first, std::uint32_t triangles, const VolumeMoments* moments) {
            std::uint32_t& piece = pieceOfRoot[nodes.find(n)];
            if (piece == ~0u) {
                piece = static_cast<std::uint32_t>(pieceCount_++);
                trianglesOfPiece_.push_back(0);
                momentsOfPiece_.push_back({0.0, glm::dvec3(0.0), reference});
                firstOfPiece_.push_back(first);
            }
            pieceOfNode_[n] = piece;
            trianglesOfPiece_[piece] += triangles;
            if (moments != nullptr) momentsOfPiece_[piece] += *moments;
            firstOfPiece_[piece] = std::min(firstOfPiece_[piece], first);
        };
        for (std::uint32_t p = 0; p < patches; ++p) {
            if (slotOffset_[p] != ~0u) continue;
            const std::uint32_t begin = topology_.patchBegin[p];
            pieceFor(p, topology_.patchTriangles[begin], topology_.patchBegin[p + 1] - begin, &topology_.patchMoments[p]);
        }
        for (std::uint32_t l = 0; l < localCount_; ++l) {
            const std::uint32_t t = localTriangle(l);
            pieceFor(patches + l, t, 1, nullptr);
        }
        for (std::uint32_t p : dirty_) {
            for (std::uint32_t i = topology_.patchBegin[p]; i < topology_.patchBegin[p + 1]; ++i) {
                const std::uint32_t node = slotNode_[slotOffset_[p] + (i - topology_.patchBegin[p])];
                const std::uint32_t t = topology_.patchTriangles[i];
                if (node != ~0u && node >= slotBase) pieceFor(node, t, 1, nullptr);
            }
        }
    }

    // What only the fans and the labels needed, freed before the pieces are
    // allocated: the cut's peak is there, with the caps being built beside
    // it (fandisk freeform 3.07x the mesh with them held).
    void releaseLabelling() {
        std::vector<FanEdge>().swap(fanEdges_);
        fanGroupOf_ = detail::EdgeKeyTable<std::uint32_t>{};
        std::vector<FanEdgeGroup>().swap(fanGroups_);
        fanCorners_ = detail::UnionFind{};
        pieceNodes_ = detail::UnionFind{};
        std::vector<std::uint64_t>().swap(sortScratch_);
        std::vector<std::uint32_t>().swap(cornerTopology_);
        std::vector<std::uint8_t>().swap(onLoop_);
    }

    /// The piece of a triangle that is not replaced, whose loopTriangles_ index is `onLoop` (-1: none).
    /// An input triangle's local index is its loopTriangles_ index.
    [[nodiscard]] std::uint32_t pieceOf(std::uint32_t t, std::int64_t onLoop) const {
        const auto patches = static_cast<std::uint32_t>(slotOffset_.size());
        if (t >= inputTriangles_) return pieceOfNode_[patches + inputLoopTriangles_ + (t - inputTriangles_)];
        if (onLoop >= 0) return pieceOfNode_[patches + static_cast<std::uint32_t>(onLoop)];
        return pieceOfNode_[nodeOf(t)];
    }

    // Every vertex belongs to exactly one piece (vertices on a cut were given
    // one copy per side), so one array serves all pieces: first each vertex's
    // piece (markCutVertices, numberVertices), then its index in that piece.
    // A piece's vertices are the refined mesh's in their order (the input's,
    // then the new ones); its triangles are gathered already renumbered, in
    // chunks (disjoint elements everywhere), on both threads when parallel.
    void buildPieces(const CutPaths& paths, const PieceRoom& room, bool parallel, SplitResult& result) {
        // Built on lines of their own (both threads fill them at once), then moved to the result.
        std::vector<detail::CacheLinePadded<SplitPiece>> pieces(pieceCount_);
        bool anyInterior = std::any_of(newMaterials_.begin(), newMaterials_.end(),
                                       [](MaterialSlot m) { return m != MaterialSlot::Surface; });
        for (std::uint32_t t = 0; t < input_.materials.size() && !anyInterior; ++t) {
            anyInterior = !replaced_[t] && input_.materials[t] != MaterialSlot::Surface;
        }
        // The new triangles grouped by piece, in order within each (a
        // counting sort): each piece's task reads its own, and the room a
        // piece gets is counted in them.
        std::vector<std::uint32_t> cutBegin(pieceCount_ + 1, 0);
        for (std::uint32_t t = inputTriangles_; t < triangleCount_; ++t) ++cutBegin[pieceOf(t, -1) + 1];
        std::partial_sum(cutBegin.begin(), cutBegin.end(), cutBegin.begin());
        std::vector<CutTriangle> cutByPiece(triangleCount_ - inputTriangles_);
        {
            std::vector<std::uint32_t> cursor(cutBegin.begin(), cutBegin.end() - 1);
            std::size_t next = inputLoopTriangles_;
            for (std::uint32_t t = inputTriangles_; t < triangleCount_; ++t) {
                cutByPiece[cursor[pieceOf(t, -1)]++] = {t, loopIndexOf(t, next)};
            }
        }
        auto sizeOf = [&](std::uint32_t p) {
            return PieceSize{room, cutByPiece.data() + cutBegin[p], cutByPiece.data() + cutBegin[p + 1], anyInterior};
        };
        {
            // The pieces' arrays (their index arrays zero-filled: bunny-8k's ~200 KiB, ~4 us) by
            // the other thread, idle here, as this one marks the cut's vertices: disjoint data.
            detail::TaskGroup allocation(parallel);
            allocation.run([&] {
                for (std::uint32_t p = 0; p < pieceCount_; ++p) allocatePiece(p, sizeOf(p), pieces[p].value);
            });
            markCutVertices(cutByPiece, cutBegin);
            allocation.wait();
        }
        numberVertices(parallel);
        {
            const std::vector<CleanRun> cleanRuns = planCleanPatches();
            // The long tasks first (each piece's other triangles, the loops),
            // the chunks after them: the threads run out of work together.
            detail::TaskGroup tasks(parallel);
            for (std::uint32_t p = 0; p < pieceCount_; ++p) tasks.run([&, p] { gatherOthers(p, sizeOf(p), pieces[p].value); });
            tasks.run([&] { attachLoops(paths, pieces); });  // their loops: only the pieces' `loops`
            for (const CleanRun& run : cleanRuns) {
                tasks.run([this, &pieces, run] { copyCleanPatches(run.piece, run.firstPatch, run.endPatch, run.out, pieces[run.piece].value); });
            }
            for (std::uint32_t p = 0; p < pieceCount_; ++p) queueVertices(tasks, p, sizeOf(p), pieces[p].value.mesh);
            tasks.wait();
        }
        std::vector<std::vector<std::uint32_t>>().swap(verticesOfPiece_);
        // Pieces numbered by their first triangle (in the input's order, then the new ones').
        std::vector<std::uint32_t> order(pieceCount_);
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return firstOfPiece_[a] < firstOfPiece_[b]; });
        result.pieces.resize(pieceCount_);
        for (std::uint32_t i = 0; i < pieceCount_; ++i) result.pieces[i] = std::move(pieces[order[i]].value);
    }

    struct CutTriangle {
        std::uint32_t triangle;  // a new one
        std::int64_t onLoop;     // its loopTriangles_ index, -1: none
    };

    struct PieceSize {
        const PieceRoom& room;
        const CutTriangle* cutFirst;  // the piece's re-triangulated triangles, by which its room is counted
        const CutTriangle* cutLast;
        bool materials;               // the piece stores per-triangle materials
        [[nodiscard]] std::size_t cutTriangles() const { return static_cast<std::size_t>(cutLast - cutFirst); }
    };

    // Piece p's arrays sized once: its triangles, with room for its caps.
    void allocatePiece(std::uint32_t p, const PieceSize& size, SplitPiece& piece) const {
        piece.moments = momentsOfPiece_[p];
        Mesh& mesh = piece.mesh;
        const std::size_t triangleCapacity =
            trianglesOfPiece_[p] + static_cast<std::size_t>(size.room.trianglesPerCutTriangle * double(size.cutTriangles()));
        mesh.indices.reserve(3 * triangleCapacity);
        mesh.indices.resize(3 * std::size_t{trianglesOfPiece_[p]});
        if (size.materials || triangleCapacity > trianglesOfPiece_[p]) mesh.materials.reserve(triangleCapacity);
        if (size.materials) mesh.materials.resize(trianglesOfPiece_[p]);
        piece.cutTriangles.reserve(size.cutTriangles());
    }

    // A triangle's corners (the refined mesh's vertex ids) copied to its
    // piece as the piece's own vertex indices (numberVertices).
    void copyCorners(const std::uint32_t* corners, std::uint32_t* out) const {
        const std::uint32_t a = vertexSlot_[corners[0]], b = vertexSlot_[corners[1]], c = vertexSlot_[corners[2]];
        out[0] = a;
        out[1] = b;
        out[2] = c;
    }

    // The piece of each vertex that a clean patch does not hold (the
    // prepared vertexPatch's patch is dirty, or it is a new vertex), marked
    // in vertexSlot_ by the triangles outside clean patches that use it.
    void markCutVertices(const std::vector<CutTriangle>& cutByPiece, const std::vector<std::uint32_t>& cutBegin) {
        vertexSlot_.assign(refined_.vertexCount(), ~0u);
        auto mark = [&](std::uint32_t p, const std::uint32_t* corners) {
            for (int k = 0; k < 3; ++k) vertexSlot_[corners[k]] = p;
        };
        const auto patches = static_cast<std::uint32_t>(slotOffset_.size());
        const std::uint32_t slotBase = patches + localCount_;
        for (std::uint32_t patch : dirty_) {
            for (std::uint32_t i = topology_.patchBegin[patch]; i < topology_.patchBegin[patch + 1]; ++i) {
                const std::uint32_t node = slotNode_[slotOffset_[patch] + (i - topology_.patchBegin[patch])];
                if (node == ~0u || node < slotBase) continue;  // replaced or local
                mark(pieceOfNode_[node], &input_.indices[3 * std::size_t{topology_.patchTriangles[i]}]);
            }
        }
        for (std::uint32_t l = 0; l < inputLoopTriangles_; ++l) mark(pieceOfNode_[patches + l], &loopCorners_[3 * std::size_t{l}]);
        for (std::uint32_t p = 0; p < pieceCount_; ++p) {
            for (std::uint32_t i = cutBegin[p]; i < cutBegin[p + 1]; ++i) {
                const CutTriangle& cut = cutByPiece[i];
                mark(p, cut.onLoop >= 0 ? &loopCorners_[3 * cut.onLoop] : &newIndices_[3 * std::size_t{cut.triangle - inputTriangles_}]);
            }
        }
    }

    // A task's share of one piece's clean patches: those of [firstPatch,
    // endPatch) that are the piece's, written from its triangle `out` on.
    struct CleanRun {
        std::uint32_t piece, firstPatch, endPatch, out;
    };

    // The clean patches, whole, come first in each piece, in patch order; a
    // task copies a run of them of up to kPieceChunkTriangles triangles, so
    // that both threads share a large piece. Sets cleanTrianglesOfPiece_.
    std::vector<CleanRun> planCleanPatches() {
        const auto patches = static_cast<std::uint32_t>(slotOffset_.size());
        std::vector<CleanRun> runs;
        std::vector<std::uint32_t> written(pieceCount_, 0);  // per piece: triangles planned so far
        std::vector<std::uint32_t> runStart(pieceCount_, ~0u);  // per piece: first patch of the open run
        std::vector<std::uint32_t> runTriangles(pieceCount_, 0);
        auto flush = [&](std::uint32_t piece, std::uint32_t endPatch) {
            if (runStart[piece] == ~0u) return;
            runs.push_back({piece, runStart[piece], endPatch, written[piece]});
            written[piece] += runTriangles[piece];
            runStart[piece] = ~0u;
            runTriangles[piece] = 0;
        };
        for (std::uint32_t patch = 0; patch < patches; ++patch) {
            if (slotOffset_[patch] != ~0u) continue;
            const std::uint32_t piece = pieceOfNode_[patch];
            if (runStart[piece] == ~0u) runStart[piece] = patch;
            runTriangles[piece] += topology_.patchBegin[patch + 1] - topology_.patchBegin[patch];
            if (runTriangles[piece] >= kPieceChunkTriangles) flush(piece, patch + 1);
        }
        for (std::uint32_t piece = 0; piece < pieceCount_; ++piece) flush(piece, patches);
        cleanTrianglesOfPiece_ = std::move(written);
        return runs;
    }

    // Piece p's clean patches in [firstPatch, endPatch), written from its triangle `out` on.
    void copyCleanPatches(std::uint32_t p, std::uint32_t firstPatch, std::uint32_t endPatch, std::uint32_t out,
                          SplitPiece& piece) {
        std::uint32_t* indices = piece.mesh.indices.data();  // read once: see gatherOthers
        MaterialSlot* allMaterials = piece.mesh.materials.empty() ? nullptr : piece.mesh.materials.data();
        for (std::uint32_t patch = firstPatch; patch < endPatch; ++patch) {
            if (slotOffset_[patch] != ~0u || pieceOfNode_[patch] != p) continue;
            const std::uint32_t* first = topology_.patchTriangles.data() + topology_.patchBegin[patch];
            const std::uint32_t* last = topology_.patchTriangles.data() + topology_.patchBegin[patch + 1];
            std::uint32_t* corners = indices + 3 * std::size_t{out};
            for (const std::uint32_t* t = first; t != last; ++t, corners += 3) copyCorners(&input_.indices[3 * std::size_t{*t}], corners);
            if (allMaterials != nullptr) {
                MaterialSlot* materials = allMaterials + out;
                for (const std::uint32_t* t = first; t != last; ++t) *materials++ = input_.material(*t);
            }
            out += static_cast<std::uint32_t>(last - first);
        }
    }

    // Piece p's other triangles after its clean patches: its triangles of
    // dirty patches, then its local ones (the input's on a loop, then the
    // new ones in order). Their volume moments are added to its clean
    // patches' in that order (the same sums whichever thread adds them).
    void gatherOthers(std::uint32_t p, const PieceSize& size, SplitPiece& piece) {
        // The piece's fields are read once and written once: its other
        // tasks, on the other thread, write the vertex arrays beside them.
        std::uint32_t* indices = piece.mesh.indices.data();
        MaterialSlot* materials = size.materials ? piece.mesh.materials.data() : nullptr;
        VolumeMoments moments = piece.moments;
        std::vector<std::uint32_t> cutTriangles = std::move(piece.cutTriangles);  // reserved
        std::uint32_t triangles = cleanTrianglesOfPiece_[p];
        auto add = [&](std::uint32_t t, const std::uint32_t* corners) {
            const std::uint32_t local = triangles++;
            copyCorners(corners, indices + 3 * std::size_t{local});
            if (materials != nullptr) materials[local] = materialOf(t);
            moments += momentsOf(t);
            return local;
        };
        const auto patches = static_cast<std::uint32_t>(slotOffset_.size());
        const std::uint32_t slotBase = patches + localCount_;
        for (std::uint32_t patch : dirty_) {
            for (std::uint32_t i = topology_.patchBegin[patch]; i < topology_.patchBegin[patch + 1]; ++i) {
                const std::uint32_t node = slotNode_[slotOffset_[patch] + (i - topology_.patchBegin[patch])];
                if (node == ~0u || node < slotBase || pieceOfNode_[node] != p) continue;  // replaced, local or another's
                const std::uint32_t t = topology_.patchTriangles[i];
                add(t, &input_.indices[3 * std::size_t{t}]);
            }
        }
        for (std::uint32_t l = 0; l < inputLoopTriangles_; ++l) {
            if (pieceOfNode_[patches + l] == p) add(loopTriangles_[l], &loopCorners_[3 * std::size_t{l}]);
        }
        for (const CutTriangle* cut = size.cutFirst; cut != size.cutLast; ++cut) {
            const std::uint32_t t = cut->triangle;
            const std::uint32_t* corners =
                cut->onLoop >= 0 ? &loopCorners_[3 * cut->onLoop] : &newIndices_[3 * std::size_t{t - inputTriangles_}];
            cutTriangles.push_back(add(t, corners));
        }
        FREECUT_ASSERT(triangles == trianglesOfPiece_[p], "every triangle of a piece is written once");
        piece.moments = moments;
        piece.cutTriangles = std::move(cutTriangles);
    }

    [[nodiscard]] VolumeMoments momentsOf(std::uint32_t t) const {
        const std::uint32_t a = madeCorner(t, 0), b = madeCorner(t, 1), c = madeCorner(t, 2);
        return triangleMoments(refined_.position(a), refined_.position(b), refined_.position(c), topology_.momentReference);
    }

    // Every vertex's piece: a clean patch's (vertexPatch) or as marked
    // (markCutVertices); none for a vertex no triangle uses. Then each gets
    // its index in its piece (in vertexSlot_, over the piece) and joins the
    // piece's list, in order: two passes, the first counting (a push_back
    // per vertex cost twice as much), each over the two halves of the
    // vertices on both threads when parallel (the second half's vertices
    // follow the first's in each piece).
    void numberVertices(bool parallel) {
        const auto vertices = static_cast<std::uint32_t>(vertexSlot_.size());
        const std::array<std::uint32_t, 3> bounds{0, vertices / 2, vertices};
        std::array<std::vector<std::uint32_t>, 2> counts;
        const std::uint32_t inputVertices = refined_.inputVertexCount();
        auto resolveAndCount = [&](int half) {
            std::vector<std::uint32_t>& count = counts[half];
            count.assign(pieceCount_, 0);
            for (std::uint32_t v = bounds[half]; v < bounds[half + 1]; ++v) {
                std::uint32_t piece = vertexSlot_[v];
                if (v < inputVertices) {
                    const std::uint32_t patch = topology_.vertexPatch[v];
                    if (patch != ~0u && slotOffset_[patch] == ~0u) piece = vertexSlot_[v] = pieceOfNode_[patch];
                }
                if (piece != ~0u) ++count[piece];
            }
        };
        auto number = [&](int half) {
            std::vector<std::uint32_t> next(pieceCount_, 0);  // the first half's start at 0, the second's after them
            if (half == 1) next = counts[0];
            for (std::uint32_t v = bounds[half]; v < bounds[half + 1]; ++v) {
                const std::uint32_t piece = vertexSlot_[v];
                if (piece == ~0u) continue;
                const std::uint32_t local = next[piece]++;
                verticesOfPiece_[piece][local] = v;
                vertexSlot_[v] = local;
            }
        };
        {
            detail::TaskGroup tasks(parallel);
            for (int half = 0; half < 2; ++half) tasks.run([&, half] { resolveAndCount(half); });
            tasks.wait();
        }
        verticesOfPiece_.resize(pieceCount_);
        for (std::uint32_t p = 0; p < pieceCount_; ++p) verticesOfPiece_[p].resize(counts[0][p] + counts[1][p]);
        detail::TaskGroup tasks(parallel);
        for (int half = 0; half < 2; ++half) tasks.run([&, half] { number(half); });
        tasks.wait();
    }

    // Piece p's vertices' attributes (verticesOfPiece_[p]), with room for
    // the caps: a task per array, which appends them (a sized array would be
    // zero-filled first, on this thread: ~26 us of bunny-8k's pieces).
    void queueVertices(detail::TaskGroup& tasks, std::uint32_t p, const PieceSize& size, Mesh& mesh) const {
        const std::size_t capacity =
            verticesOfPiece_[p].size() + static_cast<std::size_t>(size.room.verticesPerCutTriangle * double(size.cutTriangles()));
        // A piece's vertices are increasing: the input's, then the added ones.
        auto copy = [this, &mesh, p, capacity](auto member) {
            // Filled aside and moved in: the array's end, written on every
            // push_back, shares lines with the piece's other arrays, which
            // other tasks fill at the same time.
            std::remove_reference_t<decltype(mesh.*member)> array;
            array.reserve(capacity);
            const std::vector<std::uint32_t>& vertices = verticesOfPiece_[p];
            const std::uint32_t inputVertices = refined_.inputVertexCount();
            const auto added = std::lower_bound(vertices.begin(), vertices.end(), inputVertices);
            const auto& input = input_.*member;
            const auto& more = refined_.added.*member;
            // Within the reserve: a push_back is a copy and a compare.
            for (auto v = vertices.begin(); v != added; ++v) array.push_back(input[*v]);
            for (auto v = added; v != vertices.end(); ++v) array.push_back(more[*v - inputVertices]);
            mesh.*member = std::move(array);
        };
        tasks.run([copy] { copy(&Mesh::positions); });
        if (input_.hasNormals()) tasks.run([copy] { copy(&Mesh::normals); });
        if (input_.hasUVs()) tasks.run([copy] { copy(&Mesh::uvs); });
        if (input_.hasTangents()) tasks.run([copy] { copy(&Mesh::tangents); });
        if (input_.hasColors()) tasks.run([copy] { copy(&Mesh::colors); });
    }

    // A segment between two crossings of one mesh edge is a chord kept
    // straight along that edge in one of its triangles, where the cut crosses
    // the edge twice; the edge's other triangle meets the surface between the
    // two crossings too (its chord curves through interior points), and the
    // sliver that chord cuts off is the triangle on the straight segment's
    // forward side. That sliver's normal is not the mesh's side of the
    // segment (the calibration cube's seed 12120373: a letter's wall nearly
    // parallel to the view, crossed twice along its foot; the top face's
    // normal was the one that counted), so such a segment has none.
    [[nodiscard]] static bool crossesOneEdgeTwice(const CutPaths& paths, const PathNode& a, const PathNode& b) {
        if (a.kind != PathNode::Kind::Edge || b.kind != PathNode::Kind::Edge) return false;
        const EdgeCrossing& ca = paths.crossings[a.id];
        const EdgeCrossing& cb = paths.crossings[b.id];
        return ca.low == cb.low && ca.high == cb.high;
    }

    // The two fan edges of each loop segment, in the order made (segmentEdges_:
    // localTriangle kNoFanEdge when it has not exactly two), and the segment's
    // normal: its triangle's on the side the segment runs forward (none for
    // a segment between two crossings of one edge: crossesOneEdgeTwice).
    void findSegmentNormals(const CutPaths& paths, SplitBoundary& boundary) {
        boundary.loopSegmentNormals.resize(paths.loops.size());
        segmentEdges_.resize(paths.loops.size());
        for (std::uint32_t l = 0; l < paths.loops.size(); ++l) {
            const std::vector<PathNode>& nodes = paths.loops[l].nodes;
            const std::size_t n = nodes.size();
            std::vector<glm::dvec3>& normals = boundary.loopSegmentNormals[l];
            normals.assign(n, glm::dvec3(0.0));
            segmentEdges_[l].assign(n, {FanEdge{0, kNoFanEdge, 0, 0}, FanEdge{0, kNoFanEdge, 0, 0}});
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint32_t wa = refined_.weldedOf(nodes[i]), wb = refined_.weldedOf(nodes[detail::nextInRing(i, n)]);
                const std::uint32_t* group = fanGroupOf_.find(fanKey(pairKey(wa, wb)));
                if (group == nullptr || fanGroups_[*group].count != 2) continue;
                segmentEdges_[l][i] = {fanEdges_[fanGroups_[*group].first], fanEdges_[fanGroups_[*group].second]};
                if (crossesOneEdgeTwice(paths, nodes[i], nodes[detail::nextInRing(i, n)])) continue;
                for (const FanEdge& e : segmentEdges_[l][i]) {
                    if (e.from() == wa) normals[i] = loopTriangleNormal(e.localTriangle);
                }
            }
        }
    }

    // The new triangles' edges between loop points, by each welded id's
    // first loop point (a table over the welded ids: bunny-8k's sorted table
    // of its ~900 points and their bisections took 0.25 M instructions).
    void findLoopPointEdges(const CutPaths& paths, SplitBoundary& boundary) {
        std::vector<std::uint32_t> firstPoint(refined_.weldedCount, ~0u);
        std::uint32_t point = 0;
        for (const CutLoopNodes& loop : paths.loops) {
            for (const PathNode& node : loop.nodes) {
                std::uint32_t& first = firstPoint[refined_.weldedOf(node)];
                if (first == ~0u) first = point;
                ++point;
            }
        }
        auto loopPoint = [&](std::uint32_t welded) { return firstPoint[welded]; };
        std::vector<std::array<std::uint32_t, 2>>& edges = boundary.loopPointEdges;
        for (std::uint32_t t = inputTriangles_; t < triangleCount_; ++t) {
            std::array<std::uint32_t, 3> welded{};
            for (int k = 0; k < 3; ++k) welded[k] = refined_.welded(madeCorner(t, k));
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t wa = welded[k], wb = welded[(k + 1) % 3];
                if (!onLoop_[wa] || !onLoop_[wb]) continue;
                const std::uint32_t a = loopPoint(wa), b = loopPoint(wb);
                edges.push_back({std::min(a, b), std::max(a, b)});
            }
        }
        std::vector<std::array<std::uint32_t, 2>> scratch;
        detail::radixSort(edges, scratch, [](const std::array<std::uint32_t, 2>& e) {
            return (std::uint64_t{e[0]} << 32) | e[1];
        });
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    }

    // For every loop and each side of it: the piece on that side (pieces as
    // labelled, before they are put in order) and its vertex per node.
    void attachLoops(const CutPaths& paths, std::vector<detail::CacheLinePadded<SplitPiece>>& pieces) const {
        for (std::uint32_t l = 0; l < paths.loops.size(); ++l) {
            const std::vector<PathNode>& nodes = paths.loops[l].nodes;
            const std::size_t n = nodes.size();
            std::array<PieceLoop, 2> sides;
            std::array<std::int64_t, 2> piece{-1, -1};
            bool consistent = true;
            for (std::size_t i = 0; i < n && consistent; ++i) {
                const std::uint32_t wa = refined_.weldedOf(nodes[i]);
                if (segmentEdges_[l][i][0].localTriangle == kNoFanEdge) {
                    consistent = false;
                    break;
                }
                for (const FanEdge& edge : segmentEdges_[l][i]) {
                    const std::uint32_t t = loopTriangles_[edge.localTriangle];
                    const bool forward = edge.from() == wa;
                    const int side = forward ? 0 : 1;
                    const int cornerA = forward ? edge.corner : (edge.corner + 1) % 3;
                    const std::int64_t p = pieceOf(t, edge.localTriangle);
                    if (piece[side] < 0) piece[side] = p;
                    if (piece[side] != p) consistent = false;
                    sides[side].vertices.push_back(loopCorners_[3 * edge.localTriangle + cornerA]);
                }
            }
            if (!consistent) continue;
            for (int side = 0; side < 2; ++side) {
                PieceLoop loop;
                loop.loop = l;
                loop.side = static_cast<std::uint8_t>(side);
                for (std::uint32_t v : sides[side].vertices) loop.vertices.push_back(vertexSlot_[v]);
                pieces[piece[side]].value.loops.push_back(std::move(loop));
            }
        }
    }

    [[nodiscard]] glm::dvec3 loopTriangleNormal(std::uint32_t local) const {
        const std::uint32_t* c = &loopCorners_[3 * local];
        const glm::dvec3& a = refined_.position(c[0]);
        return glm::cross(refined_.position(c[1]) - a, refined_.position(c[2]) - a);
    }

    std::vector<std::uint32_t> replacedList_;     // the replaced input triangles
    RefinedMesh& refined_;
    const Mesh& input_;
    const SplitTopology& topology_;
    const std::vector<std::uint8_t>& replaced_;
    const std::vector<std::uint32_t>& newIndices_;
    const std::vector<MaterialSlot>& newMaterials_;
    const std::vector<std::uint64_t>& marked_;
    std::uint32_t inputTriangles_ = 0;
    std::uint32_t inputWelded_ = 0;
    std::uint32_t triangleCount_ = 0;  // input's and subdivisions' (replaced ones included, never visited)
    std::vector<std::uint8_t> onLoop_;
    std::vector<std::uint32_t> loopTriangles_;
    std::vector<std::uint32_t> loopCorners_;  // per loop triangle: its 3 corners (clones applied)
    std::vector<FanEdge> fanEdges_;               // in (loop triangle, corner) order
    /// The fan edges of one key (an edge of one loop triangle, or shared): the first two of them.
    struct FanEdgeGroup {
        std::uint32_t first, second;  // indices into fanEdges_ (second: when count >= 2)
        std::uint32_t count;
        bool marked;                  // the edge is on a cut path (marked_)
    };
    std::vector<FanEdgeGroup> fanGroups_;
    detail::EdgeKeyTable<std::uint32_t> fanGroupOf_;  // fanKey -> index into fanGroups_
    /// fanGroupOf_'s key of a pairKey: one more, as the table's keys are never 0 (a collapsed edge at welded id 0 is).
    static std::uint64_t fanKey(std::uint64_t key) { return key + 1; }
    static constexpr std::uint32_t kNoFanEdge = ~0u;
    std::vector<std::vector<std::array<FanEdge, 2>>> segmentEdges_;  // per loop, per segment (findSegmentNormals)
    std::vector<std::uint32_t> cornerTopology_;
    std::uint32_t topologyCount_ = 0;
    std::uint32_t inputLoopTriangles_ = 0;        // loopTriangles_ of the input (they come first there)
    std::uint32_t localCount_ = 0;
    std::vector<std::uint32_t> slotOffset_;       // per patch: its first slot if dirty, ~0u if clean
    std::vector<std::uint32_t> slotNode_;         // per slot of a dirty patch: its triangle's node (~0u: replaced)
    std::vector<std::uint32_t> pieceOfNode_;
    std::size_t pieceCount_ = 0;
    std::vector<std::uint32_t> vertexSlot_;       // per refined vertex: its piece, then its index there
    std::vector<std::vector<std::uint32_t>> verticesOfPiece_;  // per piece: its vertices, increasing (numberVertices)
    std::vector<std::uint32_t> cleanTrianglesOfPiece_;  // per piece: its triangles in clean patches
    std::vector<std::uint32_t> trianglesOfPiece_;
    std::vector<VolumeMoments> momentsOfPiece_;
    std::vector<std::uint32_t> firstOfPiece_;     // per piece as labelled: its first triangle
    std::vector<std::uint32_t> dirty_;            // the dirty patches, increasing
    detail::UnionFind fanCorners_;                // splitFans: the loop triangles' corners
    detail::UnionFind pieceNodes_;                // the labels: the pieces' nodes
    std::vector<std::array<std::uint32_t, 2>> deferredUnions_;  // (dirty triangle's node, clean patch) joins
    std::vector<std::uint64_t> sortScratch_;      // radixSort's
};

}  // namespace

/// Triangles per patch of SplitTopology: small enough that the patches a cut
/// touches are few triangles in all, large enough that the patch graph is
/// small against the mesh (a slot index fits a byte). Against 64, 32 takes
/// bunny-8k's freeform cut from 9.95 to 9.70 M instructions and dragon-100k's
/// from 42.7 to 41.7 M (armadillo +0.1 M); 16 gains nothing more.
constexpr std::size_t kPatchTriangles = 32;

namespace {

// The patches' inner and outer edges (SplitTopology::patchInnerEdges,
// patchOuterEdges) and the around entries' patches, from the neighbours and
// the patches. The arrays are read through local pointers and the lists
// filled aside: a store of the byte-sized slots may alias any of the
// topology's arrays, which the compiler would otherwise reload after each.
void listPatchEdges(SplitTopology& topology) {
    const auto patches = static_cast<std::uint32_t>(topology.patchBegin.size() - 1);
    const std::uint32_t* neighbours = topology.neighbours.data();
    const std::uint32_t* patchOf = topology.patchOf.data();
    const std::uint8_t* patchSlot = topology.patchSlot.data();
    const std::uint32_t* patchBegin = topology.patchBegin.data();
    const std::uint32_t* patchTriangles = topology.patchTriangles.data();
    std::vector<std::uint32_t> innerBegin, outerBegin;
    std::vector<std::array<std::uint8_t, 2>> inner;
    std::vector<SplitTopology::OuterEdge> outer;
    innerBegin.reserve(std::size_t{patches} + 1);
    outerBegin.reserve(std::size_t{patches} + 1);
    inner.reserve(3 * topology.patchTriangles.size() / 2);  // each inner edge once: at most 1.5 a triangle
    innerBegin.push_back(0);
    outerBegin.push_back(0);
    for (std::uint32_t p = 0; p < patches; ++p) {
        for (std::uint32_t i = patchBegin[p]; i < patchBegin[p + 1]; ++i) {
            const std::uint32_t t = patchTriangles[i];
            const std::uint8_t slot = patchSlot[t];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = neighbours[3 * std::size_t{t} + k];
                if (n == ~0u) continue;
                if (patchOf[n] != p) {
                    outer.push_back({patchOf[n], patchSlot[n], slot});
                } else if (slot < patchSlot[n]) {
                    inner.push_back({slot, patchSlot[n]});
                }
            }
        }
        innerBegin.push_back(static_cast<std::uint32_t>(inner.size()));
        outerBegin.push_back(static_cast<std::uint32_t>(outer.size()));
    }
    const std::size_t entries = topology.around.size();
    const std::uint32_t* around = topology.around.data();
    std::vector<std::uint32_t> aroundPatch(entries);
    std::vector<std::uint8_t> aroundSlot(entries);
    for (std::size_t i = 0; i < entries; ++i) {
        aroundPatch[i] = patchOf[around[i]];
        aroundSlot[i] = patchSlot[around[i]];
    }
    topology.patchInnerEdgeBegin = std::move(innerBegin);
    topology.patchInnerEdges = std::move(inner);
    topology.patchOuterEdgeBegin = std::move(outerBegin);
    topology.patchOuterEdges = std::move(outer);
    topology.aroundPatch = std::move(aroundPatch);
    topology.aroundSlot = std::move(aroundSlot);
}

}  // namespace

SplitTopology splitTopology(const Mesh& mesh, const Welding& welding, const BoundingBox& box) {
    SplitTopology topology;
    const auto triangles = static_cast<std::uint32_t>(mesh.triangleCount());
    // Triangles around each welded vertex by a counting sort: increasing within each vertex.
    topology.aroundBegin.assign(std::size_t{welding.weldedCount} + 1, 0);
    for (std::uint32_t index : mesh.indices) ++topology.aroundBegin[welding.canonical[index] + 1];
    for (std::uint32_t w = 0; w < welding.weldedCount; ++w) topology.aroundBegin[w + 1] += topology.aroundBegin[w];
    topology.around.resize(mesh.indices.size());
    std::vector<std::uint32_t> fill(topology.aroundBegin.begin(), topology.aroundBegin.end() - 1);
    for (std::uint32_t t = 0; t < triangles; ++t) {
        std::uint32_t w[3];
        for (int k = 0; k < 3; ++k) w[k] = welding.canonical[mesh.indices[3 * std::size_t{t} + k]];
        // A triangle with a repeated vertex is listed once there.
        for (int k = 0; k < 3; ++k) {
            if ((k > 0 && w[k] == w[0]) || (k == 2 && w[2] == w[1])) continue;
            topology.around[fill[w[k]]++] = t;
        }
    }
    // Repeated corners were counted but not listed: close the gaps.
    std::uint32_t write = 0;
    for (std::uint32_t w = 0; w < welding.weldedCount; ++w) {
        const std::uint32_t begin = topology.aroundBegin[w];
        topology.aroundBegin[w] = write;
        for (std::uint32_t i = begin; i < fill[w]; ++i) topology.around[write++] = topology.around[i];
    }
    topology.aroundBegin[welding.weldedCount] = write;
    topology.around.resize(write);
    // Neighbours: the triangles around an edge's first end that also use its
    // other end. Per welded vertex a, each other corner b of a's triangles
    // counts the triangles using both (once per triangle) and keeps the first
    // two; an edge (a, b) has a neighbour when exactly two triangles use it.
    topology.neighbours.assign(3 * std::size_t{triangles}, ~0u);
    // The triangles' welded corners side by side: the neighbour search reads a fan's triangles, not the mesh.
    std::vector<std::uint32_t> corners(mesh.indices.size());
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) corners[i] = welding.canonical[mesh.indices[i]];
    topology.simpleEdges = true;
    for (std::size_t i = 0; i < corners.size(); i += 3) {
        if (corners[i] == corners[i + 1] || corners[i + 1] == corners[i + 2] || corners[i + 2] == corners[i]) {
            topology.simpleEdges = false;
        }
    }
    auto weldedCorner = [&](std::uint32_t t, int k) { return corners[3 * std::size_t{t} + k]; };
    {
        struct Users {
            std::uint32_t around = ~0u;  // the vertex a whose fan counted these
            std::uint32_t count = 0;
            std::uint32_t first = 0, second = 0;
        };
        std::vector<Users> users(welding.weldedCount);
        for (std::uint32_t a = 0; a < welding.weldedCount; ++a) {
            const std::uint32_t* fan = topology.around.data() + topology.aroundBegin[a];
            const std::uint32_t n = topology.aroundBegin[a + 1] - topology.aroundBegin[a];
            for (std::uint32_t i = 0; i < n; ++i) {
                const std::uint32_t s = fan[i];
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t b = weldedCorner(s, k);
                    if (b == a || (k > 0 && b == weldedCorner(s, 0)) || (k == 2 && b == weldedCorner(s, 1))) continue;
                    Users& u = users[b];
                    if (u.around != a) {
                        u = {a, 1, s, 0};
                    } else if (++u.count == 2) {
                        u.second = s;
                    }
                }
            }
            for (std::uint32_t i = 0; i < n; ++i) {
                const std::uint32_t t = fan[i];
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t b = weldedCorner(t, (k + 1) % 3);
                    if (weldedCorner(t, k) != a || b == a) continue;
                    if (users[b].count > 2) topology.simpleEdges = false;
                    if (users[b].count != 2) continue;
                    topology.neighbours[3 * std::size_t{t} + k] = users[b].first == t ? users[b].second : users[b].first;
                }
            }
        }
    }
    // Pinched: a vertex's triangles in more than one set joined across its edges.
    // Walking from a fan's first triangle across the edge that leaves w
    // (corner w to the next) visits triangles of the fan only; coming back
    // to the first after n steps and not before means it met all n, so the
    // fan is one set: the usual closed, oriented fan, found in n steps. Any
    // other fan gets the label propagation.
    auto fanIsOneWalk = [&](std::uint32_t w, const std::uint32_t* fan, std::uint32_t n) {
        std::uint32_t t = fan[0];
        for (std::uint32_t step = 1; step <= n; ++step) {
            int k = 0;
            while (weldedCorner(t, k) != w) ++k;
            t = topology.neighbours[3 * std::size_t{t} + k];
            if (t == ~0u) return false;
            if (t == fan[0]) return step == n;
        }
        return false;
    };
    std::vector<std::uint32_t> fanSet, pending, pinched;
    for (std::uint32_t w = 0; w < welding.weldedCount; ++w) {
        const std::uint32_t* fan = topology.around.data() + topology.aroundBegin[w];
        const std::uint32_t n = topology.aroundBegin[w + 1] - topology.aroundBegin[w];
        if (n < 2 || fanIsOneWalk(w, fan, n)) continue;
        // Label propagation over the fan (fans are small; sorted, so positions are found by bisection).
        fanSet.assign(n, ~0u);
        std::uint32_t sets = 0;
        for (std::uint32_t start = 0; start < n; ++start) {
            if (fanSet[start] != ~0u) continue;
            fanSet[start] = sets;
            pending.assign(1, start);
            while (!pending.empty()) {
                const std::uint32_t i = pending.back();
                pending.pop_back();
                for (int k = 0; k < 3; ++k) {
                    if (weldedCorner(fan[i], k) != w && weldedCorner(fan[i], (k + 1) % 3) != w) continue;
                    const std::uint32_t s = topology.neighbours[3 * std::size_t{fan[i]} + k];
                    const std::uint32_t* at = std::lower_bound(fan, fan + n, s);
                    if (s == ~0u || at == fan + n || *at != s || fanSet[at - fan] != ~0u) continue;
                    fanSet[at - fan] = sets;
                    pending.push_back(static_cast<std::uint32_t>(at - fan));
                }
            }
            ++sets;
        }
        if (sets <= 1) continue;
        pinched.push_back(w);
        topology.pinchedCorners.resize(triangles, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) {
                if (weldedCorner(fan[i], k) == w) topology.pinchedCorners[fan[i]] |= static_cast<std::uint8_t>(1u << k);
            }
        }
    }
    // Patches: up to kPatchTriangles triangles grown breadth-first across edges from the first unassigned one.
    topology.patchOf.assign(triangles, ~0u);
    topology.patchSlot.resize(triangles);
    topology.patchTriangles.reserve(triangles);
    topology.patchBegin.push_back(0);
    for (std::uint32_t seed = 0; seed < triangles; ++seed) {
        if (topology.patchOf[seed] != ~0u) continue;
        const auto patch = static_cast<std::uint32_t>(topology.patchBegin.size() - 1);
        const std::size_t begin = topology.patchTriangles.size();
        topology.patchOf[seed] = patch;
        topology.patchTriangles.push_back(seed);
        for (std::size_t i = begin; i < topology.patchTriangles.size(); ++i) {
            const std::uint32_t t = topology.patchTriangles[i];
            for (int k = 0; k < 3 && topology.patchTriangles.size() - begin < kPatchTriangles; ++k) {
                const std::uint32_t n = topology.neighbours[3 * std::size_t{t} + k];
                if (n == ~0u || topology.patchOf[n] != ~0u) continue;
                topology.patchOf[n] = patch;
                topology.patchTriangles.push_back(n);
            }
        }
        for (std::size_t i = begin; i < topology.patchTriangles.size(); ++i) {
            topology.patchSlot[topology.patchTriangles[i]] = static_cast<std::uint8_t>(i - begin);
        }
        topology.patchBegin.push_back(static_cast<std::uint32_t>(topology.patchTriangles.size()));
    }
    topology.vertexPatch.assign(mesh.vertexCount(), ~0u);
    for (std::uint32_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& patch = topology.vertexPatch[mesh.indices[3 * std::size_t{t} + k]];
            if (patch == ~0u) patch = topology.patchOf[t];
        }
    }
    const auto patches = static_cast<std::uint32_t>(topology.patchBegin.size() - 1);
    listPatchEdges(topology);
    // Patch moments about the bounding-box centre: near every triangle, so the sums stay well conditioned.
    topology.momentReference = box.valid ? 0.5 * (box.min + box.max) : glm::dvec3(0.0);
    topology.patchMoments.assign(patches, {0.0, glm::dvec3(0.0), topology.momentReference});
    for (std::uint32_t p = 0; p < patches; ++p) {
        for (std::uint32_t i = topology.patchBegin[p]; i < topology.patchBegin[p + 1]; ++i) {
            const std::size_t t = topology.patchTriangles[i];
            topology.patchMoments[p] += triangleMoments(mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                                                        mesh.positions[mesh.indices[3 * t + 2]], topology.momentReference);
        }
    }
    // Patch neighbours: across edges, and all the patches around a pinch.
    std::vector<std::uint64_t> pairs;
    for (std::uint32_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = topology.neighbours[3 * std::size_t{t} + k];
            if (n != ~0u && topology.patchOf[n] != topology.patchOf[t]) {
                pairs.push_back((static_cast<std::uint64_t>(topology.patchOf[t]) << 32) | topology.patchOf[n]);
            }
        }
    }
    for (std::uint32_t w : pinched) {
        const std::uint32_t first = topology.around[topology.aroundBegin[w]];
        for (std::uint32_t i = topology.aroundBegin[w] + 1; i < topology.aroundBegin[w + 1]; ++i) {
            const std::uint32_t a = topology.patchOf[first], b = topology.patchOf[topology.around[i]];
            if (a == b) continue;
            pairs.push_back((static_cast<std::uint64_t>(a) << 32) | b);
            pairs.push_back((static_cast<std::uint64_t>(b) << 32) | a);
        }
    }
    std::vector<std::uint64_t> scratch;
    detail::radixSort(pairs, scratch);
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    topology.patchNeighbourBegin.assign(std::size_t{patches} + 1, 0);
    for (std::uint64_t pair : pairs) ++topology.patchNeighbourBegin[(pair >> 32) + 1];
    for (std::uint32_t p = 0; p < patches; ++p) topology.patchNeighbourBegin[p + 1] += topology.patchNeighbourBegin[p];
    topology.patchNeighbours.reserve(pairs.size());
    for (std::uint64_t pair : pairs) topology.patchNeighbours.push_back(static_cast<std::uint32_t>(pair));
    return topology;
}

SplitResult splitMesh(const Mesh& mesh, const Welding& welding, const SplitTopology& topology, const CutPaths& paths,
                      double degenerateArea, const PieceRoom& room, const SplitBoundaryCallback& onBoundary,
                      bool parallel, const std::function<void()>& onSubdivisionQueued) {
    FREECUT_ASSERT(paths.status == CutPathStatus::Ok, "splitMesh needs closed cut paths");
    SplitResult result;
    SplitContext ctx{mesh, paths, RefinedMesh(mesh, welding, paths),
                     std::vector<std::uint8_t>(mesh.triangleCount(), 0), {}, {}, {}, {}};
    const SplitStatus status = subdivideCrossedTriangles(ctx, welding, degenerateArea, parallel, onSubdivisionQueued, result);
    if (status != SplitStatus::Ok) {
        result = SplitResult{};
        result.status = status;
        return result;
    }
    std::vector<std::uint64_t> scratch;
    detail::radixSort(ctx.markedEdges, scratch);
    ctx.markedEdges.erase(std::unique(ctx.markedEdges.begin(), ctx.markedEdges.end()), ctx.markedEdges.end());

    // Untouched triangles first, in input order, then the subdivisions.
    std::vector<std::uint32_t> replacedList;
    for (const TriangleChord& chord : paths.chords) {
        if (replacedList.empty() || replacedList.back() != chord.triangle) replacedList.push_back(chord.triangle);
    }
    PieceSeparator separator(ctx.refined, topology, ctx.replaced, ctx.newIndices, ctx.newMaterials, ctx.markedEdges,
                             std::move(replacedList));
    separator.run(paths, room, onBoundary, parallel, result);
    return result;
}

}  // namespace freecut
