// Exact degeneracies (issue 9): cuts through existing vertices, along
// existing edges, coplanar with faces, tangent to the surface and through a
// vertex of a real mesh exactly. Each gives valid closed pieces whose
// volumes sum to the input's, or (a touch that removes no volume) a status
// with no pieces; never a zero-volume piece or a broken one.

#include <gtest/gtest.h>

#include <cmath>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/io/mesh_io.h"
#include "primitives.h"
#include "test_support.h"

namespace freecut {
namespace {

using test::planeAtX;
using test::surfaceOf;
using test::worldLine;

/// The plane z = `z`, seen from the side (the line runs along x, swept along -y).
Stroke horizontalPlane(double z) {
    return worldLine({-5.0, 5.0, z}, {5.0, 5.0, z}, {0.0, -1.0, 0.0});
}

std::size_t verticesWhere(const Mesh& mesh, auto&& predicate) {
    std::size_t count = 0;
    for (const glm::dvec3& p : mesh.positions) count += predicate(p);
    return count;
}

void expectValidOpenAndSolidCut(const Mesh& mesh, const Stroke& stroke, const std::string& label) {
    const RuledSurface surface = surfaceOf(stroke);
    test::expectValidOpenCut(mesh, surface, cutMesh(mesh, surface, test::openCut()), label + " (open)");
    test::expectValidSolidCut(mesh, surface, cutMesh(mesh, surface), label);
}

// The icosphere's equator z = 0 holds vertices of the icosahedron and every
// midpoint between them: the plane runs through vertices and along edges.
TEST(Degeneracies, IcospherePlaneThroughVerticesAndAlongEdges) {
    for (int level : {0, 1, 3}) {
        const Mesh sphere = test::makeIcosphere(1.0, level);
        ASSERT_GE(verticesWhere(sphere, [](const glm::dvec3& p) { return p.z == 0.0; }), 4u) << "level " << level;
        expectValidOpenAndSolidCut(sphere, horizontalPlane(0.0), "icosphere level " + std::to_string(level) + " z = 0");
        // Through the x = 0 vertices too (the icosahedron's (0, +-1, +-phi) ones), seen from above.
        expectValidOpenAndSolidCut(sphere, planeAtX(0.0), "icosphere level " + std::to_string(level) + " x = 0");
    }
}

// The box's face lattice: x = 0 runs along the grid edges of four faces and
// through the vertices on them.
TEST(Degeneracies, BoxPlaneAlongLatticeEdges) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 4);
    expectValidOpenAndSolidCut(box, planeAtX(0.0), "box-4 x = 0");
    expectValidOpenAndSolidCut(box, planeAtX(0.5), "box-4 x = 0.5");
    // The face diagonals of the 1x1 box: the plane x = y holds two of its edges' diagonals.
    const Mesh crate = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    expectValidOpenAndSolidCut(crate, worldLine({-5.0, -5.0, 5.0}, {5.0, 5.0, 5.0}, {0.0, 0.0, -1.0}), "box x = y");
    expectValidOpenAndSolidCut(crate, worldLine({-5.0, 5.0, 5.0}, {5.0, -5.0, 5.0}, {0.0, 0.0, -1.0}), "box x = -y");
}

/// A cut that touches the mesh without crossing it: either nothing is cut
/// (a status, no pieces) or the pieces are valid and none is empty of volume.
void expectTouchIsHarmless(const Mesh& mesh, const Stroke& stroke, const std::string& label) {
    SCOPED_TRACE(label);
    const RuledSurface surface = surfaceOf(stroke);
    const CutResult result = cutMesh(mesh, surface);
    if (result.status != CutStatus::Cut) {
        EXPECT_TRUE(result.status == CutStatus::MissesMesh || result.status == CutStatus::EndsInsideMesh)
            << toString(result.status) << ": " << result.message;
        EXPECT_TRUE(result.pieces.empty());
        return;
    }
    test::expectValidSolidCut(mesh, surface, result, label);
}

// The plane of a face: x = 1 holds the box's whole +x face.
TEST(Degeneracies, BoxCutExactlyAtAFacePlane) {
    for (int n : {1, 3}) {
        const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), n);
        expectTouchIsHarmless(box, planeAtX(1.0), "box-" + std::to_string(n) + " x = 1");
        expectTouchIsHarmless(box, planeAtX(-1.0), "box-" + std::to_string(n) + " x = -1");
        expectTouchIsHarmless(box, horizontalPlane(1.0), "box-" + std::to_string(n) + " z = 1");
    }
}

// Tangent planes: z = +-1 touch the UV sphere at its pole vertices only.
TEST(Degeneracies, StrokeTangentToTheSurface) {
    const Mesh sphere = test::makeUVSphere(1.0, 16, 24);
    expectTouchIsHarmless(sphere, horizontalPlane(1.0), "sphere tangent at the pole");
    expectTouchIsHarmless(sphere, horizontalPlane(-1.0), "sphere tangent at the other pole");
    // The sphere's equator ring, seen from above, is where a vertical cylinder
    // of radius 1 would graze it; a plane at x = 1 touches it at one vertex.
    expectTouchIsHarmless(sphere, planeAtX(1.0), "sphere grazed at its equator vertex");
}

// The plane z = r touches the torus along its top ring of vertices (every
// other vertex below it). The cut used to take the ring of edges for a cut
// loop (Cut with 951 non-manifold edges, later GeometryFailure); both
// triangles of each ring edge lie on one side of the plane, so the chords
// along it are a touch and are dropped: MissesMesh.
TEST(Degeneracies, StrokeTangentAlongARingOfVertices) {
    const Mesh torus = test::makeTorus(2.0, 0.5, 48, 24);
    ASSERT_EQ(verticesWhere(torus, [](const glm::dvec3& p) { return p.z == 0.5; }), 48u)
        << "a ring of vertices at the top";
    expectTouchIsHarmless(torus, horizontalPlane(0.5), "torus tangent along its top ring");
}

// A plane through a vertex of the knot exactly (the stroke's line passes
// through the vertex's coordinates, swept along an axis), at several vertices.
TEST(Degeneracies, StrokeThroughAKnotVertexExactly) {
    const io::LoadResult knot = io::readMeshFile(test::assetPath("knot.glb").string());
    ASSERT_TRUE(knot.ok) << knot.error;
    const BoundingBox box = boundingBox(knot.mesh);
    const double reach = 2.0 * box.diagonal();
    for (std::size_t v = 0; v < knot.mesh.positions.size(); v += knot.mesh.positions.size() / 7) {
        const glm::dvec3 p = knot.mesh.positions[v];
        // The line through p along x, above the mesh, swept along -z: the plane y = p.y.
        const Stroke stroke =
            worldLine({p.x - reach, p.y, box.max.z + 1.0}, {p.x + reach, p.y, box.max.z + 1.0}, {0.0, 0.0, -1.0});
        const RuledSurface surface = surfaceOf(stroke);
        const CutResult result = cutMesh(knot.mesh, surface);
        test::expectValidSolidCut(knot.mesh, surface, result, "knot vertex " + std::to_string(v));
        bool throughVertex = false;
        for (const auto& loop : result.loopPoints) {
            for (const glm::dvec3& q : loop) throughVertex = throughVertex || q == p;
        }
        EXPECT_TRUE(throughVertex) << "the loop passes through vertex " << v << " itself";
    }
}

}  // namespace
}  // namespace freecut
