// Caps on analytic cases: areas against closed forms and integrals, holes,
// several regions, and what the resolution changes.

#include <algorithm>
#include <cmath>
#include <future>
#include <numbers>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cut_checks.h"
#include "freecut/cut/caps.h"
#include "freecut/cut/cut.h"
#include "primitives.h"

namespace freecut {
namespace {

constexpr double kPi = std::numbers::pi;

RuledSurface planeSurface(glm::dvec3 from, glm::dvec3 to, glm::dvec3 direction) {
    return makeCylinder(makeUniformBSpline({from, to}, 1), direction);
}

double capArea(const Piece& piece) {
    double area = 0.0;
    for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) {
        if (piece.mesh.material(t) == MaterialSlot::Interior) area += triangleArea(piece.mesh, t);
    }
    return area;
}

std::size_t capTriangleCount(const Piece& piece) {
    std::size_t n = 0;
    for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) n += piece.mesh.material(t) == MaterialSlot::Interior;
    return n;
}

TEST(Caps, SphereCutByAPlaneHasDiskCapsOfAreaPiRSquared) {
    const Mesh sphere = test::makeIcosphere(1.0, 5);
    const double height = 0.3;
    const RuledSurface plane = planeSurface({-2.0, -2.0, height}, {2.0, 2.0, height}, {-1.0, 1.0, 0.0});
    const CutResult result = cutMesh(sphere, plane);
    test::expectValidSolidCut(sphere, plane, result, "sphere by plane");
    ASSERT_EQ(result.pieces.size(), 2u);
    // The mesh's section is a polygon inscribed in the circle of radius sqrt(1 - h^2);
    // at this tessellation (edges ~0.04) its area is within 0.2% of the circle's.
    const double circle = kPi * (1.0 - height * height);
    for (const Piece& piece : result.pieces) {
        EXPECT_NEAR(capArea(piece), circle, 2e-3 * circle);
        EXPECT_LE(capArea(piece), circle) << "inscribed in the true circle";
    }
    EXPECT_DOUBLE_EQ(capArea(result.pieces[0]), capArea(result.pieces[1])) << "one cap, two orientations";
}

TEST(Caps, SphereCutByACylinderHasTheCurvedCapAreaOfTheIntegral) {
    const Mesh sphere = test::makeIcosphere(1.0, 5);
    // Stroke: an arc of the circle x^2 + (y + 1.5)^2 = 1.8^2 in the plane z = 3, swept along -z.
    const double radius = 1.8, centreY = -1.5;
    std::vector<glm::dvec3> arc;
    for (int i = 0; i <= 64; ++i) {
        const double a = -1.1 + 2.2 * i / 64.0;
        arc.emplace_back(radius * std::sin(a), centreY + radius * std::cos(a), 3.0);
    }
    Stroke stroke;
    stroke.world.curve = arc;
    stroke.world.direction = {0.0, 0.0, -1.0};
    stroke.world.interpolate = true;
    const StrokeSurfaceResult built = buildRuledSurface(stroke);
    ASSERT_EQ(built.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(sphere, built.surface);
    test::expectValidSolidCut(sphere, built.surface, result, "sphere by cylinder");
    ASSERT_EQ(result.pieces.size(), 2u);
    // Area of the cylinder inside the unit sphere: for each angle a, the
    // generator at (x, y) has length 2 sqrt(1 - x^2 - y^2); integrate along the arc.
    double integral = 0.0;
    constexpr int kSteps = 200000;
    for (int i = 0; i < kSteps; ++i) {
        const double a = -kPi + 2.0 * kPi * (i + 0.5) / kSteps;
        const double x = radius * std::sin(a), y = centreY + radius * std::cos(a);
        const double inside = 1.0 - x * x - y * y;
        if (inside > 0.0) integral += 2.0 * std::sqrt(inside) * radius * (2.0 * kPi / kSteps);
    }
    for (const Piece& piece : result.pieces) EXPECT_NEAR(capArea(piece), integral, 5e-3 * integral);
    // The cap is curved: its normals are not all parallel.
    const Piece& piece = result.pieces[0];
    glm::vec3 first(0.0f);
    float smallestDot = 1.0f;
    for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) {
        if (piece.mesh.material(t) != MaterialSlot::Interior) continue;
        const glm::dvec3 &a = piece.mesh.positions[piece.mesh.indices[3 * t]], &b = piece.mesh.positions[piece.mesh.indices[3 * t + 1]],
                         &c = piece.mesh.positions[piece.mesh.indices[3 * t + 2]];
        const glm::vec3 n(glm::normalize(glm::cross(b - a, c - a)));
        if (first == glm::vec3(0.0f)) first = n;
        smallestDot = std::min(smallestDot, glm::dot(first, n));
    }
    EXPECT_LT(smallestDot, 0.9f);
}

