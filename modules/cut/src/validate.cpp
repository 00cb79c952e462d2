#include "freecut/cut/validate.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "position_hash.h"
#include "union_find.h"

namespace freecut {

double BoundingBox::diagonal() const { return valid ? glm::length(max - min) : 0.0; }

void BoundingBox::expand(const glm::dvec3& p) {
    if (!valid) {
        min = max = p;
        valid = true;
        return;
    }
    min = glm::min(min, p);
    max = glm::max(max, p);
}

BoundingBox boundingBox(const Mesh& mesh) {
    BoundingBox box;
    if (mesh.indices.empty()) return box;
    // Per axis in plain doubles: prepareMesh runs this over every corner.
    const glm::dvec3& first = mesh.positions[mesh.indices[0]];
    double lo[3] = {first.x, first.y, first.z}, hi[3] = {first.x, first.y, first.z};
    for (std::uint32_t index : mesh.indices) {
        const glm::dvec3& p = mesh.positions[index];
        const double q[3] = {p.x, p.y, p.z};
        for (int axis = 0; axis < 3; ++axis) {
            lo[axis] = std::min(lo[axis], q[axis]);
            hi[axis] = std::max(hi[axis], q[axis]);
        }
    }
    box.min = {lo[0], lo[1], lo[2]};
    box.max = {hi[0], hi[1], hi[2]};
    box.valid = true;
    return box;
}

double degenerateAreaThreshold(const BoundingBox& bbox) {
    const double diagonal = bbox.diagonal();
    return kDegenerateAreaRelative * diagonal * diagonal;
}

double triangleArea(const Mesh& mesh, std::size_t triangle) {
    const glm::dvec3& a = mesh.positions[mesh.indices[3 * triangle]];
    const glm::dvec3& b = mesh.positions[mesh.indices[3 * triangle + 1]];
    const glm::dvec3& c = mesh.positions[mesh.indices[3 * triangle + 2]];
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

double surfaceArea(const Mesh& mesh) {
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) area += triangleArea(mesh, t);
    return area;
}

namespace {

VolumeMoments volumeMoments(const Mesh& mesh) {
    const BoundingBox box = boundingBox(mesh);
    if (!box.valid) return {};
    return volumeMoments(mesh, 0.5 * (box.min + box.max));
}

}  // namespace

VolumeMoments volumeMoments(const Mesh& mesh, const glm::dvec3& reference) {
    VolumeMoments m;
    m.reference = reference;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]] - m.reference;
        const glm::dvec3 b = mesh.positions[mesh.indices[3 * t + 1]] - m.reference;
        const glm::dvec3 c = mesh.positions[mesh.indices[3 * t + 2]] - m.reference;
        // The tetrahedron (reference, a, b, c): its first moment is six volumes times the sum of its points, over 24.
        const double six = sixVolume(a, b, c);
        m.volume += six;
        m.firstMoment += six * (a + b + c);
    }
    m.firstMoment /= 24.0;
    m.volume /= 6.0;
    return m;
}

VolumeProperties volumeProperties(const VolumeMoments& m) {
    return {m.volume, m.volume == 0.0 ? m.reference : m.reference + m.firstMoment / m.volume};
}

double signedVolume(const Mesh& mesh) { return volumeMoments(mesh).volume; }

VolumeProperties volumeProperties(const Mesh& mesh) {
    return volumeProperties(volumeMoments(mesh));
}

VolumeProperties volumeProperties(const Mesh& mesh, const glm::dvec3& reference) {
    return volumeProperties(volumeMoments(mesh, reference));
}

glm::dvec3 volumeCentroid(const Mesh& mesh) { return volumeProperties(mesh).centroid; }

std::size_t degenerateTriangleCount(const Mesh& mesh, double areaThreshold) {
    std::size_t count = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (triangleArea(mesh, t) < areaThreshold) ++count;
    }
    return count;
}

namespace {

// One directed use of an undirected welded edge by a triangle.
struct EdgeUse {
    std::uint32_t low, high;  // welded vertex ids, low < high (or equal for a collapsed edge)
    std::uint32_t triangle;
    bool forward;             // the triangle walks low -> high
    bool operator<(const EdgeUse& o) const {
        return low != o.low ? low < o.low : (high != o.high ? high < o.high : triangle < o.triangle);
    }
};

struct Topology {
    Welding welding;
    std::vector<EdgeUse> uses;  // sorted, grouped by undirected edge
};

Topology buildTopology(const Mesh& mesh) {
    Topology topo;
    topo.welding = weldByPosition(mesh.positions);
    const std::size_t triangles = mesh.triangleCount();
    topo.uses.reserve(3 * triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = topo.welding.canonical[mesh.indices[3 * t + k]];
            const std::uint32_t b = topo.welding.canonical[mesh.indices[3 * t + (k + 1) % 3]];
            topo.uses.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), a < b});
        }
    }
    std::sort(topo.uses.begin(), topo.uses.end());
    return topo;
}

