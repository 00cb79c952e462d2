#include "cut_checks.h"

#include "freecut/cut/tolerances.h"

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <set>

namespace freecut::test {

Stroke worldLine(glm::dvec3 from, glm::dvec3 to, glm::dvec3 direction) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.curve = {from, to};
    stroke.world.direction = direction;
    stroke.world.mode = StrokeMode::Line;
    return stroke;
}

Stroke planeAtX(double x) {
    return worldLine({x, -5.0, 5.0}, {x, 5.0, 5.0});
}

RuledSurface surfaceOf(const Stroke& stroke) {
    const StrokeSurfaceResult built = buildRuledSurface(stroke);
    EXPECT_EQ(built.status, StrokeStatus::Ok) << toString(built.status);
    return built.surface;
}

CutPaths defaultCutPaths(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface) {
    const SurfaceImage image(surface);
    CutPathOptions options;
    options.snapDistance = kSnapRelative * prepared.bbox.diagonal();
    options.chordTolerance = kDefaultChordToleranceRelative * prepared.bbox.diagonal();
    return traceCutPaths(mesh, prepared.welding, findCandidates(mesh, image, prepared.tree), surface, image, options);
}

CutOptions openCut() {
    CutOptions options;
    options.caps = false;
    return options;
}

namespace {

// The caps this cut made are a piece's last capTriangles triangles (merge.h);
// earlier caps of a re-cut piece are part of its surface here.
std::size_t firstNewCapTriangle(const Piece& piece) {
    return piece.mesh.triangleCount() - piece.capTriangles;
}

double nonCapArea(const Piece& piece) {
    double area = 0.0;
    for (std::size_t t = 0; t < firstNewCapTriangle(piece); ++t) area += triangleArea(piece.mesh, t);
    return area;
}

}  // namespace

void expectValidSolidCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                         const std::string& label) {
    SCOPED_TRACE(label);
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    const MeshReport inputReport = analyzeMesh(input);
    const double diagonal = inputReport.bbox.diagonal();
    double volume = 0.0, area = 0.0;
    std::set<std::array<double, 3>> capPoints;
    for (const glm::dvec3& p : result.capPositions) capPoints.insert({p.x, p.y, p.z});
    for (std::size_t p = 0; p < result.pieces.size(); ++p) {
        const Piece& piece = result.pieces[p];
        const MeshReport report = analyzeMesh(piece.mesh);
        EXPECT_TRUE(report.closed) << "piece " << p << ": " << report.boundaryEdges << " boundary, "
                                   << report.nonManifoldEdges << " non-manifold edges";
        EXPECT_TRUE(report.manifold) << "piece " << p << ": " << report.nonManifoldVertices << " non-manifold vertices";
        EXPECT_TRUE(report.oriented) << "piece " << p << ": " << report.misorientedEdges << " misoriented edges";
        EXPECT_GT(report.volume, 0.0) << "piece " << p;
        EXPECT_EQ(report.degenerateTriangles, 0u) << "piece " << p;
        EXPECT_GT(piece.capTriangles, 0u) << "piece " << p;
        EXPECT_NEAR(piece.volume, report.volume, 1e-9 * std::abs(inputReport.volume)) << "piece " << p << ": carried volume";
        if (report.volume > 0.0) {
            EXPECT_LE(glm::length(piece.centroid - volumeCentroid(piece.mesh)) * report.volume,
                      1e-9 * std::abs(inputReport.volume) * diagonal)
                << "piece " << p << ": carried centroid";
        }
        volume += report.volume;
        area += nonCapArea(piece) + piece.cancelledArea;
        for (std::size_t t = firstNewCapTriangle(piece); t < piece.mesh.triangleCount(); ++t) {
            EXPECT_EQ(piece.mesh.material(t), MaterialSlot::Interior);
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3& v = piece.mesh.positions[piece.mesh.indices[3 * t + k]];
                EXPECT_EQ(capPoints.count({v.x, v.y, v.z}), 1u) << "an Interior vertex that is no cap vertex";
            }
        }
    }
    EXPECT_NEAR(volume, inputReport.volume, 1e-9 * std::abs(inputReport.volume));
    EXPECT_NEAR(area, inputReport.area, 1e-9 * inputReport.area);
    double worst = 0.0;
    for (std::size_t i = 0; i < result.capPositions.size(); ++i) {
        const glm::dvec2 uv = result.capParameters[i];
        worst = std::max(worst, glm::length(surface.point(uv.x, uv.y) - result.capPositions[i]));
    }
    EXPECT_LE(worst, 1.01 * kSnapRelative * diagonal) << "every cap vertex on R(u, v)";
}

void expectValidOpenCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                        const std::string& label) {
    SCOPED_TRACE(label);
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    const MeshReport inputReport = analyzeMesh(input);
    double area = 0.0;
    std::vector<int> sidesPerLoop(result.loops.size(), 0);
    for (std::size_t p = 0; p < result.pieces.size(); ++p) {
        const Piece& piece = result.pieces[p];
        const MeshReport report = analyzeMesh(piece.mesh);
        EXPECT_EQ(report.nonManifoldEdges, 0u) << "piece " << p;
        EXPECT_EQ(report.misorientedEdges, 0u) << "piece " << p;
        EXPECT_EQ(report.degenerateTriangles, 0u) << "piece " << p;
        std::size_t loopEdges = 0;
        std::vector<int> sidesHere(result.loops.size(), 0);
        for (const PieceLoop& loop : piece.loops) {
            ASSERT_LT(loop.loop, result.loops.size());
            ++sidesPerLoop[loop.loop];
            ++sidesHere[loop.loop];
            loopEdges += loop.vertices.size();
            EXPECT_EQ(loop.vertices.size(), result.loops[loop.loop].nodes.size());
        }
        const bool bothSidesOfOneLoop = std::any_of(sidesHere.begin(), sidesHere.end(), [](int n) { return n > 1; });
        if (bothSidesOfOneLoop) {
            // A piece bounded by both sides of one loop (a ring cut once) has
            // the two sides at the same positions, which welding would join:
            // check instead that the sides use distinct vertices.
            for (std::size_t a = 0; a < piece.loops.size(); ++a) {
                for (std::size_t b = a + 1; b < piece.loops.size(); ++b) {
                    if (piece.loops[a].loop != piece.loops[b].loop) continue;
                    for (std::uint32_t va : piece.loops[a].vertices) {
                        EXPECT_EQ(std::count(piece.loops[b].vertices.begin(), piece.loops[b].vertices.end(), va), 0);
                    }
                }
            }
        } else {
            EXPECT_EQ(report.boundaryEdges, loopEdges) << "piece " << p << ": its open boundary is its cut loops";
        }
        area += report.area;
    }
    for (std::size_t l = 0; l < sidesPerLoop.size(); ++l) EXPECT_EQ(sidesPerLoop[l], 2) << "loop " << l;
    EXPECT_NEAR(area, inputReport.area, 1e-9 * inputReport.area);
    const double diagonal = inputReport.bbox.diagonal();
    EXPECT_LE(maxLoopDistanceToSurface(surface, result, false), 1e-9 * diagonal) << "crossings are on the surface";
    EXPECT_LE(maxLoopDistanceToSurface(surface, result, true), 1.01 * kSnapRelative * diagonal)
        << "snapped vertices are within the snap tolerance";
}

}  // namespace freecut::test
