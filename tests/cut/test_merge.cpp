// The merge attaches each cap region to the pieces beside it. Its regions
// can be prepared beforehand (capRegionMeshes, on the caps' thread beside
// the split) and each piece's seam checked in the piece's own task
// (MergeOptions::checkSeams): the pieces must be the same as a plain merge's,
// bit for bit, the seam report checkSeam's over the seam, and the pieces
// closed, manifold solids.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/merge.h"
#include "freecut/cut/tolerances.h"
#include "cut_checks.h"
#include "primitives.h"
#include "random_strokes.h"

namespace freecut {
namespace {

void expectPreparedMergeMatchesThePlainOne(const Mesh& mesh, const std::string& name) {
    const PreparedMesh prepared = prepareMesh(mesh);
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    const int strokes = test::kStrokeShapes * test::kStrokeViews;
    int merges = 0;
    for (int i = 0; i < strokes; ++i) {
        const std::string label = name + " stroke " + std::to_string(i);
        const StrokeSurfaceResult surface = buildRuledSurface(test::randomStroke(prepared.bbox, rng, test::cycledSpec(i)));
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << label;
        const CutPaths paths = test::defaultCutPaths(mesh, prepared, surface.surface);
        if (paths.status != CutPathStatus::Ok) continue;
        const double degenerateArea = degenerateAreaThreshold(prepared.bbox);
        SplitResult split = splitMesh(mesh, prepared.welding, prepared.topology, paths, degenerateArea);
        if (split.status != SplitStatus::Ok) continue;
        const CapResult caps = buildCaps(surface.surface, loopGeometry(paths), split.boundary.loopSegmentNormals,
                                         split.boundary.loopPointEdges);
        if (caps.status != CapStatus::Ok) continue;
        std::vector<SplitPiece> copy = split.pieces;
        MergeOptions options;
        options.degenerateArea = degenerateArea;
        const MergeResult plain = mergeCaps(std::move(copy), caps.cap, paths.loops.size(), options);
        options.parallel = true;
        options.checkSeams = true;
        const MergeResult checked =
            mergeCaps(std::move(split.pieces), caps.cap, capRegionMeshes(caps.cap), paths.loops.size(), options);
        ASSERT_EQ(plain.status, MergeStatus::Ok) << label;
        ASSERT_EQ(checked.status, plain.status) << label;
        ASSERT_EQ(checked.pieces.size(), plain.pieces.size()) << label;
        ++merges;
        for (std::size_t p = 0; p < plain.pieces.size(); ++p) {
            const MergedPiece& a = plain.pieces[p];
            const MergedPiece& b = checked.pieces[p];
            EXPECT_EQ(b.mesh.positions, a.mesh.positions) << label << " piece " << p;
            EXPECT_EQ(b.mesh.indices, a.mesh.indices) << label << " piece " << p;
            EXPECT_EQ(b.seamTriangles, a.seamTriangles) << label << " piece " << p;
            EXPECT_EQ(b.moments.volume, a.moments.volume) << label << " piece " << p;
            EXPECT_EQ(a.seam.overusedEdges + a.seam.pinchedVertices, 0u) << label << ": not asked, not checked";
            const SeamReport direct = checkSeam(b.mesh, b.seamTriangles);
            EXPECT_EQ(b.seam.overusedEdges, direct.overusedEdges) << label << " piece " << p;
            EXPECT_EQ(b.seam.pinchedVertices, direct.pinchedVertices) << label << " piece " << p;
            const MeshReport report = analyzeMesh(b.mesh);
            EXPECT_TRUE(report.closed && report.manifold && report.oriented) << label << " piece " << p;
            EXPECT_TRUE(b.seam.clean()) << label << " piece " << p << ": a closed manifold piece has a clean seam";
        }
    }
    EXPECT_GE(merges, strokes / 2) << name << ": strokes through the middle must mostly cut";
}

TEST(Merge, PreparedRegionsAndSeamsCheckedInTheTasksGiveThePlainMergesPiecesOnAnIcosphere) {
    expectPreparedMergeMatchesThePlainOne(test::makeIcosphere(1.0, 4), "icosphere");
}

TEST(Merge, PreparedRegionsAndSeamsCheckedInTheTasksGiveThePlainMergesPiecesOnATorus) {
    expectPreparedMergeMatchesThePlainOne(test::makeTorus(1.0, 0.3, 64, 24), "torus");
}

}  // namespace
}  // namespace freecut
