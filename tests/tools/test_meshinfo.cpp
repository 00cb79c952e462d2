// Runs the built meshinfo executable: its JSON line against the README table
// of every shared mesh, and its exit codes.

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../io/io_test_util.h"
#include "../io/shared_mesh_expectations.h"
#include "run_command.h"
#include "test_support.h"

namespace freecut::test {
namespace {

RunResult runMeshinfo(const std::string& arguments) { return runCommand(FREECUT_MESHINFO_EXE, arguments); }

class MeshinfoJson : public ::testing::TestWithParam<SharedMeshExpectation> {};

TEST_P(MeshinfoJson, LastLineMatchesReadme) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const SharedMeshExpectation& expected = GetParam();
    const std::string path = sharedMesh(std::string(expected.file)).string();
    const RunResult run = runMeshinfo(shellQuoted(path) + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;

    const nlohmann::json info = nlohmann::json::parse(lastLine(run.out), nullptr, false);
    ASSERT_TRUE(info.is_object()) << "last line is not JSON: " << lastLine(run.out);
    for (const char* key : {"vertices", "triangles", "closed", "manifold", "oriented", "volume", "area", "genus",
                            "components", "degenerate", "bbox", "boundary_edges", "non_manifold_edges",
                            "unreferenced_vertices", "stored_vertices", "file"}) {
        EXPECT_TRUE(info.contains(key)) << key;
    }
    EXPECT_EQ(info.value("file", ""), path);
    EXPECT_EQ(info.value("triangles", 0u), expected.triangles);
    EXPECT_EQ(info.value("vertices", 0u), expected.weldedVertices);
    if (expected.storedVertices != kUnknown) {
        EXPECT_EQ(info.value("stored_vertices", -2L), expected.storedVertices);
    }
    EXPECT_EQ(info.value("closed", !expected.closed), expected.closed);
    EXPECT_EQ(info.value("boundary_edges", 999999u), expected.boundaryEdges);
    EXPECT_EQ(info.value("non_manifold_edges", 999999u), expected.nonManifoldEdges);
    EXPECT_EQ(info.value("unreferenced_vertices", 999999u), expected.unreferencedVertices);
    if (expected.closed) {
        EXPECT_TRUE(info.value("manifold", false));
        EXPECT_TRUE(info.value("oriented", false));
        EXPECT_EQ(info.value("components", 0u), 1u);
        EXPECT_EQ(info.value("degenerate", 1u), 0u);
        EXPECT_GT(info.value("volume", 0.0), 0.0);
    }
    if (expected.genus != kUnknown) {
        EXPECT_EQ(info.value("genus", -99L), expected.genus);
    }
    EXPECT_GT(info.value("area", 0.0), 0.0);
    const nlohmann::json& bbox = info["bbox"];
    ASSERT_TRUE(bbox.contains("min") && bbox.contains("max"));
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LT(bbox["min"][axis].get<double>(), bbox["max"][axis].get<double>());
    }
}

std::string testNameOf(const ::testing::TestParamInfo<SharedMeshExpectation>& info) {
    return testNameFromFile(info.param.file);
}

INSTANTIATE_TEST_SUITE_P(ReadmeTable, MeshinfoJson, ::testing::ValuesIn(kSharedMeshes), testNameOf);

TEST(Meshinfo, HumanSummaryWithoutJson) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const RunResult run = runMeshinfo(shellQuoted(sharedMesh("bob-small.ply").string()));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("triangles        500"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find('{'), std::string::npos) << "no JSON without --json";
}

TEST(Meshinfo, UnreadableInputExitsOneWithTheReason) {
    const std::string missing = (scratchDir() / "no-such-mesh.obj").string();
    const RunResult absent = runMeshinfo(shellQuoted(missing) + " --json");
    EXPECT_EQ(absent.exitCode, 1);
    EXPECT_NE(absent.err.find(missing), std::string::npos) << absent.err;

    const std::string bad = testDataPath("malformed/obj-index-out-of-range.obj").string();
    const RunResult malformed = runMeshinfo(shellQuoted(bad));
    EXPECT_EQ(malformed.exitCode, 1);
    EXPECT_NE(malformed.err.find("line 5: vertex index 9 out of range"), std::string::npos) << malformed.err;
    EXPECT_TRUE(malformed.out.empty()) << malformed.out;
}

TEST(Meshinfo, UsageErrorsExitTwo) {
    EXPECT_EQ(runMeshinfo("").exitCode, 2);
    EXPECT_EQ(runMeshinfo("--frobnicate a.obj").exitCode, 2);
    EXPECT_EQ(runMeshinfo("a.obj b.obj").exitCode, 2);
    const RunResult help = runMeshinfo("--help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: meshinfo"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace freecut::test
