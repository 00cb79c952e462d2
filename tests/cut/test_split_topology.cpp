// splitTopology's edge neighbours and pinched corners against a plain
// reference (a map from welded edges to the triangles on them; a union-find
// over each vertex's triangles), on closed meshes, a mesh with a flipped
// triangle, two solids touching at a vertex (a pinch) and a fin on an edge
// (a non-manifold edge): the per-vertex counting and the walk around a
// closed fan must find what the direct search finds; and the patches' edge
// lists and the around entries' patches must hold those neighbours.

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "../../modules/cut/src/union_find.h"
#include "freecut/cut/split.h"
#include "freecut/cut/validate.h"
#include "primitives.h"

namespace freecut {
namespace {

struct ReferenceTopology {
    std::vector<std::uint32_t> neighbours;
    std::vector<std::uint8_t> pinchedCorners;  // empty when there are none
};

ReferenceTopology referenceTopology(const Mesh& mesh, const Welding& welding) {
    const std::size_t triangles = mesh.triangleCount();
    auto corner = [&](std::size_t t, int k) { return welding.canonical[mesh.indices[3 * t + k]]; };
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::set<std::uint32_t>> onEdge;
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
            if (a != b) onEdge[{std::min(a, b), std::max(a, b)}].insert(static_cast<std::uint32_t>(t));
        }
    }
    ReferenceTopology reference;
    reference.neighbours.assign(3 * triangles, ~0u);
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
            if (a == b) continue;
            const std::set<std::uint32_t>& users = onEdge[{std::min(a, b), std::max(a, b)}];
            if (users.size() == 2) reference.neighbours[3 * t + k] = *users.begin() == t ? *users.rbegin() : *users.begin();
        }
    }
    // Per vertex: its triangles joined across the edges at it.
    std::vector<std::vector<std::uint32_t>> fans(welding.weldedCount);
    for (std::size_t t = 0; t < triangles; ++t) {
        std::set<std::uint32_t> vertices{corner(t, 0), corner(t, 1), corner(t, 2)};
        for (std::uint32_t w : vertices) fans[w].push_back(static_cast<std::uint32_t>(t));
    }
    for (std::uint32_t w = 0; w < welding.weldedCount; ++w) {
        const std::vector<std::uint32_t>& fan = fans[w];
        detail::UnionFind sets(fan.size());
        std::size_t count = fan.size();
        for (std::size_t i = 0; i < fan.size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                if (corner(fan[i], k) != w && corner(fan[i], (k + 1) % 3) != w) continue;
                const std::uint32_t other = reference.neighbours[3 * std::size_t{fan[i]} + k];
                const auto at = std::find(fan.begin(), fan.end(), other);
                if (at != fan.end() && sets.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(at - fan.begin()))) --count;
            }
        }
        if (count <= 1) continue;
        reference.pinchedCorners.resize(triangles, 0);
        for (std::uint32_t t : fan) {
            for (int k = 0; k < 3; ++k) {
                if (corner(t, k) == w) reference.pinchedCorners[t] |= static_cast<std::uint8_t>(1u << k);
            }
        }
    }
    return reference;
}

