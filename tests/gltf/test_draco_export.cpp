// KHR_draco_mesh_compression export: real cut pieces written with Draco, read
// back by our reader (tinygltf + Draco decoder), one mesh per node. Pieces
// must stay closed after quantization (one grid per node), keep their
// triangle counts, and move by at most half a quantization step.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "draco_export_fixtures.h"
#include "freecut/gltf/gltf.h"

namespace freecut::test {
namespace {

constexpr int kDefaultPositionBits = 14;
/// Draco and our reader compute in float: allow a few float ulps of a unit-size coordinate on top.
constexpr double kFloatSlack = 1e-6;
/// The size goal for meshes over 10k triangles at the default settings.
constexpr double kMinCompressionRatio = 5.0;
constexpr std::size_t kLargeMeshTriangles = 10000;

gltf::WriteOptions dracoOptions() {
    gltf::WriteOptions options;
    options.draco = true;
    return options;
}

/// The quantization step of a node's grid: its largest extent over 2^bits - 1 steps.
double quantizationStep(const Mesh& mesh, int bits) {
    const glm::dvec3 size = boundingBox(mesh).size();
    return std::max({size.x, size.y, size.z}) / ((1 << bits) - 1);
}

/// Largest per-axis distance from a decoded vertex to the nearest original vertex.
double worstVertexOffset(const Mesh& original, const Mesh& decoded) {
    double worst = 0.0;
    for (const glm::dvec3& p : decoded.positions) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const glm::dvec3& q : original.positions) {
            const glm::dvec3 d = glm::abs(p - q);
            nearest = std::min(nearest, std::max({d.x, d.y, d.z}));
        }
        worst = std::max(worst, nearest);
    }
    return worst;
}

gltf::ReadNodesResult writeAndReadNodes(const std::vector<gltf::ExportNode>& nodes, const std::string& file,
                                        const gltf::WriteOptions& options) {
    const auto path = (scratchDir() / file).string();
    const gltf::WriteResult written = gltf::writeGlb(path, nodes, options);
    EXPECT_TRUE(written.ok) << written.error;
    return gltf::readGltfNodes(path);
}

TEST(DracoExport, CutPiecesStayClosedAfterDecoding) {
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    ASSERT_EQ(nodes.size(), 2u) << "the stroke cuts the sphere in two";
    const gltf::ReadNodesResult back = writeAndReadNodes(nodes, "draco-icosphere.glb", dracoOptions());
    ASSERT_TRUE(back.ok) << back.error;
    ASSERT_EQ(back.nodes.size(), nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        SCOPED_TRACE(nodes[i].name);
        const Mesh& original = nodes[i].mesh;
        const Mesh& decoded = back.nodes[i].mesh;
        EXPECT_EQ(back.nodes[i].name, nodes[i].name);
        EXPECT_EQ(decoded.triangleCount(), original.triangleCount());
        const MeshReport report = analyzeMesh(decoded);
        EXPECT_TRUE(report.closed) << report.boundaryEdges << " open edges: rim and surface must share the grid";
        EXPECT_TRUE(isValidSolid(report));
        const double step = quantizationStep(original, kDefaultPositionBits);
        EXPECT_LE(worstVertexOffset(original, decoded), 0.5 * step + kFloatSlack);
        // Each vertex moves at most half a step per axis: the volume changes by
        // at most the surface area times that displacement's length.
        const double volumeError = surfaceArea(original) * 0.5 * step * std::sqrt(3.0);
        EXPECT_NEAR(report.volume, signedVolume(original), volumeError);
    }
}

TEST(DracoExport, PlainAndDracoFilesHoldTheSamePieces) {
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    ASSERT_FALSE(nodes.empty());
    const gltf::ReadNodesResult plain = writeAndReadNodes(nodes, "plain-icosphere.glb", {});
    const gltf::ReadNodesResult draco = writeAndReadNodes(nodes, "draco-icosphere-2.glb", dracoOptions());
    ASSERT_TRUE(plain.ok && draco.ok) << plain.error << draco.error;
    ASSERT_EQ(plain.nodes.size(), draco.nodes.size());
    for (std::size_t i = 0; i < plain.nodes.size(); ++i) {
        EXPECT_EQ(plain.nodes[i].mesh.triangleCount(), draco.nodes[i].mesh.triangleCount());
        EXPECT_EQ(plain.nodes[i].mesh.materials, draco.nodes[i].mesh.materials) << "cap triangles keep their slot";
        EXPECT_EQ(plain.nodes[i].mesh.hasNormals(), draco.nodes[i].mesh.hasNormals());
    }
}

TEST(DracoExport, ReadGltfNodesAgreesWithTheMergedReader) {
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    const gltf::EncodeResult encoded = gltf::encodeGlb(nodes, dracoOptions());
    ASSERT_TRUE(encoded.ok) << encoded.error;
    const gltf::ReadResult merged = gltf::readGltfMemory(encoded.bytes, "merged.glb");
    const gltf::ReadNodesResult split = gltf::readGltfNodesMemory(encoded.bytes, "split.glb");
    ASSERT_TRUE(merged.ok && split.ok);
    std::size_t triangles = 0;
    for (const gltf::NodeMesh& node : split.nodes) triangles += node.mesh.triangleCount();
    EXPECT_EQ(triangles, merged.mesh.triangleCount());
}

class DracoLargeMesh : public testing::TestWithParam<const char*> {};