TEST(Caps, TorusCutAlongItsEquatorGivesTwoPiecesWithAnnulusCaps) {
    const double R = 2.0, r = 0.6;
    const Mesh torus = test::makeTorus(R, r, 96, 48);
    // The plane z = 0 holds the ring's centre circle; offset a little so it crosses no vertex.
    const double z = 0.013;
    const RuledSurface plane = planeSurface({-4.0, -4.0, z}, {4.0, 4.0, z}, {-1.0, 1.0, 0.0});
    const CutResult result = cutMesh(torus, plane);
    test::expectValidSolidCut(torus, plane, result, "torus equator");
    ASSERT_EQ(result.pieces.size(), 2u);
    EXPECT_EQ(result.loops.size(), 2u) << "outer and inner circle";
    const double rz = std::sqrt(r * r - z * z);
    const double annulus = kPi * ((R + rz) * (R + rz) - (R - rz) * (R - rz));
    for (const Piece& piece : result.pieces) {
        EXPECT_NEAR(capArea(piece), annulus, 5e-3 * annulus);
        EXPECT_EQ(analyzeMesh(piece.mesh).genus, 1) << "half a torus, closed by its annulus, is still a ring";
    }
}

TEST(Caps, TorusCutAcrossItsHoleGivesTwoCShapedPieces) {
    const Mesh torus = test::makeTorus(2.0, 0.6, 96, 48);
    const RuledSurface plane = planeSurface({-4.0, 0.017, 3.0}, {4.0, 0.017, 3.0}, {0.0, 0.0, -1.0});
    const CutResult result = cutMesh(torus, plane);
    test::expectValidSolidCut(torus, plane, result, "torus across");
    ASSERT_EQ(result.pieces.size(), 2u);
    for (const Piece& piece : result.pieces) {
        const MeshReport report = analyzeMesh(piece.mesh);
        EXPECT_EQ(report.genus, 0) << "a C-shaped piece is a ball";
        EXPECT_EQ(report.components, 1u);
    }
}

TEST(Caps, ResolutionChangesOnlyTheCapInterior) {
    const Mesh sphere = test::makeIcosphere(1.0, 3);
    const RuledSurface plane = planeSurface({-2.0, -2.0, 0.1}, {2.0, 2.0, 0.1}, {-1.0, 1.0, 0.0});
    std::vector<std::size_t> interior;
    std::vector<std::size_t> surfaceTriangles;
    std::vector<double> volumes;
    for (int resolution : {6, 12, 24, 48}) {
        CutOptions options;
        options.capResolution = resolution;
        const CutResult result = cutMesh(sphere, plane, options);
        test::expectValidSolidCut(sphere, plane, result, "resolution " + std::to_string(resolution));
        ASSERT_EQ(result.pieces.size(), 2u);
        interior.push_back(result.stats.capVertices);
        surfaceTriangles.push_back(result.pieces[0].mesh.triangleCount() - capTriangleCount(result.pieces[0]));
        volumes.push_back(result.pieces[0].volume);
    }
    for (std::size_t i = 1; i < interior.size(); ++i) {
        EXPECT_GT(interior[i], interior[i - 1]) << "a finer grid has more interior cap vertices";
        EXPECT_EQ(surfaceTriangles[i], surfaceTriangles[0]) << "the piece's own surface is unchanged";
        EXPECT_NEAR(volumes[i], volumes[0], 1e-12) << "a planar cap's interior points change no volume";
    }
    // A 48 grid over the disk's bounding square, minus the points near the
    // rim, leaves about pi/4 of 48^2 points inside.
    EXPECT_GT(interior.back(), 1200u);
    EXPECT_LT(interior.back(), 48u * 48u);
}

