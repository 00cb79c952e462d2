#pragma once
// Exported files as third-party tools see them (shared by the gltf and demo
// suites): the Khronos glTF validator must report 0 errors and 0 warnings,
// and glTF-Transform with the draco3d decoder must decode every primitive
// with the counts our reader finds. The npm packages are installed into the
// build folder (tests/CMakeLists.txt, which also defines FREECUT_NODE_EXE and
// FREECUT_VALIDATOR_DIR for the suites that include this); without them the
// tests skip, except under CI=true, where they fail.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "freecut/gltf/gltf.h"
#include "run_command.h"

namespace freecut::test {

/// Why the validation tools cannot run here, or empty when they can.
inline std::string missingTools() {
    const std::string node = FREECUT_NODE_EXE;
    if (node.empty() || !std::filesystem::exists(node)) return "node was not found when the build was configured";
    const std::filesystem::path modules = std::filesystem::path(FREECUT_VALIDATOR_DIR) / "node_modules";
    for (const char* package : {"gltf-validator", "@gltf-transform/core", "@gltf-transform/extensions", "draco3d"}) {
        if (!std::filesystem::exists(modules / package)) return std::string("npm package ") + package + " is not installed in " + modules.string();
    }
    return {};
}

inline bool runningInCi() {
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
inline nlohmann::json thirdPartyReport(const std::filesystem::path& file) {
    const std::string script = (std::filesystem::path(FREECUT_VALIDATOR_DIR) / "validate.mjs").string();
    const RunResult run = runCommand(FREECUT_NODE_EXE, shellQuoted(script) + " " + shellQuoted(file.string()));
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return nlohmann::json::parse(lastLine(run.out), nullptr, false);
}

/// Runs both tools on `path` and compares what they see with our reader.
inline void expectFileAcceptedByThirdPartyTools(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    const std::size_t bytes = std::filesystem::file_size(path);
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
                name.c_str(), bytes, khronos["errors"].get<int>(), khronos["warnings"].get<int>(),
                khronos["infos"].get<int>(), meshes.size());
}

}  // namespace freecut::test