/// Cut for export (snapping at the grid's resolution): every triangle of
/// every piece survives quantization, and the file is much smaller.
TEST_P(DracoLargeMesh, IsAtLeastFiveTimesSmallerAndKeepsEveryTriangle) {
    std::size_t inputTriangles = 0;
    const std::vector<gltf::ExportNode> nodes =
        cutAssetNodes(GetParam(), inputTriangles, {.snapForPositionBits = kDefaultPositionBits});
    ASSERT_GE(nodes.size(), 2u) << "the stroke cuts " << GetParam();
    ASSERT_GT(inputTriangles, kLargeMeshTriangles);
    for (const gltf::ExportNode& node : nodes) EXPECT_TRUE(isValidSolid(analyzeMesh(node.mesh))) << node.name;
    const gltf::EncodeResult plain = gltf::encodeGlb(nodes, {});
    const gltf::EncodeResult draco = gltf::encodeGlb(nodes, dracoOptions());
    ASSERT_TRUE(plain.ok && draco.ok) << plain.error << draco.error;
    const double ratio = static_cast<double>(plain.bytes.size()) / static_cast<double>(draco.bytes.size());
    std::printf("%s (%zu triangles) cut into %zu pieces: plain %zu bytes, Draco %zu bytes, ratio %.2f\n",
                GetParam(), inputTriangles, nodes.size(), plain.bytes.size(), draco.bytes.size(), ratio);
    EXPECT_GE(ratio, kMinCompressionRatio);
    EXPECT_EQ(draco.collapsedTriangles, 0u);
    const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(draco.bytes, GetParam());
    ASSERT_TRUE(back.ok) << back.error;
    ASSERT_EQ(back.nodes.size(), nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const MeshReport report = analyzeMesh(back.nodes[i].mesh);
        EXPECT_TRUE(report.closed) << nodes[i].name << ": " << report.boundaryEdges << " open, "
                                   << report.nonManifoldEdges << " non-manifold edges";
        EXPECT_EQ(report.triangles, nodes[i].mesh.triangleCount()) << nodes[i].name;
    }
}

/// Cut with the cutter's default snapping, slivers thinner than a grid cell
/// collapse; the writer drops them (and says how many) so pieces stay closed.
TEST_P(DracoLargeMesh, DropsAndCountsCollapsedSliversWhenNotCutForExport) {
    std::size_t inputTriangles = 0;
    const std::vector<gltf::ExportNode> nodes = cutAssetNodes(GetParam(), inputTriangles);
    ASSERT_GE(nodes.size(), 2u) << "the stroke cuts " << GetParam();
    const gltf::EncodeResult draco = gltf::encodeGlb(nodes, dracoOptions());
    ASSERT_TRUE(draco.ok) << draco.error;
    const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(draco.bytes, GetParam());
    ASSERT_TRUE(back.ok) << back.error;
    ASSERT_EQ(back.nodes.size(), nodes.size());
    std::size_t lost = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const MeshReport report = analyzeMesh(back.nodes[i].mesh);
        EXPECT_TRUE(report.closed) << nodes[i].name;
        ASSERT_LE(report.triangles, nodes[i].mesh.triangleCount());
        lost += nodes[i].mesh.triangleCount() - report.triangles;
    }
    EXPECT_EQ(lost, draco.collapsedTriangles);
}

INSTANTIATE_TEST_SUITE_P(Assets, DracoLargeMesh, testing::Values("knot.glb", "sphere-hi.glb"),
                         [](const testing::TestParamInfo<const char*>& asset) {
                             std::string name = asset.param;
                             std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                             return name;
                         });

TEST(DracoExport, FinerQuantizationIsCloserAndLarger) {
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    gltf::WriteOptions fine = dracoOptions();
    fine.positionBits = 20;
    const gltf::EncodeResult coarse = gltf::encodeGlb(nodes, dracoOptions());
    const gltf::EncodeResult precise = gltf::encodeGlb(nodes, fine);
    ASSERT_TRUE(coarse.ok && precise.ok);
    EXPECT_GT(precise.bytes.size(), coarse.bytes.size());
    const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(precise.bytes, "fine.glb");
    ASSERT_TRUE(back.ok) << back.error;
    const double step = quantizationStep(nodes[0].mesh, fine.positionBits);
    EXPECT_LE(worstVertexOffset(nodes[0].mesh, back.nodes[0].mesh), 0.5 * step + kFloatSlack);
}

TEST(DracoExport, BadSettingsAreErrorsNotCrashes) {
    const std::vector<gltf::ExportNode> nodes = cutIcosphereNodes();
    gltf::WriteOptions zeroBits = dracoOptions();
    zeroBits.positionBits = 0;
    const gltf::EncodeResult noBits = gltf::encodeGlb(nodes, zeroBits);
    EXPECT_FALSE(noBits.ok);
    EXPECT_NE(noBits.error.find("position bits"), std::string::npos) << noBits.error;
    gltf::WriteOptions badLevel = dracoOptions();
    badLevel.compressionLevel = 11;
    const gltf::EncodeResult tooHigh = gltf::encodeGlb(nodes, badLevel);
    EXPECT_FALSE(tooHigh.ok);
    EXPECT_NE(tooHigh.error.find("compression level"), std::string::npos) << tooHigh.error;
}

}  // namespace
}  // namespace freecut::test
