// Bad and unusual input to cutMesh: every case gives a documented status or
// valid pieces, never a crash, and the input mesh is never modified. The
// policies are in the README ("Bad input and policies") and cut.h.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/cut/repair.h"
#include "freecut/cut/validate.h"
#include "primitives.h"

namespace freecut {
namespace {

using test::planeAtX;
using test::surfaceOf;
using test::worldLine;

Mesh unitBox() {
    return test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
}

/// Compared byte for byte: NaN coordinates must compare equal to themselves.
void expectBitIdentical(const Mesh& mesh, const Mesh& before) {
    ASSERT_EQ(mesh.positions.size(), before.positions.size());
    if (!mesh.positions.empty()) {  // memcmp must not see an empty vector's null data
        EXPECT_EQ(std::memcmp(mesh.positions.data(), before.positions.data(),
                              mesh.positions.size() * sizeof(glm::dvec3)),
                  0);
    }
    EXPECT_EQ(mesh.indices, before.indices);
}

/// Cuts `mesh` and checks that the status is `expected`, that there are no
/// pieces, and that the mesh is bit for bit what it was.
void expectRefused(const Mesh& mesh, const Stroke& stroke, CutStatus expected, const CutOptions& options = {}) {
    const Mesh before = mesh;
    const CutResult result = cutMesh(mesh, stroke, options);
    EXPECT_EQ(result.status, expected) << toString(result.status) << ": " << result.message;
    EXPECT_TRUE(result.pieces.empty());
    EXPECT_FALSE(result.message.empty()) << "every refusal says why";
    expectBitIdentical(mesh, before);
}

void expectValidCut(const Mesh& mesh, const Stroke& stroke, const std::string& label) {
    test::expectValidSolidCut(mesh, surfaceOf(stroke), cutMesh(mesh, stroke), label);
}

// Found by fuzz_cut (its input is tests/fuzz/corpus/cut/crash-huge-sweep-direction):
// a world stroke whose direction has a huge component overflowed the
// direction's length to infinity, normalised to zero and hit an assert in
// makeCylinder. Any finite non-zero direction is a direction.
TEST(BadInput, HugeAndTinySweepDirectionsCut) {
    const Mesh box = unitBox();
    for (const glm::dvec3 direction : {glm::dvec3(0.0, 0.0, -1e300), glm::dvec3(1e-300, 0.0, -1e308),
                                       glm::dvec3(0.0, 0.0, -4.9e-324), glm::dvec3(1e-320, 0.0, -1e-310)}) {
        expectValidCut(box, worldLine({0.3, -5.0, 5.0}, {0.3, 5.0, 5.0}, direction),
                       "direction z " + std::to_string(direction.z));
    }
}

// Found by fuzz_cut (its input is tests/fuzz/corpus/cut/timeout-stroke-along-the-sweep):
// a freeform world stroke whose points run along its sweep direction (almost
// all x), so that seen along the sweep its curve is 1e-13 across. The fit's
// check for loops halved every piece of that curve to the full depth (its
// rounding-level tangents all "turn") and compared the 65,827 points
// pairwise: 10 s in Release, minutes under the sanitizers. The check halves
// no piece below 1/65536 of its spacing now, and the stroke, which sweeps
// past the sphere, is refused. (The fuzz replay holds the time: its timeout
// is 10 s; the tests assert no times.)
TEST(BadInput, StrokeAlongItsSweepDirectionIsRefused) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.direction = {-0x1.7e31939393938p+1023, -0x1.622efbc895623p-3, -1.0};
    stroke.world.mode = StrokeMode::Freeform;
    stroke.world.interpolate = false;
    stroke.world.curve = {{-0x1.babababababacp+0, -0x1.bababababba5p+0, 3.0},
                          {0x1.09f58ffb0a8a8p-1, -0x1.babababababacp+0, 3.0},
                          {-0x1.bababababa84cp+0, -0x1.bababababab6p+0, 3.0},
                          {3.0, -0x1.babababababacp+0, 3.0},
                          {-0x1.babababababacp+0, -0x1.babababababacp+0, 3.0}};
    expectRefused(test::makeIcosphere(1.0, 2), stroke, CutStatus::MissesMesh);
}

// Found by fuzz_cut (its input is tests/fuzz/corpus/cut/crash-crossing-at-the-curve-end):
// a screen stroke that runs down and back up over itself. The fit's loop
// check found a crossing whose position along its polyline rounded to the
// very end of the last segment, and read the parameter one past the last
// (AddressSanitizer: heap-buffer-overflow); such a position is now that
// segment's end. The stroke lies left of the viewport and is refused.
TEST(BadInput, StrokeDoublingBackToItsEndIsRefused) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    Camera& camera = stroke.screen.camera;
    camera.projection = Projection::Perspective;
    camera.eye = {0x1.5d5d5d5d5d5d4p-3, 0x1.5d5d5d5d5d5d4p-3, 0x1.2babab014e40ap+2};
    camera.up = {0.0, 1.0, 0.0};
    camera.viewport = {800.0, 600.0};
    camera.orthoHeight = 0x1.2242078787879p+1;
    camera.fovYDeg = 0x1.169696969696ap+5;
    stroke.screen.mode = StrokeMode::Freeform;
    stroke.screen.interpolate = false;
    stroke.screen.tolerancePx = 0x1.da0d4073a6dap-1;
    stroke.screen.points = {{-0x1.c3c3c3c3c3c8p+1, -0x1.6ef91e0f7f0fp+5},
                            {-0x1.c3c3c3c3c3c8p+1, -0x1.6f0f0f0f0f0fp+5},
                            {-0x1.c3c3c3c3c3c8p+1, -0x1.a04f07bf87878p+6},
                            {-0x1.c3e5b6312148p+1, -0x1.6f0f0f0f0f0fp+5},
                            {-0x1.c3c3c3c3c3c8p+1, -0x1.6f0f0f0f0f0fp+5}};
    expectRefused(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2), stroke, CutStatus::MissesMesh);
}

