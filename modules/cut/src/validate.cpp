#include "freecut/cut/validate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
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
    for (std::uint32_t index : mesh.indices) box.expand(mesh.positions[index]);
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

// Volume and first moments about a reference point near the mesh, which keeps
// the sums well conditioned for meshes far from the origin.
struct VolumeMoments {
    double volume = 0.0;
    glm::dvec3 firstMoment{0.0};
    glm::dvec3 reference{0.0};
};

VolumeMoments volumeMoments(const Mesh& mesh, const glm::dvec3& reference) {
    VolumeMoments m;
    m.reference = reference;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]] - m.reference;
        const glm::dvec3 b = mesh.positions[mesh.indices[3 * t + 1]] - m.reference;
        const glm::dvec3 c = mesh.positions[mesh.indices[3 * t + 2]] - m.reference;
        const double sixVolume = glm::dot(a, glm::cross(b, c));
        m.volume += sixVolume;
        m.firstMoment += sixVolume * (a + b + c);
    }
    m.firstMoment /= 24.0;
    m.volume /= 6.0;
    return m;
}

VolumeMoments volumeMoments(const Mesh& mesh) {
    const BoundingBox box = boundingBox(mesh);
    if (!box.valid) return {};
    return volumeMoments(mesh, 0.5 * (box.min + box.max));
}

VolumeProperties propertiesOf(const VolumeMoments& m) {
    return {m.volume, m.volume == 0.0 ? m.reference : m.reference + m.firstMoment / m.volume};
}

}  // namespace

double signedVolume(const Mesh& mesh) { return volumeMoments(mesh).volume; }

VolumeProperties volumeProperties(const Mesh& mesh) {
    return propertiesOf(volumeMoments(mesh));
}

VolumeProperties volumeProperties(const Mesh& mesh, const glm::dvec3& reference) {
    return propertiesOf(volumeMoments(mesh, reference));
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

/// Open-addressing counter for a few keys (the seam of one cut runs on every
/// cut, so no node-based map): a power-of-two table at most half full.
class SmallCounter {
public:
    explicit SmallCounter(std::size_t keys) {
        std::size_t size = 16;
        while (size < 2 * keys) size *= 2;
        keys_.assign(size, kEmpty);
        counts_.assign(size, 0);
    }
    /// Adds one to `key`'s count; returns the new count.
    std::uint32_t add(std::uint64_t key) {
        std::size_t slot = mix(key) & (keys_.size() - 1);
        while (keys_[slot] != kEmpty && keys_[slot] != key) slot = (slot + 1) & (keys_.size() - 1);
        keys_[slot] = key;
        return ++counts_[slot];
    }

private:
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
    static std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
        x ^= x >> 30;
        x *= 0xbf58476d1ce4e5b9ULL;
        x ^= x >> 27;
        x *= 0x94d049bb133111ebULL;
        return x ^ (x >> 31);
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint32_t> counts_;
};

/// Welded ids for a few corners by exact position (-0 and +0 are one point).
std::vector<std::uint32_t> weldCorners(const std::vector<glm::dvec3>& corners) {
    std::size_t size = 16;
    while (size < 2 * corners.size()) size *= 2;
    constexpr std::uint32_t kFree = ~0u;
    std::vector<std::uint32_t> first(size, kFree);  // slot -> first corner with that position
    std::vector<std::uint32_t> ids(corners.size());
    std::vector<std::uint32_t> idOfFirst(corners.size());
    std::uint32_t next = 0;
    for (std::uint32_t c = 0; c < corners.size(); ++c) {
        const glm::dvec3 p = corners[c] + glm::dvec3(0.0);  // -0 + 0 = +0: one bit pattern for zero
        std::uint64_t h = 0;
        for (int k = 0; k < 3; ++k) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &p[k], sizeof bits);
            h = (h ^ bits) * 0x100000001b3ULL + static_cast<std::uint64_t>(k);
        }
        std::size_t slot = (h ^ (h >> 29)) & (size - 1);
        while (first[slot] != kFree && corners[first[slot]] != corners[c]) slot = (slot + 1) & (size - 1);
        if (first[slot] == kFree) {
            first[slot] = c;
            idOfFirst[c] = next++;
        }
        ids[c] = idOfFirst[first[slot]];
    }
    return ids;
}

}  // namespace

namespace {

// Welded ids of the triangles' corners, 3 per triangle in order.
std::vector<std::uint32_t> weldTriangleCorners(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    std::vector<glm::dvec3> corners(3 * triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        for (std::size_t k = 0; k < 3; ++k) corners[3 * i + k] = mesh.positions[mesh.indices[3 * triangles[i] + k]];
    }
    return weldCorners(corners);
}

std::size_t overusedEdges(const std::vector<std::uint32_t>& ids) {
    SmallCounter directed(ids.size());
    std::size_t overused = 0;
    for (std::size_t c = 0; c < ids.size(); ++c) {
        const std::uint64_t a = ids[c];
        const std::uint64_t b = ids[c - c % 3 + (c + 1) % 3];
        if (a == b) ++overused;  // a collapsed edge is no 2-manifold edge either
        if (directed.add((a << 32) | b) == 2) ++overused;
    }
    return overused;
}

// Around a closed manifold point each triangle's next corner is exactly one
// other triangle's previous one; following those links walks one fan.
std::size_t pinchedPoints(const std::vector<std::uint32_t>& ids) {
    std::uint32_t pointCount = 0;
    for (std::uint32_t id : ids) pointCount = std::max(pointCount, id + 1);
    struct Corner {
        std::uint32_t next, prev;
    };
    // Corners grouped by point (a counting sort: the ids are dense).
    std::vector<std::uint32_t> groupBegin(std::size_t{pointCount} + 1, 0);
    for (std::uint32_t id : ids) ++groupBegin[id + 1];
    for (std::size_t p = 0; p < pointCount; ++p) groupBegin[p + 1] += groupBegin[p];
    std::vector<Corner> grouped(ids.size());
    std::vector<std::uint32_t> fill(groupBegin.begin(), groupBegin.end() - 1);
    for (std::size_t c = 0; c < ids.size(); ++c) {
        const std::size_t first = c - c % 3;
        grouped[fill[ids[c]]++] = {ids[first + (c + 1) % 3], ids[first + (c + 2) % 3]};
    }
    std::size_t pinched = 0;
    std::vector<std::uint32_t> link;
    for (std::size_t p = 0; p < pointCount; ++p) {
        const std::uint32_t begin = groupBegin[p], count = groupBegin[p + 1] - begin;
        link.assign(count, ~0u);
        bool complete = true;
        for (std::uint32_t i = 0; i < count && complete; ++i) {
            for (std::uint32_t j = 0; j < count && complete; ++j) {
                if (grouped[begin + j].prev != grouped[begin + i].next) continue;
                complete = link[i] == ~0u;
                link[i] = j;
            }
            complete = complete && link[i] != ~0u;
        }
        if (!complete) continue;
        std::uint32_t walked = 0;
        std::uint32_t at = 0;
        do {
            at = link[at];
            ++walked;
        } while (at != 0 && walked <= count);
        if (walked < count) ++pinched;
    }
    return pinched;
}

}  // namespace

std::size_t countOverusedEdges(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    return overusedEdges(weldTriangleCorners(mesh, triangles));
}

SeamReport checkSeam(const Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
    const std::vector<std::uint32_t> ids = weldTriangleCorners(mesh, triangles);
    return {overusedEdges(ids), pinchedPoints(ids)};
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
