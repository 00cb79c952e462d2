// The property test at scale (issue 9): over 10,000 seeded random cuts of
// the cheaper closed meshes (procedural, assets/, ../shared/meshes), every
// shape (straight, wavy, zigzag, crossings) with every view (world,
// perspective, orthographic), each checked against every invariant of a
// solid cut (cut_invariants.h). A failure prints its seed and writes its
// stroke file under the build tree's test-scratch/failures/; it becomes a
// named test in test_regressions.cpp. One test per mesh so ctest runs them
// in parallel.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <functional>

#include "cut_invariants.h"
#include "freecut/io/mesh_io.h"
#include "primitives.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

struct ScaleCase {
    const char* name;
    std::function<Mesh()> mesh;
    int cuts;
};

Mesh assetMesh(const char* name) {
    const io::LoadResult loaded = io::readMeshFile(test::assetPath(name).string());
    EXPECT_TRUE(loaded.ok) << loaded.error;
    return loaded.mesh;
}

Mesh sharedMesh(const char* name) {
    const io::LoadResult loaded = io::readMeshFile(test::sharedMesh(name).string());
    EXPECT_TRUE(loaded.ok) << loaded.error;
    return loaded.mesh;
}

/// Seeds of one mesh: mesh index in the high bits, cut number below, so
/// that a reported seed alone replays the stroke (seededStroke).
std::uint64_t seedOf(std::uint64_t meshIndex, std::uint64_t cut) {
    return (meshIndex << 32) | cut;
}

/// Failures found here whose fixes have not landed: skipped by seed and kept
/// as DISABLED_ named tests in test_regressions.cpp with their stroke files.
struct KnownFailure {
    const char* mesh;
    std::uint64_t seed;
    const char* regression;
};
// None at present (the last five were fixed with their regressions); an
// entry reads {"crate.glb", 17583200972833127u, "Regression.DISABLED_..."}.
constexpr std::array<KnownFailure, 0> kKnownFailures{};

const KnownFailure* knownFailure(const std::string& mesh, std::uint64_t seed) {
    for (const KnownFailure& known : kKnownFailures) {
        if (mesh == known.mesh && seed == known.seed) return &known;
    }
    return nullptr;
}

class CutAtScale : public ::testing::TestWithParam<ScaleCase> {};

TEST_P(CutAtScale, EveryRandomCutKeepsTheInvariants) {
    const ScaleCase& c = GetParam();
    const bool shared =
        std::string(c.name).find('.') != std::string::npos && std::string(c.name).find(".glb") == std::string::npos;
    if (shared && !test::sharedMeshesAvailable())
        GTEST_SKIP() << "shared test meshes not found at " << test::sharedMeshesDir();
    const Mesh mesh = c.mesh();
    const test::CutInput input = test::cutInput(mesh);
    ASSERT_TRUE(input.prepared.closed) << c.name;
    const std::uint64_t meshIndex = std::hash<std::string>{}(c.name) & 0xffffffu;
    int cut = 0, missed = 0, failed = 0, known = 0;
    for (int i = 0; i < c.cuts; ++i) {
        const std::uint64_t seed = seedOf(meshIndex, static_cast<std::uint64_t>(i));
        if (const KnownFailure* skip = knownFailure(c.name, seed)) {
            std::printf("%s seed %llu: known failure, see %s\n", c.name, static_cast<unsigned long long>(seed),
                        skip->regression);
            ++known;
            continue;
        }
        const Stroke stroke = test::seededStroke(input.prepared.bbox, seed);
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << "seed " << seed;
        const CutResult result = cutMesh(mesh, input.prepared, surface.surface);
        if (result.status == CutStatus::MissesMesh) {
            ++missed;
            continue;
        }
        const std::string failure = test::solidCutFailure(input, surface.surface, result);
        if (failure.empty()) {
            ++cut;
            continue;
        }
        const auto file = test::saveStrokeFile(stroke, test::scratchDir() / "failures",
                                               std::string(c.name) + "-seed-" + std::to_string(seed));
        ADD_FAILURE() << c.name << " seed " << seed << ": " << failure << "\n  stroke file: " << file;
        if (++failed >= 5) break;  // enough to go on with
    }
    std::printf("%s: %d cuts checked, %d missed, %d failed, %d known failures skipped\n", c.name, cut, missed, failed,
                known);
    EXPECT_GT(cut, c.cuts / 2) << "strokes through the middle must mostly cut";
}

std::string caseName(const ::testing::TestParamInfo<ScaleCase>& info) {
    std::string name = info.param.name;
    for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(
    TenThousandCuts, CutAtScale,
    ::testing::Values(
        ScaleCase{"box-1", [] { return test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1); }, 1200},
        ScaleCase{"box-6", [] { return test::makeBox(glm::dvec3(-1.0, -0.5, -2.0), glm::dvec3(1.0, 0.5, 2.0), 6); },
                  1000},
        ScaleCase{"icosphere-3", [] { return test::makeIcosphere(1.0, 3); }, 1000},
        ScaleCase{"uvsphere", [] { return test::makeUVSphere(1.0, 16, 24); }, 1000},
        ScaleCase{"torus", [] { return test::makeTorus(2.0, 0.6, 40, 20); }, 1000},
        ScaleCase{"crate.glb", [] { return assetMesh("crate.glb"); }, 1000},
        ScaleCase{"plank.glb", [] { return assetMesh("plank.glb"); }, 1000},
        ScaleCase{"rock.glb", [] { return assetMesh("rock.glb"); }, 800},
        ScaleCase{"capsule.glb", [] { return assetMesh("capsule.glb"); }, 600},
        ScaleCase{"bob-small.ply", [] { return sharedMesh("bob-small.ply"); }, 800},
        ScaleCase{"xyz-calibration-cube-20mm.stl", [] { return sharedMesh("xyz-calibration-cube-20mm.stl"); }, 800}),
    caseName);

}  // namespace
}  // namespace freecut