// The grid's and the added interior points are R(u, v) of their parameters
// exactly (the caps evaluate the directrix once per grid column, with
// RuledSurface::point's arithmetic), and their normals are the surface's,
// on a curved cylinder and a curved cone with a fine grid (many columns).
TEST(Caps, InteriorCapVerticesAreExactlyTheSurfaceAtTheirParameters) {
    Mesh sphere = test::makeIcosphere(1.0, 4);
    for (const glm::dvec3& p : sphere.positions) sphere.normals.emplace_back(glm::normalize(p));  // so the pieces carry normals
    const std::vector<glm::dvec3> wavy{{-2.0, -0.2, 2.0}, {-1.0, 0.3, 2.0}, {0.0, -0.2, 2.0}, {1.0, 0.3, 2.0}, {2.0, -0.1, 2.0}};
    const RuledSurface cylinder = makeCylinder(makeUniformBSpline(wavy, 3), {0.0, 0.0, -1.0});
    const RuledSurface cone = makeCone(makeUniformBSpline(wavy, 3), {0.0, 0.0, 6.0});
    for (const RuledSurface* surface : {&cylinder, &cone}) {
        const std::string name = surface == &cylinder ? "cylinder" : "cone";
        CutOptions options;
        options.capResolution = 32;
        const CutResult result = cutMesh(sphere, *surface, options);
        test::expectValidSolidCut(sphere, *surface, result, name);
        ASSERT_EQ(result.status, CutStatus::Cut) << name;
        ASSERT_EQ(result.capPositions.size(), result.capParameters.size()) << name;
        ASSERT_GT(result.stats.capVertices, 200u) << name << ": a fine grid";
        ASSERT_LE(result.stats.capVertices, result.capPositions.size()) << name;
        const std::size_t first = result.capPositions.size() - result.stats.capVertices;
        for (std::size_t i = first; i < result.capPositions.size(); ++i) {
            const glm::dvec2& uv = result.capParameters[i];
            EXPECT_EQ(result.capPositions[i], surface->point(uv.x, uv.y)) << name << " cap vertex " << i;
        }
        // Each piece's cap vertices carry the surface's unit normal, up to the piece's side.
        std::size_t checked = 0;
        for (const Piece& piece : result.pieces) {
            ASSERT_EQ(piece.mesh.normals.size(), piece.mesh.positions.size()) << name;
            for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) {
                if (piece.mesh.material(t) != MaterialSlot::Interior) continue;
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = piece.mesh.indices[3 * t + k];
                    const auto at = std::find(result.capPositions.begin() + std::ptrdiff_t(first), result.capPositions.end(),
                                              piece.mesh.positions[v]);
                    if (at == result.capPositions.end()) continue;
                    const glm::dvec2& uv = result.capParameters[std::size_t(at - result.capPositions.begin())];
                    const glm::dvec3 expected = glm::normalize(surface->normal(uv.x, uv.y));
                    const double alignment = std::abs(glm::dot(glm::dvec3(piece.mesh.normals[v]), expected));
                    EXPECT_NEAR(alignment, 1.0, 1e-5) << name << " cap vertex at " << v;
                    ++checked;
                }
            }
        }
        EXPECT_GT(checked, 200u) << name;
    }
}

TEST(Caps, CapUVsAreWorldUnitsAlongTheStrokeAndTheGenerator) {
    Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2);
    for (const glm::dvec3& p : box.positions) box.uvs.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    const RuledSurface plane = planeSurface({-3.0, 0.2, 5.0}, {3.0, 0.2, 5.0}, {0.0, 0.0, -1.0});
    CutOptions options;
    options.capUvScale = 2.0;
    const CutResult result = cutMesh(box, plane, options);
    ASSERT_EQ(result.status, CutStatus::Cut);
    for (const Piece& piece : result.pieces) {
        for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) {
            if (piece.mesh.material(t) != MaterialSlot::Interior) continue;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = piece.mesh.indices[3 * t + k];
                const glm::dvec3& p = piece.mesh.positions[v];
                // u: arc length from the curve's start at x = -3; v: distance from z = 5 along -z.
                EXPECT_NEAR(piece.mesh.uvs[v].x, 2.0 * (p.x + 3.0), 1e-5);
                EXPECT_NEAR(piece.mesh.uvs[v].y, 2.0 * (5.0 - p.z), 1e-5);
            }
        }
    }
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// A hollow ball (a shell between two spheres, like a mug's wall): a plane cut
// gives each half an annulus cap that joins its outer and inner wall, which
// are separate mesh components until the merge makes them one piece.
TEST(Caps, HollowShellHalvesAreJoinedByTheirAnnulusCaps) {
    Mesh shell = test::makeIcosphere(1.0, 4);
    Mesh inner = test::makeIcosphere(0.6, 4);
    for (std::size_t t = 0; t < inner.triangleCount(); ++t) std::swap(inner.indices[3 * t + 1], inner.indices[3 * t + 2]);
    appendMesh(shell, inner);
    const double z = 0.05;
    const RuledSurface plane = planeSurface({-2.0, -2.0, z}, {2.0, 2.0, z}, {-1.0, 1.0, 0.0});
    const CutResult result = cutMesh(shell, plane);
    test::expectValidSolidCut(shell, plane, result, "hollow shell");
    ASSERT_EQ(result.pieces.size(), 2u) << "outer and inner wall of each half are one piece";
    EXPECT_EQ(result.loops.size(), 2u);
    const double annulus = kPi * ((1.0 - z * z) - (0.36 - z * z));
    for (const Piece& piece : result.pieces) {
        EXPECT_EQ(analyzeMesh(piece.mesh).components, 1u);
        EXPECT_EQ(analyzeMesh(piece.mesh).genus, 0);
        EXPECT_NEAR(capArea(piece), annulus, 1e-2 * annulus);
    }
}

