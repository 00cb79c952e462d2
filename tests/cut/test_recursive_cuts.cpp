// Recursive cuts (issue 9): 20 successive seeded random cuts, each of the
// largest piece so far (pieces of pieces, whose earlier caps are cut again),
// every invariant checked after each cut, and the volume of all pieces
// together conserved through the whole sequence.

#include <gtest/gtest.h>

#include <algorithm>

#include "cut_invariants.h"
#include "freecut/io/mesh_io.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

constexpr int kSuccessiveCuts = 20;
constexpr int kTriesPerCut = 20;  // strokes that miss a small piece are retried with the next seed
constexpr double kTotalVolumeRelative = 1e-9;

struct Solid {
    Mesh mesh;
    double volume = 0.0;
};

void cutRecursively(const Mesh& start, const std::string& name) {
    std::vector<Solid> pieces{{start, signedVolume(start)}};
    const double total = pieces.front().volume;
    std::uint64_t seed = std::hash<std::string>{}(name);
    for (int step = 0; step < kSuccessiveCuts; ++step) {
        const auto largest = std::max_element(pieces.begin(), pieces.end(),
                                              [](const Solid& a, const Solid& b) { return a.volume < b.volume; });
        const Solid target = *largest;
        const test::CutInput input = test::cutInput(target.mesh);
        ASSERT_TRUE(input.prepared.closed) << name << " step " << step;
        bool cut = false;
        for (int attempt = 0; attempt < kTriesPerCut && !cut; ++attempt, ++seed) {
            const Stroke stroke = test::seededStroke(input.prepared.bbox, seed);
            const StrokeSurfaceResult surface = buildRuledSurface(stroke);
            ASSERT_EQ(surface.status, StrokeStatus::Ok);
            const CutResult result = cutMesh(target.mesh, input.prepared, surface.surface);
            if (result.status == CutStatus::MissesMesh) continue;
            const std::string failure = test::solidCutFailure(input, surface.surface, result);
            if (!failure.empty()) {
                const auto file =
                    test::saveStrokeFile(stroke, test::scratchDir() / "failures",
                                         name + "-step-" + std::to_string(step) + "-seed-" + std::to_string(seed));
                FAIL() << name << " step " << step << " seed " << seed << ": " << failure
                       << "\n  stroke file: " << file;
            }
            pieces.erase(largest);
            for (const Piece& piece : result.pieces) pieces.push_back({piece.mesh, piece.volume});
            cut = true;
        }
        ASSERT_TRUE(cut) << name << " step " << step << ": " << kTriesPerCut << " strokes missed the largest piece";
        double sum = 0.0;
        for (const Solid& piece : pieces) sum += signedVolume(piece.mesh);
        EXPECT_NEAR(sum, total, kTotalVolumeRelative * std::abs(total)) << name << " after cut " << step;
    }
    EXPECT_GT(pieces.size(), static_cast<std::size_t>(kSuccessiveCuts)) << "every cut adds at least one piece";
}

Mesh loaded(const std::filesystem::path& path) {
    const io::LoadResult result = io::readMeshFile(path.string());
    EXPECT_TRUE(result.ok) << result.error;
    return result.mesh;
}

TEST(RecursiveCuts, TwentySuccessiveCutsOfTheBunny) {
    FREECUT_REQUIRE_SHARED_MESHES();
    cutRecursively(loaded(test::sharedMesh("bunny-8k.ply")), "bunny-8k");
}

TEST(RecursiveCuts, TwentySuccessiveCutsOfTheSharedKnot) {
    FREECUT_REQUIRE_SHARED_MESHES();
    cutRecursively(loaded(test::sharedMesh("knot.ply")), "knot.ply");
}

TEST(RecursiveCuts, TwentySuccessiveCutsOfTheKnotAsset) {
    cutRecursively(loaded(test::assetPath("knot.glb")), "knot.glb");
}

}  // namespace
}  // namespace freecut
