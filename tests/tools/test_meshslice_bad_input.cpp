// meshslice on bad input, one case per problem of issue 9: exit 1 with a
// message naming the file and the problem, or exit 3 with the reason in the
// report when a valid stroke cuts nothing; never a crash, nothing written,
// the input files untouched.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_support.h"

#ifdef FREECUT_MESHSLICE_EXE
namespace freecut::test {
namespace {

std::string fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path writeScratch(const std::string& name, const std::string& text) {
    const auto path = scratchDir() / "bad-input" / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

struct Outcome {
    RunResult run;
    bool wroteOutput = false;
    bool wroteReport = false;
};

/// Runs meshslice MESH --stroke STROKE -o OUT --report REPORT and checks that
/// both input files are byte for byte what they were.
Outcome slice(const std::filesystem::path& mesh, const std::filesystem::path& stroke, const std::string& name) {
    const auto out = scratchDir() / "bad-input" / (name + ".glb");
    const auto report = scratchDir() / "bad-input" / (name + "-report.json");
    std::filesystem::remove(out);
    std::filesystem::remove(report);
    const std::string meshBefore = fileBytes(mesh), strokeBefore = fileBytes(stroke);
    Outcome outcome;
    outcome.run = runCommand(FREECUT_MESHSLICE_EXE,
                             shellQuoted(mesh.string()) + " --stroke " + shellQuoted(stroke.string()) + " -o " +
                                 shellQuoted(out.string()) + " --report " + shellQuoted(report.string()));
    EXPECT_EQ(fileBytes(mesh), meshBefore) << "the mesh file is untouched";
    EXPECT_EQ(fileBytes(stroke), strokeBefore) << "the stroke file is untouched";
    outcome.wroteOutput = std::filesystem::exists(out);
    outcome.wroteReport = std::filesystem::exists(report);
    return outcome;
}

/// Exit 1, nothing written, stderr names `file` and contains `reason`.
void expectBadInput(const Outcome& outcome, const std::filesystem::path& file, const std::string& reason) {
    EXPECT_EQ(outcome.run.exitCode, 1) << outcome.run.err;
    EXPECT_FALSE(outcome.wroteOutput);
    EXPECT_FALSE(outcome.wroteReport);
    EXPECT_NE(outcome.run.err.find(file.string()), std::string::npos) << "names the file: " << outcome.run.err;
    EXPECT_NE(outcome.run.err.find(reason), std::string::npos) << "expected '" << reason << "' in: " << outcome.run.err;
}

struct StrokeCase {
    const char* name;
    const char* json;
    const char* reason;  ///< a fragment of the message
};

std::vector<StrokeCase> badStrokes() {
    return {
        {"one-point", R"({"curve": [[0, 0, 2]], "direction": [0, 0, -1]})", "at least 2 points"},
        {"all-points-equal", R"({"curve": [[0.1, 0.2, 2], [0.1, 0.2, 2], [0.1, 0.2, 2]], "direction": [0, 0, -1]})",
         "all points equal"},
        {"nan", R"({"curve": [[0, NaN, 2], [1, 0, 2]], "direction": [0, 0, -1]})", "invalid JSON"},
        {"infinite", R"({"curve": [[0, 0, 2], [1e999, 0, 2]], "direction": [0, 0, -1]})", "expected a finite number"},
        {"zero-viewport",
         R"({"camera": {"eye": [0, 0, 3], "up": [0, 1, 0], "viewport": [640, 0], )"
         R"("target": [0, 0, 0], "projection": "perspective", "fov_y_deg": 45}, "points": [[0, 240], [640, 240]]})",
         "viewport[1]"},
        {"eye-equals-target",
         R"({"camera": {"eye": [0, 0, 0], "up": [0, 1, 0], "viewport": [640, 480], "target": [0, 0, 0], )"
         R"("projection": "perspective", "fov_y_deg": 45}, "points": [[0, 240], [640, 240]]})",
         "invalid camera"},
        {"up-parallel-to-view",
         R"({"camera": {"eye": [0, 0, 3], "up": [0, 0, 1], "viewport": [640, 480], "target": [0, 0, 0], )"
         R"("projection": "perspective", "fov_y_deg": 45}, "points": [[0, 240], [640, 240]]})",
         "invalid camera"},
        {"zero-direction", R"({"curve": [[-1, 0, 2], [1, 0, 2]], "direction": [0, 0, 0]})", "direction"},
        {"unknown-key", R"({"curve": [[-1, 0, 2], [1, 0, 2]], "direction": [0, 0, -1], "colour": "red"})",
         "stroke.colour: unknown key"},
        {"wrong-type", R"({"curve": [[-1, 0, 2], [1, "0", 2]], "direction": [0, 0, -1]})",
         "stroke.curve[1][1]: expected a number"},
        {"broken-json", R"({"curve": [[-1, 0, 2], [1, 0, 2]], "direction": [0, 0, -1],)", "invalid JSON at byte"},
        {"empty-file", "", "invalid JSON at byte 0"},
    };
}

TEST(MeshsliceBadInput, EveryBadStrokeIsExitOneNamingTheProblem) {
    const auto crate = assetPath("crate.glb");
    for (const StrokeCase& c : badStrokes()) {
        SCOPED_TRACE(c.name);
        const auto stroke = writeScratch(std::string(c.name) + ".json", c.json);
        expectBadInput(slice(crate, stroke, c.name), stroke, c.reason);
    }
}

TEST(MeshsliceBadInput, MissingStrokeFileIsExitOne) {
    const auto absent = scratchDir() / "bad-input" / "no-such-stroke.json";
    std::filesystem::remove(absent);
    const RunResult run = runCommand(FREECUT_MESHSLICE_EXE, shellQuoted(assetPath("crate.glb").string()) +
                                                                " --stroke " + shellQuoted(absent.string()));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("no-such-stroke.json: cannot open file"), std::string::npos) << run.err;
}

const char* kAcross = R"({"curve": [[-2, 0.1, 2], [2, 0.1, 2]], "direction": [0, 0, -1], "mode": "line"})";

struct MeshCase {
    const char* file;
    std::string text;
    const char* reason;
};

// A unit tetrahedron in OBJ, and variants of it.
const std::string kTetraVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const std::string kTetraFaces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::vector<MeshCase> badMeshes() {
    return {
        {"empty.obj", "", "empty file"},
        {"truncated.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n", "line"},
        {"index-out-of-range.obj", kTetraVertices + "f 1 3 2\nf 1 2 5\nf 1 4 3\nf 2 3 4\n", "out of range"},
        {"nan-coordinate.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nv 0 0 1\n" + kTetraFaces, "line 2"},
        {"open.obj", kTetraVertices + "f 1 3 2\nf 1 2 4\nf 1 4 3\n", "not closed"},
        {"inside-out.obj", kTetraVertices + "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n", "inside out"},
        // Two tetrahedra sharing the edge 1-2 of the first: four triangles on one edge.
        {"non-manifold.obj",
         kTetraVertices + "v 0.5 -1 -1\nv 0.5 -1 0\n" + kTetraFaces + "f 1 2 6\nf 1 5 2\nf 1 6 5\nf 2 5 6\n",
         "not closed"},
    };
}

TEST(MeshsliceBadInput, EveryBadMeshIsExitOneNamingTheProblem) {
    const auto stroke = writeScratch("across.json", kAcross);
    for (const MeshCase& c : badMeshes()) {
        SCOPED_TRACE(c.file);
        const auto mesh = writeScratch(c.file, c.text);
        expectBadInput(slice(mesh, stroke, c.file), mesh, c.reason);
    }
}

TEST(MeshsliceBadInput, OpenSharedBunnyIsExitOne) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const auto stroke = writeScratch(
        "bunny-across.json", R"({"curve": [[-1, 0.1, 1], [1, 0.1, 1]], "direction": [0, 0, -1], "mode": "line"})");
    const auto bunny = sharedMesh("stanford-bunny-original.obj");
    expectBadInput(slice(bunny, stroke, "bunny-open"), bunny, "not closed");
}

/// Exit 3: valid input, nothing cut, the report gives the status and the reason, no mesh written.
void expectNothingCut(const Outcome& outcome, const std::string& name, const std::string& status) {
    EXPECT_EQ(outcome.run.exitCode, 3) << outcome.run.err;
    EXPECT_FALSE(outcome.wroteOutput);
    ASSERT_TRUE(outcome.wroteReport);
    std::ifstream in(scratchDir() / "bad-input" / (name + "-report.json"));
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(report.is_discarded());
    EXPECT_EQ(report["status"], status);
    EXPECT_FALSE(report["cuts"][0]["reason"].get<std::string>().empty());
    EXPECT_NE(outcome.run.err.find("nothing was cut"), std::string::npos) << outcome.run.err;
}

TEST(MeshsliceBadInput, StrokeMissingTheMeshIsExitThree) {
    const auto stroke =
        writeScratch("misses.json", R"({"curve": [[-2, 1, 2], [2, 1, 2]], "direction": [0, 0, -1], "mode": "line"})");
    expectNothingCut(slice(assetPath("crate.glb"), stroke, "misses"), "misses", "misses_mesh");
}

TEST(MeshsliceBadInput, StrokeEndingInsideTheSilhouetteIsExitThree) {
    const auto stroke = writeScratch(
        "ends-inside.json", R"({"curve": [[-2, 0.1, 2], [0.1, 0.1, 2]], "direction": [0, 0, -1], "mode": "line"})");
    expectNothingCut(slice(assetPath("crate.glb"), stroke, "ends-inside"), "ends-inside", "ends_inside_mesh");
}

TEST(MeshsliceBadInput, SelfIntersectingStrokeOverTheMeshIsExitThree) {
    // A loop drawn over the crate's top: the surface would cross itself inside it.
    std::string curve = "[[-2, 0.3, 2]";
    for (int i = 0; i <= 32; ++i) {
        const double t = 3.14159265358979 * (-1.0 + 2.0 * i / 32.0);
        curve +=
            ", [" + std::to_string(0.12 * t - 0.3 * std::sin(t)) + ", " + std::to_string(-0.3 * std::cos(t)) + ", 2]";
    }
    curve += ", [2, 0.3, 2]]";
    const auto stroke = writeScratch("loop.json", R"({"curve": )" + curve + R"(, "direction": [0, 0, -1]})");
    expectNothingCut(slice(assetPath("crate.glb"), stroke, "loop"), "loop", "self_intersecting_stroke");
}

}  // namespace
}  // namespace freecut::test
#endif