TEST(BadInput, EmptyMeshIsEmptyMesh) {
    expectRefused(Mesh{}, planeAtX(0.3), CutStatus::EmptyMesh);
}

TEST(BadInput, IndexOutOfRangeIsInvalidMesh) {
    Mesh mesh = unitBox();
    mesh.indices[7] = static_cast<std::uint32_t>(mesh.positions.size());
    expectRefused(mesh, planeAtX(0.3), CutStatus::InvalidMesh);
}

TEST(BadInput, IndexCountNotMultipleOfThreeIsInvalidMesh) {
    Mesh mesh = unitBox();
    mesh.indices.pop_back();
    expectRefused(mesh, planeAtX(0.3), CutStatus::InvalidMesh);
}

TEST(BadInput, NonFiniteCoordinatesAreInvalidMesh) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        Mesh mesh = unitBox();
        mesh.positions[3].y = bad;
        expectRefused(mesh, planeAtX(0.3), CutStatus::InvalidMesh);
    }
}

TEST(BadInput, AttributeSizeMismatchIsInvalidMesh) {
    Mesh mesh = unitBox();
    mesh.normals.assign(mesh.positions.size() - 1, glm::vec3(0.0f, 0.0f, 1.0f));
    expectRefused(mesh, planeAtX(0.3), CutStatus::InvalidMesh);
}

// Open input: pieces of an open mesh cannot be closed by caps, so the default
// refuses it with NotClosed rather than return pieces that look solid.
/// The unit box without one triangle of its x = +1 face (a hole away from x = 0.3).
Mesh boxWithAHole() {
    Mesh mesh = unitBox();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const auto* corner = &mesh.indices[3 * t];
        if (mesh.positions[corner[0]].x == 1.0 && mesh.positions[corner[1]].x == 1.0 &&
            mesh.positions[corner[2]].x == 1.0) {
            mesh.indices.erase(mesh.indices.begin() + 3 * static_cast<std::ptrdiff_t>(t),
                               mesh.indices.begin() + 3 * static_cast<std::ptrdiff_t>(t) + 3);
            break;
        }
    }
    return mesh;
}

TEST(BadInput, OpenMeshIsRefusedWithNotClosed) {
    expectRefused(boxWithAHole(), planeAtX(0.3), CutStatus::NotClosed);
}

