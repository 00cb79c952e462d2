// Issue 9, point 7: a cut's peak memory is bounded by 3x the input mesh.
// This suite links tools/memory_meter.cpp, whose replacement operator new
// counts live heap bytes, so the bound is a measured property of each cut
// (deterministic: the same cut allocates the same bytes), not a timing.
// The mesh is prepared beforehand, once, as a game does at load time; the
// returned pieces count towards the peak.

#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/repair.h"
#include "freecut/io/mesh_io.h"
#include "freecut/io/stroke_io.h"
#include "memory_meter.h"
#include "test_support.h"

namespace freecut {
namespace {

/// The bound: peak heap bytes of one cut over the input's array bytes.
constexpr double kMaxPeakOverMesh = 3.0;

struct MemoryScene {
    const char* name;    ///< the stroke files are tools/bench/NAME-{freeform,straight}.json
    const char* mesh;    ///< file name
    bool shared;         ///< in ../shared/meshes (else assets/)
};

constexpr MemoryScene kScenes[] = {
    {"sphere-hi", "sphere-hi.glb", false}, {"knot", "knot.ply", true},
    {"bunny-8k", "bunny-8k.ply", true},    {"armadillo", "armadillo.obj", true},
    {"dragon-100k", "dragon-100k.ply", true},
};

class CutMemory : public ::testing::TestWithParam<MemoryScene> {};

TEST_P(CutMemory, PeakOfEveryBenchStrokeIsAtMostThreeTimesTheMesh) {
    const MemoryScene& scene = GetParam();
    if (scene.shared) FREECUT_REQUIRE_SHARED_MESHES();
    const std::string path = (scene.shared ? test::sharedMesh(scene.mesh) : test::assetPath(scene.mesh)).string();
    io::LoadResult loaded = io::readMeshFile(path);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    // A game repairs a mesh's safe defects once, at load (dragon-100k's
    // doubled face); cutMesh would otherwise repair a copy on every cut.
    (void)repairAtLoad(loaded.mesh);
    const PreparedMesh prepared = prepareMesh(loaded.mesh);
    ASSERT_TRUE(prepared.closed) << path;
    const std::size_t meshBytes = bench::meshBytes(loaded.mesh);
    for (const char* kind : {"freeform", "straight"}) {
        const std::string strokePath = std::string(FREECUT_BENCH_DIR) + "/" + scene.name + "-" + kind + ".json";
        const io::StrokeFileResult strokes = io::readStrokeFile(strokePath);
        ASSERT_TRUE(strokes.ok) << strokes.error;
        ASSERT_EQ(strokes.strokes.size(), 1u) << strokePath;
        const CutResult result = cutMesh(loaded.mesh, prepared, strokes.strokes.front());
        ASSERT_EQ(result.status, CutStatus::Cut) << strokePath << ": " << result.message;
        const std::size_t peak = bench::peakCutBytes(loaded.mesh, prepared, strokes.strokes.front());
        EXPECT_LE(double(peak), kMaxPeakOverMesh * double(meshBytes))
            << scene.name << " " << kind << ": peak " << peak << " B for a mesh of " << meshBytes << " B ("
            << double(peak) / double(meshBytes) << "x)";
        // The meter sees the cut at all: its result alone is most of a mesh.
        EXPECT_GT(double(peak), 0.5 * double(meshBytes)) << scene.name << " " << kind;
    }
}

INSTANTIATE_TEST_SUITE_P(BenchScenes, CutMemory, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<MemoryScene>& scene) {
                             std::string name = scene.param.name;
                             for (char& c : name) {
                                 if (c == '-') c = '_';
                             }
                             return name;
                         });

}  // namespace
}  // namespace freecut