template <typename Visit>
void forEachEdgeGroup(const std::vector<EdgeUse>& uses, Visit&& visit) {
    for (std::size_t begin = 0; begin < uses.size();) {
        std::size_t end = begin + 1;
        while (end < uses.size() && uses[end].low == uses[begin].low && uses[end].high == uses[begin].high) ++end;
        visit(begin, end);
        begin = end;
    }
}

int cornerOf(const Mesh& mesh, const Welding& welding, std::uint32_t triangle, std::uint32_t weldedVertex) {
    for (int k = 0; k < 3; ++k) {
        if (welding.canonical[mesh.indices[3 * triangle + k]] == weldedVertex) return k;
    }
    FREECUT_ASSERT(false, "vertex is not a corner of the triangle");
    return 0;
}

// A vertex is manifold when the triangles around it form one fan, i.e. their
// corners at the vertex are connected through the two-triangle edges around it.
std::size_t countNonManifoldVertices(const Mesh& mesh, const Topology& topo) {
    const std::size_t triangles = mesh.triangleCount();
    detail::UnionFind corners(3 * triangles);
    forEachEdgeGroup(topo.uses, [&](std::size_t begin, std::size_t end) {
        if (end - begin != 2 || topo.uses[begin].low == topo.uses[begin].high) return;
        const std::uint32_t t1 = topo.uses[begin].triangle;
        const std::uint32_t t2 = topo.uses[begin + 1].triangle;
        for (std::uint32_t v : {topo.uses[begin].low, topo.uses[begin].high}) {
            corners.unite(3 * t1 + cornerOf(mesh, topo.welding, t1, v), 3 * t2 + cornerOf(mesh, topo.welding, t2, v));
        }
    });
    std::vector<std::int64_t> fanRoot(topo.welding.weldedCount, -1);
    std::vector<bool> counted(topo.welding.weldedCount, false);
    std::size_t nonManifold = 0;
    for (std::uint32_t c = 0; c < 3 * triangles; ++c) {
        const std::uint32_t v = topo.welding.canonical[mesh.indices[c]];
        const std::uint32_t root = corners.find(c);
        if (fanRoot[v] < 0) {
            fanRoot[v] = root;
        } else if (fanRoot[v] != root && !counted[v]) {
            counted[v] = true;
            ++nonManifold;
        }
    }
    return nonManifold;
}

}  // namespace

MeshReport analyzeMesh(const Mesh& mesh) {
    FREECUT_ASSERT(checkMeshData(mesh) == MeshDataError::None, "analyzeMesh needs structurally valid mesh data");
    MeshReport report;
    report.storedVertices = mesh.positions.size();
    report.triangles = mesh.triangleCount();
    report.bbox = boundingBox(mesh);
    if (mesh.empty()) {
        report.unreferencedVertices = mesh.positions.size();
        return report;
    }
    const Topology topo = buildTopology(mesh);

    std::vector<bool> referenced(topo.welding.weldedCount, false);
    for (std::uint32_t index : mesh.indices) referenced[topo.welding.canonical[index]] = true;
    report.vertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), true));
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        // A stored vertex is unreferenced when no triangle uses its welded position.
        if (!referenced[topo.welding.canonical[v]]) ++report.unreferencedVertices;
    }

    detail::UnionFind components(report.triangles);
    forEachEdgeGroup(topo.uses, [&](std::size_t begin, std::size_t end) {
        ++report.edges;
        const std::size_t count = end - begin;
        if (count == 1) ++report.boundaryEdges;
        if (count >= 3) ++report.nonManifoldEdges;
        if (count == 2 && topo.uses[begin].forward == topo.uses[begin + 1].forward) ++report.misorientedEdges;
        for (std::size_t i = begin + 1; i < end; ++i) components.unite(topo.uses[begin].triangle, topo.uses[i].triangle);
    });
    for (std::uint32_t t = 0; t < report.triangles; ++t) {
        if (components.find(t) == t) ++report.components;
    }
    report.nonManifoldVertices = countNonManifoldVertices(mesh, topo);

    report.closed = report.boundaryEdges == 0 && report.nonManifoldEdges == 0;
    report.manifold = report.nonManifoldEdges == 0 && report.nonManifoldVertices == 0;
    report.oriented = report.misorientedEdges == 0 && report.nonManifoldEdges == 0;
    report.volume = signedVolume(mesh);
    report.area = surfaceArea(mesh);
    report.degenerateTriangles = degenerateTriangleCount(mesh, degenerateAreaThreshold(report.bbox));
    report.eulerCharacteristic = static_cast<long>(report.vertices) - static_cast<long>(report.edges) +
                                 static_cast<long>(report.triangles);
    if (report.closed && report.manifold) {
        report.genus = (2 * static_cast<long>(report.components) - report.eulerCharacteristic) / 2;
    }
    return report;
}