// With requireClosed = false (and no caps: an open mesh has no inside) the
// caller asks for a cut anyway: it is made where the cut loops close, and the
// pieces say they are open; a cut through the hole is an open path.
TEST(BadInput, OpenMeshCutsOpenWhenClosedIsNotRequired) {
    const Mesh open = boxWithAHole();
    CutOptions options = test::openCut();
    options.requireClosed = false;
    const CutResult result = cutMesh(open, planeAtX(0.3), options);
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    EXPECT_EQ(result.pieces.size(), 2u);
    std::size_t openPieces = 0;
    for (const Piece& piece : result.pieces) openPieces += !analyzeMesh(piece.mesh).closed;
    EXPECT_GE(openPieces, 1u);
    const Stroke throughTheHole = worldLine({-5.0, 5.0, 0.3}, {5.0, 5.0, 0.3}, {0.0, -1.0, 0.0});
    expectRefused(open, throughTheHole, CutStatus::EndsInsideMesh, options);
    EXPECT_EQ(cutMesh(open, planeAtX(0.9), options).status, CutStatus::Cut);
}

// A doubled face (the same triangle twice, opposite windings: a zero-volume
// flap) is safely repairable: the pair is removed and the rest cuts.
TEST(BadInput, DoubledFaceIsRepairedThenCut) {
    Mesh doubled = unitBox();
    const std::uint32_t a = doubled.indices[0], b = doubled.indices[1];
    const auto tip = static_cast<std::uint32_t>(doubled.positions.size());
    doubled.positions.push_back(glm::dvec3(3.0, 3.0, 3.0));  // the flap hangs from edge a-b
    doubled.indices.insert(doubled.indices.end(), {a, b, tip, b, a, tip});
    const CutResult result = cutMesh(doubled, planeAtX(0.3));
    EXPECT_EQ(result.stats.repairedTriangles, 2u);
    Mesh repaired = doubled;
    repaired.indices.resize(unitBox().indices.size());
    test::expectValidSolidCut(repaired, surfaceOf(planeAtX(0.3)), result, "doubled face");
}

// The same repair done once at load (repairAtLoad): the flap goes, a closed
// mesh and one the repair cannot close are left as they are.
TEST(BadInput, DoubledFaceIsRepairedAtLoadAndOthersAreLeftAlone) {
    Mesh doubled = unitBox();
    const std::uint32_t a = doubled.indices[0], b = doubled.indices[1];
    const auto tip = static_cast<std::uint32_t>(doubled.positions.size());
    doubled.positions.push_back(glm::dvec3(3.0, 3.0, 3.0));
    doubled.indices.insert(doubled.indices.end(), {a, b, tip, b, a, tip});
    EXPECT_EQ(repairAtLoad(doubled), 2u);
    EXPECT_TRUE(isValidSolid(analyzeMesh(doubled)));
    Mesh closed = unitBox();
    EXPECT_EQ(repairAtLoad(closed), 0u);
    EXPECT_EQ(closed.indices, unitBox().indices);
    Mesh open = unitBox();
    open.indices.resize(open.indices.size() - 3);
    const std::vector<std::uint32_t> openIndices = open.indices;
    EXPECT_EQ(repairAtLoad(open), 0u);
    EXPECT_EQ(open.indices, openIndices);
}

// Two boxes sharing one edge: that edge has four triangles. Nothing safe
// repairs it (which pairs belong together is a guess), so it is refused.
TEST(BadInput, NonManifoldEdgeIsRefusedWithNotClosed) {
    Mesh twoBoxes = unitBox();
    const Mesh second = test::makeBox(glm::dvec3(1.0, 1.0, -1.0), glm::dvec3(3.0, 3.0, 1.0), 1);
    const auto offset = static_cast<std::uint32_t>(twoBoxes.positions.size());
    twoBoxes.positions.insert(twoBoxes.positions.end(), second.positions.begin(), second.positions.end());
    for (std::uint32_t index : second.indices) twoBoxes.indices.push_back(index + offset);
    ASSERT_GT(analyzeMesh(twoBoxes).nonManifoldEdges, 0u);
    expectRefused(twoBoxes, planeAtX(0.3), CutStatus::NotClosed);
}

