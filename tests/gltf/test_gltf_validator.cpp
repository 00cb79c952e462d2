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
#include "gltf_validation.h"
#include "run_command.h"

namespace freecut::test {
namespace {

/// Writes `nodes`, runs both tools on the file and compares with our reader.
void expectAcceptedByThirdPartyTools(const std::vector<gltf::ExportNode>& nodes, const std::string& name,
                                     const gltf::WriteOptions& options) {
    const auto path = scratchDir() / name;
    const gltf::WriteResult written = gltf::writeGlb(path.string(), nodes, options);
    ASSERT_TRUE(written.ok) << written.error;
    expectFileAcceptedByThirdPartyTools(path);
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