bool hasClosedOrientedEdges(const Mesh& mesh, const Welding& welding) {
    if (mesh.empty()) return false;
    // Each welded vertex's outgoing edges by a counting sort (a fan has a
    // handful): closed and oriented when no vertex has an outgoing edge
    // twice and every edge a -> b is met by b -> a. Linear in the mesh, where
    // sorting every half-edge costs a log factor (prepareMesh runs this per
    // spawned piece).
    const std::uint32_t vertices = welding.weldedCount;
    std::vector<std::uint32_t> begin(std::size_t{vertices} + 1, 0);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = welding.canonical[mesh.indices[3 * t + k]];
            if (a == welding.canonical[mesh.indices[3 * t + (k + 1) % 3]]) return false;
            ++begin[a + 1];
        }
    }
    for (std::uint32_t w = 0; w < vertices; ++w) begin[w + 1] += begin[w];
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1), target(mesh.indices.size());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = welding.canonical[mesh.indices[3 * t + k]];
            target[fill[a]++] = welding.canonical[mesh.indices[3 * t + (k + 1) % 3]];
        }
    }
    auto hasEdge = [&](std::uint32_t from, std::uint32_t to) {
        return std::find(target.begin() + begin[from], target.begin() + begin[from + 1], to) != target.begin() + begin[from + 1];
    };
    for (std::uint32_t a = 0; a < vertices; ++a) {
        for (std::uint32_t i = begin[a]; i < begin[a + 1]; ++i) {
            const std::uint32_t b = target[i];
            if (std::find(target.begin() + i + 1, target.begin() + begin[a + 1], b) != target.begin() + begin[a + 1]) {
                return false;  // a directed edge twice
            }
            if (!hasEdge(b, a)) return false;
        }
    }
    return true;
}

namespace {

/// Welded ids of the triangles' corners, 3 per triangle in order, by exact
/// position (-0 and +0 are one point); compact, in first-occurrence order.
/// Arrays without the zero fill a std::vector gives: every entry is written
/// before it is read, and the seam check runs on every cut.
struct CornerIds {
    std::unique_ptr<std::uint32_t[]> ids;
    std::size_t cornerCount = 0;
    std::uint32_t pointCount = 0;
};

// Two open-addressing tables over the corners alone (the seam of one cut
// runs on every cut: no node-based map, nothing sized by the mesh): one by
// vertex index, so that a vertex met again (each is a corner of a few seam
// triangles) costs neither its position nor a hash of it, and one by exact
// position for the vertices met first, which gives the point its id.
CornerIds weldTriangleCorners(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    const std::size_t cornerCount = 3 * triangles.size();
    std::size_t size = 16;
    while (size <= cornerCount) size *= 2;  // never full, and points are far fewer than corners
    const std::size_t mask = size - 1;
    constexpr std::uint32_t kFree = ~0u;
    struct Slot {
        std::uint32_t vertex;  ///< the vertex (by vertex) or the first vertex met at the position (by position); kFree if none
        std::uint32_t id;
    };
    std::vector<Slot> byVertex(size, Slot{kFree, 0}), byPosition(size, Slot{kFree, 0});
    CornerIds welded;
    welded.ids.reset(new std::uint32_t[cornerCount]);
    welded.cornerCount = cornerCount;
    auto pointId = [&](std::uint32_t vertex) {
        const glm::dvec3& p = mesh.positions[vertex];
        std::size_t slot = detail::positionHash(p) & mask;
        while (byPosition[slot].vertex != kFree && mesh.positions[byPosition[slot].vertex] != p) slot = (slot + 1) & mask;
        if (byPosition[slot].vertex == kFree) byPosition[slot] = {vertex, welded.pointCount++};
        return byPosition[slot].id;
    };
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const std::uint32_t* corners = &mesh.indices[3 * std::size_t{triangles[i]}];
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t vertex = corners[k];
            std::size_t slot = static_cast<std::size_t>((vertex * 0x9e3779b97f4a7c15ULL) >> 32) & mask;
            while (byVertex[slot].vertex != kFree && byVertex[slot].vertex != vertex) slot = (slot + 1) & mask;
            if (byVertex[slot].vertex == kFree) byVertex[slot] = {vertex, pointId(vertex)};
            welded.ids[3 * i + k] = byVertex[slot].id;
        }
    }
    return welded;
}