// Inside-out input (every triangle wound clockwise) is closed and
// consistently oriented, but its caps would face the wrong way: refused with
// InsideOut, which names the fix (reverse the winding).
TEST(BadInput, InsideOutMeshIsRefused) {
    Mesh inverted = unitBox();
    for (std::size_t t = 0; t < inverted.triangleCount(); ++t)
        std::swap(inverted.indices[3 * t + 1], inverted.indices[3 * t + 2]);
    expectRefused(inverted, planeAtX(0.3), CutStatus::InsideOut);
}

// Every triangle with its own three vertices (as STL-like or flat-shaded
// files store them): topology is by welded position, so this is a closed box.
TEST(BadInput, DuplicateVerticesWeldAndCut) {
    const Mesh shared = unitBox();
    Mesh split;
    for (std::uint32_t index : shared.indices) {
        split.positions.push_back(shared.positions[index]);
        split.indices.push_back(static_cast<std::uint32_t>(split.indices.size()));
    }
    expectValidCut(split, planeAtX(0.3), "unwelded box");
}

// A closed box whose front face holds a zero-area sliver (a, m, c) with m on
// the diagonal a-c: the sliver carries topology, not area.
Mesh boxWithZeroAreaTriangle() {
    Mesh mesh = unitBox();
    const std::uint32_t a = mesh.indices[0], b = mesh.indices[1], c = mesh.indices[2], d = mesh.indices[5];
    const auto m = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[c]));
    mesh.indices.erase(mesh.indices.begin(), mesh.indices.begin() + 6);
    mesh.indices.insert(mesh.indices.end(), {a, b, m, m, b, c, a, c, d, a, m, c});
    return mesh;
}

TEST(BadInput, ZeroAreaTrianglesCutAndNoneAreCreated) {
    const Mesh mesh = boxWithZeroAreaTriangle();
    const MeshReport report = analyzeMesh(mesh);
    ASSERT_TRUE(report.closed && report.oriented);
    ASSERT_EQ(report.degenerateTriangles, 1u);
    const CutResult result = cutMesh(mesh, planeAtX(0.3));
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    EXPECT_EQ(result.stats.degenerateFaces, 0u);
    std::size_t degenerate = 0;
    double volume = 0.0;
    for (const Piece& piece : result.pieces) {
        const MeshReport pieceReport = analyzeMesh(piece.mesh);
        EXPECT_TRUE(pieceReport.closed && pieceReport.manifold && pieceReport.oriented);
        EXPECT_GT(pieceReport.volume, 0.0);
        degenerate += pieceReport.degenerateTriangles;
        volume += pieceReport.volume;
    }
    EXPECT_LE(degenerate, 1u) << "the input's sliver may survive uncut; the cut adds none";
    EXPECT_NEAR(volume, 8.0, 1e-12);
}

// Several components: each crossed one splits, the others come back whole as
// pieces of their own.
TEST(BadInput, SeveralComponentsAreCutTogether) {
    Mesh three = unitBox();
    for (const double y : {4.0, 8.0}) {
        const Mesh other = test::makeBox(glm::dvec3(-1.0, y - 1.0, -1.0), glm::dvec3(1.0, y + 1.0, 1.0), 1);
        const auto offset = static_cast<std::uint32_t>(three.positions.size());
        three.positions.insert(three.positions.end(), other.positions.begin(), other.positions.end());
        for (std::uint32_t index : other.indices) three.indices.push_back(index + offset);
    }
    const Stroke acrossTwo = worldLine({0.3, -5.0, 5.0}, {0.3, 6.0, 5.0});
    const CutResult result = cutMesh(three, acrossTwo);
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    ASSERT_EQ(result.pieces.size(), 5u);
    std::size_t uncut = 0;
    double volume = 0.0;
    for (const Piece& piece : result.pieces) {
        const MeshReport report = analyzeMesh(piece.mesh);
        EXPECT_TRUE(isValidSolid(report));
        EXPECT_EQ(report.components, 1u);
        uncut += piece.capTriangles == 0;
        volume += report.volume;
    }
    EXPECT_EQ(uncut, 1u) << "the box at y = 8 comes back whole";
    EXPECT_NEAR(volume, 24.0, 1e-12);
}

