// Our exported files as third-party tools see them: the Khronos glTF
// validator must report 0 errors and 0 warnings, and glTF-Transform with the
// draco3d decoder (a second, independent reader) must decode every primitive
// with the counts our own reader finds. The tools are npm packages installed
// into the build folder (tests/CMakeLists.txt); without them the tests skip,
// except under CI=true, where they fail.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "draco_export_fixtures.h"
#include "freecut/gltf/gltf.h"
#include "run_command.h"

namespace freecut::test {
namespace {

/// Why the validation tools cannot run here, or empty when they can.
std::string missingTools() {
    const std::string node = FREECUT_NODE_EXE;
    if (node.empty() || !std::filesystem::exists(node)) return "node was not found when the build was configured";
    const std::filesystem::path modules = std::filesystem::path(FREECUT_VALIDATOR_DIR) / "node_modules";
    for (const char* package : {"gltf-validator", "@gltf-transform/core", "@gltf-transform/extensions", "draco3d"}) {
        if (!std::filesystem::exists(modules / package)) return std::string("npm package ") + package + " is not installed in " + modules.string();
    }
    return {};
}

bool runningInCi() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::string(ci) == "true";
}

#define FREECUT_REQUIRE_VALIDATOR()                                                                   \
    do {                                                                                              \
        if (const std::string missing = missingTools(); !missing.empty()) {                           \
            if (runningInCi()) FAIL() << "CI=true and the glTF validation tools are missing: " << missing; \
            GTEST_SKIP() << "glTF validation tools missing (" << missing << "); build the freecut_gltf_validator target"; \
        }                                                                                             \
    } while (false)

/// validate.mjs's JSON for `file`; a discarded value when it did not run.
nlohmann::json thirdPartyReport(const std::filesystem::path& file) {
    const std::string script = (std::filesystem::path(FREECUT_VALIDATOR_DIR) / "validate.mjs").string();
    const RunResult run = runCommand(FREECUT_NODE_EXE, shellQuoted(script) + " " + shellQuoted(file.string()));
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return nlohmann::json::parse(lastLine(run.out), nullptr, false);
}

/// Writes `nodes`, runs both tools on the file and compares with our reader.
void expectAcceptedByThirdPartyTools(const std::vector<gltf::ExportNode>& nodes, const std::string& name,
                                     const gltf::WriteOptions& options) {
    const auto path = scratchDir() / name;
    const gltf::WriteResult written = gltf::writeGlb(path.string(), nodes, options);
    ASSERT_TRUE(written.ok) << written.error;
    const nlohmann::json report = thirdPartyReport(path);
    ASSERT_FALSE(report.is_discarded()) << "validate.mjs printed no JSON";
    const nlohmann::json& khronos = report["validator"];
    EXPECT_EQ(khronos["errors"], 0) << khronos["messages"].dump(2);
    EXPECT_EQ(khronos["warnings"], 0) << khronos["messages"].dump(2);

    const gltf::ReadNodesResult ours = gltf::readGltfNodes(path.string());
    ASSERT_TRUE(ours.ok) << ours.error;
    const nlohmann::json& meshes = report["meshes"];
    ASSERT_EQ(meshes.size(), ours.nodes.size());
    for (std::size_t i = 0; i < ours.nodes.size(); ++i) {
        EXPECT_EQ(meshes[i]["node"], ours.nodes[i].name);
        std::size_t triangles = 0;
        std::size_t vertices = 0;
        for (const nlohmann::json& primitive : meshes[i]["primitives"]) {
            EXPECT_EQ(primitive["indices"].get<std::size_t>() % 3, 0u);
            triangles += primitive["indices"].get<std::size_t>() / 3;
            vertices += primitive["vertices"].get<std::size_t>();
        }
        EXPECT_EQ(triangles, ours.nodes[i].mesh.triangleCount()) << ours.nodes[i].name;
        EXPECT_EQ(vertices, ours.nodes[i].mesh.vertexCount()) << ours.nodes[i].name;
    }
    std::printf("%s: %zu bytes, validator %d errors %d warnings %d infos, %zu meshes decoded by glTF-Transform\n",
                name.c_str(), written.bytes, khronos["errors"].get<int>(), khronos["warnings"].get<int>(),
                khronos["infos"].get<int>(), meshes.size());
}

gltf::WriteOptions withDraco(bool draco) {
    gltf::WriteOptions options;
    options.draco = draco;
    return options;
}

TEST(GltfValidator, PlainPiecesAreValid) {
    FREECUT_REQUIRE_VALIDATOR();
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    ASSERT_FALSE(nodes.empty());
    expectAcceptedByThirdPartyTools(nodes, "validator-plain.glb", withDraco(false));
}

TEST(GltfValidator, DracoPiecesAreValidAndDecodeElsewhere) {
    FREECUT_REQUIRE_VALIDATOR();
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    ASSERT_FALSE(nodes.empty());
    expectAcceptedByThirdPartyTools(nodes, "validator-draco.glb", withDraco(true));
}

TEST(GltfValidator, LargeDracoPiecesAreValidAndDecodeElsewhere) {
    FREECUT_REQUIRE_VALIDATOR();
    std::size_t inputTriangles = 0;
    const std::vector<gltf::ExportNode> nodes = cutKnotNodes(inputTriangles);
    ASSERT_FALSE(nodes.empty());
    expectAcceptedByThirdPartyTools(nodes, "validator-knot-draco.glb", withDraco(true));
}

/// The runtime's export: recentred pieces (node translations) wearing the
/// input's textured material, Draco-compressed.
TEST(GltfValidator, TexturedRecentredDracoPiecesAreValid) {
    FREECUT_REQUIRE_VALIDATOR();
    const gltf::ReadResult crate = gltf::readGltfFile(assetPath("crate.glb").string());
    ASSERT_TRUE(crate.ok && crate.surfaceMaterial) << crate.error;
    const std::vector<gltf::ExportNode> nodes = cutCrateNodes(crate.mesh, /*recenter=*/true);
    ASSERT_EQ(nodes.size(), 2u);
    gltf::WriteOptions options = withDraco(true);
    options.surface = *crate.surfaceMaterial;
    expectAcceptedByThirdPartyTools(nodes, "validator-crate-textured.glb", options);
}

}  // namespace
}  // namespace freecut::test