// Both checks from the corners grouped by point (a counting sort: the ids
// are dense), each corner as the points after and before it in its triangle.
// An over-used directed edge p -> q is two corners at p with the same next
// point (counted once however many more); a collapsed edge is a corner
// whose next point is its own. Around a closed manifold point each
// triangle's next corner is exactly one other triangle's previous one;
// following those links walks one fan, and a point whose links close into
// more than one fan is pinched. The corners of p are matched through a
// table indexed by the other point and stamped with p, so a fan costs a
// pass per corner, not one per pair of corners.
SeamReport checkCorners(const CornerIds& welded, bool pinches) {
    struct Corner {
        std::uint32_t next, prev;
    };
    const std::uint32_t* ids = welded.ids.get();
    const std::size_t cornerCount = welded.cornerCount;
    const std::uint32_t pointCount = welded.pointCount;
    // groupStart[p] counts down to the start of p's group as its corners are placed.
    std::vector<std::uint32_t> groupStart(std::size_t{pointCount} + 1, 0);
    for (std::size_t c = 0; c < cornerCount; ++c) ++groupStart[ids[c] + 1];
    for (std::size_t p = 0; p < pointCount; ++p) groupStart[p + 1] += groupStart[p];
    for (std::size_t p = 0; p < pointCount; ++p) groupStart[p] = groupStart[p + 1];
    const std::unique_ptr<Corner[]> grouped(new Corner[cornerCount]);
    for (std::size_t t = 0; t < cornerCount; t += 3) {
        const std::uint32_t a = ids[t], b = ids[t + 1], c = ids[t + 2];
        grouped[--groupStart[a]] = {b, c};
        grouped[--groupStart[b]] = {c, a};
        grouped[--groupStart[c]] = {a, b};
    }
    // Per other point q, for the fan of point `stamp`: how many corners go on to q, and which corner
    // comes from q (kMany: more than one).
    constexpr std::uint32_t kNone = ~0u, kMany = ~0u - 1;
    struct Neighbour {
        std::uint32_t nextStamp, nextUses, prevStamp, prevCorner;
    };
    const std::unique_ptr<Neighbour[]> around(new Neighbour[pointCount]);
    std::fill_n(around.get(), pointCount, Neighbour{kNone, 0, kNone, kNone});
    SeamReport report;
    std::vector<std::uint32_t> link;
    for (std::uint32_t p = 0; p < pointCount; ++p) {
        const std::uint32_t begin = groupStart[p], count = groupStart[p + 1] - begin;
        const Corner* fan = grouped.get() + begin;
        for (std::uint32_t i = 0; i < count; ++i) {
            Neighbour& next = around[fan[i].next];
            if (fan[i].next == p) ++report.overusedEdges;
            if (next.nextStamp != p) {
                next.nextStamp = p;
                next.nextUses = 1;
            } else if (++next.nextUses == 2) {
                ++report.overusedEdges;  // its second use
            }
            Neighbour& prev = around[fan[i].prev];
            if (prev.prevStamp != p) {
                prev.prevStamp = p;
                prev.prevCorner = i;
            } else {
                prev.prevCorner = kMany;
            }
        }
        if (!pinches) continue;
        if (link.size() < count) link.resize(count);
        bool complete = true;
        for (std::uint32_t i = 0; i < count && complete; ++i) {
            const Neighbour& next = around[fan[i].next];
            complete = next.prevStamp == p && next.prevCorner != kMany;
            link[i] = next.prevCorner;
        }
        if (!complete) continue;
        std::uint32_t walked = 0;
        std::uint32_t at = 0;
        do {
            at = link[at];
            ++walked;
        } while (at != 0 && walked <= count);
        if (walked < count) ++report.pinchedVertices;
    }
    return report;
}

}  // namespace

std::size_t countOverusedEdges(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    return checkCorners(weldTriangleCorners(mesh, triangles), false).overusedEdges;
}

SeamReport checkSeam(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    return checkCorners(weldTriangleCorners(mesh, triangles), true);
}

bool isClosed(const Mesh& mesh) { return analyzeMesh(mesh).closed; }
bool isManifold(const Mesh& mesh) { return analyzeMesh(mesh).manifold; }
bool isOriented(const Mesh& mesh) { return analyzeMesh(mesh).oriented; }
std::size_t componentCount(const Mesh& mesh) { return analyzeMesh(mesh).components; }

bool isValidSolid(const MeshReport& report) {
    return report.closed && report.manifold && report.oriented && report.volume > 0.0 &&
           report.degenerateTriangles == 0;
}

}  // namespace freecut