// A loop turning through a quarter circle of radius 1e-7 in 14 points (as
// where a cut passes just beyond the snap distance of a mesh vertex: soak
// seed 6004937 on capsule.glb). With nothing but those points near the
// turn, the triangulation joins three nearly collinear ones of them; with
// CapOptions::degenerateArea the turn's centre becomes a Steiner point and
// no cap triangle is below that area.
// A square loop on a plane, counter-clockwise in Ω, with its outward normals.
// One loop of `corners` (counter-clockwise in Ω) on the plane z = 0 of
// planeSurface, with the outward normal of each of its segments.
struct PlanarLoop {
    RuledSurface plane = planeSurface({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
    LoopGeometry loops;
    std::vector<std::vector<glm::dvec3>> outward{1};
    explicit PlanarLoop(const std::vector<glm::dvec2>& corners) {
        loops.parameters.push_back(corners);
        loops.points.emplace_back();
        for (std::size_t i = 0; i < corners.size(); ++i) {
            loops.points[0].push_back(plane.point(corners[i].x, corners[i].y));
            const glm::dvec2 along = corners[(i + 1) % corners.size()] - corners[i];
            outward[0].push_back(plane.point(along.y, -along.x) - plane.point(0.0, 0.0));
        }
    }
};

// The cut builds its caps beside the split and gives them the mesh's side
// late, from another thread: the caps are the same as when it is given at
// once, the side is asked for once, and a side never given cancels them.
TEST(Caps, MeshSideGivenLateGivesTheSameCapsAndNoneCancelsThem) {
    const PlanarLoop square({{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}, {0.1, 0.9}});
    CapOptions options;
    options.resolution = 8;
    const CapResult direct = buildCaps(square.plane, square.loops, square.outward, {}, options);
    ASSERT_EQ(direct.status, CapStatus::Ok) << direct.message;
    ASSERT_GT(direct.cap.gridVertices, 0u);

    const std::vector<std::array<std::uint32_t, 2>> noEdges;
    std::promise<void> given;
    std::shared_future<void> ready = given.get_future().share();
    int asked = 0;
    std::thread giver([&] { given.set_value(); });
    const CapResult late = buildCaps(square.plane, square.loops, [&] {
        ++asked;
        ready.wait();
        return CapMeshSide{&square.outward, &noEdges};
    }, options);
    giver.join();
    ASSERT_EQ(late.status, CapStatus::Ok) << late.message;
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(late.cap.positions, direct.cap.positions);
    EXPECT_EQ(late.cap.triangles, direct.cap.triangles);

    const CapResult cancelled = buildCaps(square.plane, square.loops, [] { return CapMeshSide{}; }, options);
    EXPECT_EQ(cancelled.status, CapStatus::Cancelled);
    EXPECT_TRUE(cancelled.cap.triangles.empty());
}

TEST(Caps, TightTurnOfTheLoopGetsASteinerPointInsteadOfSlivers) {
    const double radius = 1e-7;
    std::vector<glm::dvec2> corners{{0.1, 0.1}, {0.9, 0.1}};
    for (int i = 0; i < 14; ++i) {  // the corner at (0.9, 0.9), rounded
        const double angle = 0.5 * kPi * i / 13.0;
        corners.push_back(glm::dvec2(0.9 - radius, 0.9 - radius) + radius * glm::dvec2(std::cos(angle), std::sin(angle)));
    }
    corners.push_back({0.1, 0.9});
    const PlanarLoop loop(corners);
    const RuledSurface& plane = loop.plane;
    const LoopGeometry& loops = loop.loops;
    const std::vector<std::vector<glm::dvec3>>& outward = loop.outward;
    const double threshold = 1e-16;
    auto smallest = [&](const CapResult& caps) {
        double least = 1.0;
        for (const auto& t : caps.cap.triangles) {
            const glm::dvec3& a = caps.cap.positions[t[0]];
            least = std::min(least, 0.5 * glm::length(glm::cross(caps.cap.positions[t[1]] - a, caps.cap.positions[t[2]] - a)));
        }
        return least;
    };
    const CapResult plain = buildCaps(plane, loops, outward, {});
    ASSERT_EQ(plain.status, CapStatus::Ok) << plain.message;
    EXPECT_LT(smallest(plain), threshold) << "the case needs the refinement";
    CapOptions options;
    options.degenerateArea = threshold;
    const CapResult refined = buildCaps(plane, loops, outward, {}, options);
    ASSERT_EQ(refined.status, CapStatus::Ok) << refined.message;
    EXPECT_GE(smallest(refined), threshold);
    EXPECT_GT(refined.cap.gridVertices, plain.cap.gridVertices);
    double area = 0.0;
    for (const auto& t : refined.cap.triangles) {
        const glm::dvec3& a = refined.cap.positions[t[0]];
        area += 0.5 * glm::length(glm::cross(refined.cap.positions[t[1]] - a, refined.cap.positions[t[2]] - a));
    }
    EXPECT_NEAR(area, 0.64, 1e-12) << "the same region, only triangulated otherwise";
}

// A strip of Ω 1/60 as wide as it is long on a bent surface: no grid point
// clears its loop, so its cap is two flat triangles of its four corners,
// far off the surface's bump (as where a loop runs along a mesh face and
// leaves it by a little: crate.glb soak seed 7287315). With
// CapOptions::flatTolerance the triangles that stray get Steiner points on
// the surface, and the cap comes closer to it.
TEST(Caps, FlatToleranceAddsSurfacePointsWhereNoGridPointFits) {
    const RuledSurface bump = makeCylinder(
        makeUniformBSpline({{-1.0, 0.0, 0.0}, {-0.3, 0.0, 0.6}, {0.3, 0.0, 0.6}, {1.0, 0.0, 0.0}}, 3), {0.0, 1.0, 0.0});
    const std::vector<glm::dvec2> corners{{0.2, 0.0}, {0.8, 0.0}, {0.8, 0.01}, {0.2, 0.01}};
    LoopGeometry loops;
    loops.parameters.push_back(corners);
    loops.points.emplace_back();
    std::vector<std::vector<glm::dvec3>> outward(1);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        loops.points[0].push_back(bump.point(corners[i].x, corners[i].y));
        const glm::dvec2 along = corners[(i + 1) % corners.size()] - corners[i];
        const glm::dvec2 middle = 0.5 * (corners[i] + corners[(i + 1) % corners.size()]);
        const glm::dvec2 out = 1e-3 * glm::dvec2(along.y, -along.x) / glm::length(along);  // counter-clockwise loop
        outward[0].push_back(bump.point(middle.x + out.x, middle.y + out.y) - bump.point(middle.x, middle.y));
    }
    auto farthest = [&](const CapResult& caps) {  // of a triangle's middle from the surface
        double worst = 0.0;
        for (const auto& t : caps.cap.triangles) {
            const glm::dvec2 uv = (caps.cap.parameters[t[0]] + caps.cap.parameters[t[1]] + caps.cap.parameters[t[2]]) / 3.0;
            const glm::dvec3 flat = (caps.cap.positions[t[0]] + caps.cap.positions[t[1]] + caps.cap.positions[t[2]]) / 3.0;
            worst = std::max(worst, glm::length(bump.point(uv.x, uv.y) - flat));
        }
        return worst;
    };
    const CapResult plain = buildCaps(bump, loops, outward, {});
    ASSERT_EQ(plain.status, CapStatus::Ok) << plain.message;
    EXPECT_EQ(plain.cap.gridVertices, 0u) << "no grid point fits the strip";
    CapOptions options;
    options.flatTolerance = 1e-3;
    const CapResult refined = buildCaps(bump, loops, outward, {}, options);
    ASSERT_EQ(refined.status, CapStatus::Ok) << refined.message;
    EXPECT_GT(refined.cap.gridVertices, 0u);
    EXPECT_LT(farthest(refined), 0.8 * farthest(plain));
    for (std::size_t i = 0; i < refined.cap.positions.size(); ++i) {
        const glm::dvec2 uv = refined.cap.parameters[i];
        EXPECT_LE(glm::length(bump.point(uv.x, uv.y) - refined.cap.positions[i]), 1e-15) << "cap vertex " << i;
    }
}

}  // namespace
}  // namespace freecut