// The patches' edge lists hold every neighbour pair of the patch's
// triangles: inside the patch once, by slots (lower first), to other patches
// by the neighbour, as the plain pass over the neighbours lists them.
void expectPatchEdgesMatchTheNeighbours(const SplitTopology& topology) {
    const auto patches = static_cast<std::uint32_t>(topology.patchBegin.size() - 1);
    ASSERT_EQ(topology.patchInnerEdgeBegin.size(), std::size_t{patches} + 1);
    ASSERT_EQ(topology.patchOuterEdgeBegin.size(), std::size_t{patches} + 1);
    for (std::uint32_t p = 0; p < patches; ++p) {
        std::multiset<std::pair<int, int>> inner, expectedInner;
        std::multiset<std::tuple<std::uint32_t, int, int>> outer, expectedOuter;
        for (std::uint32_t e = topology.patchInnerEdgeBegin[p]; e < topology.patchInnerEdgeBegin[p + 1]; ++e) {
            inner.insert({topology.patchInnerEdges[e][0], topology.patchInnerEdges[e][1]});
        }
        for (std::uint32_t e = topology.patchOuterEdgeBegin[p]; e < topology.patchOuterEdgeBegin[p + 1]; ++e) {
            const SplitTopology::OuterEdge& edge = topology.patchOuterEdges[e];
            outer.insert({edge.neighbourPatch, edge.neighbourSlot, edge.slot});
        }
        for (std::uint32_t i = topology.patchBegin[p]; i < topology.patchBegin[p + 1]; ++i) {
            const std::uint32_t t = topology.patchTriangles[i];
            ASSERT_EQ(topology.patchSlot[t], i - topology.patchBegin[p]);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = topology.neighbours[3 * std::size_t{t} + k];
                if (n == ~0u) continue;
                if (topology.patchOf[n] != p) {
                    expectedOuter.insert({topology.patchOf[n], topology.patchSlot[n], topology.patchSlot[t]});
                } else if (topology.patchSlot[t] < topology.patchSlot[n]) {
                    expectedInner.insert({topology.patchSlot[t], topology.patchSlot[n]});
                }
            }
        }
        EXPECT_EQ(inner, expectedInner) << "patch " << p;
        EXPECT_EQ(outer, expectedOuter) << "patch " << p;
    }
    ASSERT_EQ(topology.aroundPatch.size(), topology.around.size());
    ASSERT_EQ(topology.aroundSlot.size(), topology.around.size());
    for (std::size_t i = 0; i < topology.around.size(); ++i) {
        EXPECT_EQ(topology.aroundPatch[i], topology.patchOf[topology.around[i]]) << "around entry " << i;
        EXPECT_EQ(topology.aroundSlot[i], topology.patchSlot[topology.around[i]]) << "around entry " << i;
    }
}

void expectTopologyMatchesTheReference(const Mesh& mesh) {
    const Welding welding = weldByPosition(mesh.positions);
    const SplitTopology topology = splitTopology(mesh, welding, boundingBox(mesh));
    const ReferenceTopology reference = referenceTopology(mesh, welding);
    EXPECT_EQ(topology.neighbours, reference.neighbours);
    EXPECT_EQ(topology.pinchedCorners, reference.pinchedCorners);
    expectPatchEdgesMatchTheNeighbours(topology);
}

Mesh merged(const Mesh& a, const Mesh& b) {
    Mesh mesh = a;
    const auto offset = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), b.positions.begin(), b.positions.end());
    for (std::uint32_t index : b.indices) mesh.indices.push_back(offset + index);
    return mesh;
}

TEST(SplitTopology, NeighboursAndPinchesOfClosedMeshes) {
    expectTopologyMatchesTheReference(test::makeIcosphere(1.0, 3));
    expectTopologyMatchesTheReference(test::makeTorus(1.0, 0.3, 32, 12));
    expectTopologyMatchesTheReference(test::makeUVSphere(0.5, 12, 24));
    expectTopologyMatchesTheReference(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 3));
}

TEST(SplitTopology, NeighboursOfAMeshWithAFlippedTriangle) {
    Mesh mesh = test::makeIcosphere(1.0, 2);
    std::swap(mesh.indices[4], mesh.indices[5]);
    expectTopologyMatchesTheReference(mesh);
}

TEST(SplitTopology, TwoSolidsTouchingAtAVertexPinchIt) {
    // The boxes share the corner (1, 1, 1).
    const Mesh mesh = merged(test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1), test::makeBox(glm::dvec3(1.0), glm::dvec3(2.0), 1));
    expectTopologyMatchesTheReference(mesh);
    const SplitTopology topology = splitTopology(mesh, weldByPosition(mesh.positions), boundingBox(mesh));
    EXPECT_FALSE(topology.pinchedCorners.empty());
}

TEST(SplitTopology, AFinOnAnEdgeHasNoNeighboursThere) {
    Mesh mesh = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 2);
    // A fin: one more triangle on the box's first edge, out to a point beyond the box.
    const std::uint32_t a = mesh.indices[0], b = mesh.indices[1];
    mesh.positions.push_back(glm::dvec3(-1.0, -1.0, -1.0));
    mesh.indices.insert(mesh.indices.end(), {b, a, static_cast<std::uint32_t>(mesh.positions.size() - 1)});
    expectTopologyMatchesTheReference(mesh);
}

}  // namespace
}  // namespace freecut