Mesh transformed(Mesh mesh, double scale, glm::dvec3 offset) {
    for (glm::dvec3& p : mesh.positions) p = scale * p + offset;
    return mesh;
}

Stroke transformed(Stroke stroke, double scale, glm::dvec3 offset) {
    for (glm::dvec3& p : stroke.world.curve) p = scale * p + offset;
    return stroke;
}

// Tolerances are relative to the mesh's size, so a mesh far from the origin
// or a tiny one cuts like the unit one.
TEST(BadInput, FarFromTheOriginAndTinyMeshesCut) {
    const Mesh sphere = test::makeIcosphere(1.0, 3);
    std::vector<glm::dvec3> arc;
    for (int i = 0; i <= 16; ++i) {
        const double a = -1.2 + 2.4 * i / 16.0;
        arc.emplace_back(std::sin(a) * 2.2, std::cos(a) * 2.2 - 2.0, 3.0);
    }
    Stroke curved = worldLine({}, {});
    curved.world.curve = arc;
    curved.world.mode = StrokeMode::Freeform;
    struct Placement {
        const char* name;
        double scale;
        glm::dvec3 offset;
    };
    for (const Placement& at :
         {Placement{"offset 1e6", 1.0, glm::dvec3(1e6, -1e6, 1e6)}, Placement{"scale 1e-6", 1e-6, glm::dvec3(0.0)},
          Placement{"scale 1e-6 at 1", 1e-6, glm::dvec3(1.0, 2.0, 3.0)},
          Placement{"scale 1e6", 1e6, glm::dvec3(0.0)}}) {
        const Mesh mesh = transformed(sphere, at.scale, at.offset);
        for (const Stroke& stroke :
             {transformed(planeAtX(0.3), at.scale, at.offset), transformed(curved, at.scale, at.offset)}) {
            expectValidCut(mesh, stroke, at.name);
        }
    }
}

// A self-intersecting stroke: one loop of a prolate cycloid (crossing itself
// transversally at (centre.x, centre.y + 0.59)) between two straight runs at
// y = centre.y + 0.8. A loop over the mesh makes a surface that crosses
// itself inside the solid, which no set of pieces can follow: refused with
// SelfIntersectingStroke. A loop outside the silhouette does not matter:
// the straight run cuts.
Stroke loopedStroke(glm::dvec2 centre) {
    constexpr double kSlope = 0.3, kRadius = 0.8;  // x = kSlope t - kRadius sin t, y = -kRadius cos t
    Stroke stroke = worldLine({}, {});
    stroke.world.mode = StrokeMode::Freeform;
    stroke.world.curve.clear();
    auto add = [&](double x, double y) { stroke.world.curve.emplace_back(centre.x + x, centre.y + y, 5.0); };
    const double start = -kSlope * std::numbers::pi;
    for (int i = 0; i < 8; ++i) add(-4.0 + (start + 4.0) * i / 8.0, kRadius);
    for (int i = 0; i <= 64; ++i) {
        const double t = std::numbers::pi * (-1.0 + 2.0 * i / 64.0);
        add(kSlope * t - kRadius * std::sin(t), -kRadius * std::cos(t));
    }
    for (int i = 1; i <= 8; ++i) add(-start + (4.0 + start) * i / 8.0, kRadius);
    return stroke;
}

TEST(BadInput, SelfIntersectingStrokeOverTheMeshIsRefused) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 3);
    expectRefused(box, loopedStroke({0.0, -0.2}), CutStatus::SelfIntersectingStroke);
}

// On a mesh large enough to be cut by both threads, the first caps are
// started beside the split and wait for its boundary; the split refuses the
// stroke before it has one, and the caps are cancelled, not waited for.
TEST(BadInput, SelfIntersectingStrokeOverALargeMeshIsRefusedWhileItsCapsWait) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 16);
    ASSERT_GE(box.triangleCount(), 1024u);
    for (int round = 0; round < 20; ++round) {
        expectRefused(box, loopedStroke({0.0, -0.2}), CutStatus::SelfIntersectingStroke);
    }
}

TEST(BadInput, SelfIntersectingStrokeOutsideTheMeshCuts) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 3);
    expectValidCut(box, loopedStroke({-2.6, -0.4}), "loop left of the box");
}

}  // namespace
}  // namespace freecut
