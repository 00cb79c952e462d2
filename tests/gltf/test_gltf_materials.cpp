// The input's materials survive a cut and an export: the reader returns the
// surface (and interior) material with its encoded texture, and pieces written
// with it carry the same look, Draco or not.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/gltf/gltf.h"
#include "freecut/io/mesh_io.h"
#include "draco_export_fixtures.h"
#include "test_support.h"

namespace freecut::test {
namespace {

bool hasWarningContaining(const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

gltf::ReadResult readCrate() { return gltf::readGltfFile(assetPath("crate.glb").string()); }

TEST(GltfMaterials, ReaderReturnsTheSurfaceMaterialWithItsTexture) {
    const gltf::ReadResult crate = readCrate();
    ASSERT_TRUE(crate.ok) << crate.error;
    ASSERT_TRUE(crate.surfaceMaterial.has_value());
    EXPECT_EQ(crate.surfaceMaterial->name, "crate");
    EXPECT_EQ(crate.surfaceMaterial->textureMimeType, "image/png");
    ASSERT_GT(crate.surfaceMaterial->textureImage.size(), 8u);
    EXPECT_EQ(crate.surfaceMaterial->textureImage[1], 'P');
    EXPECT_FALSE(crate.interiorMaterial.has_value()) << "an uncut asset has no interior triangles";
    const io::LoadResult loaded = io::readMeshFile(assetPath("crate.glb").string());
    ASSERT_TRUE(loaded.ok) << loaded.error;
    ASSERT_TRUE(loaded.surfaceMaterial.has_value()) << "readMeshFile passes glTF materials on";
    EXPECT_EQ(loaded.surfaceMaterial->textureImage, crate.surfaceMaterial->textureImage);
}

TEST(GltfMaterials, CutPiecesExportedWithTheInputMaterialKeepItsLook) {
    const gltf::ReadResult crate = readCrate();
    ASSERT_TRUE(crate.ok && crate.surfaceMaterial) << crate.error;
    const std::vector<gltf::ExportNode> nodes = cutCrateNodes(crate.mesh);
    ASSERT_EQ(nodes.size(), 2u);
    for (const bool draco : {false, true}) {
        SCOPED_TRACE(draco ? "Draco" : "plain");
        gltf::WriteOptions options;
        options.draco = draco;
        options.surface = *crate.surfaceMaterial;
        const gltf::EncodeResult encoded = gltf::encodeGlb(nodes, options);
        ASSERT_TRUE(encoded.ok) << encoded.error;
        const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(encoded.bytes, "crate-pieces.glb");
        ASSERT_TRUE(back.ok) << back.error;
        ASSERT_TRUE(back.surfaceMaterial && back.interiorMaterial);
        EXPECT_EQ(back.surfaceMaterial->name, "crate");
        EXPECT_EQ(back.surfaceMaterial->textureImage, crate.surfaceMaterial->textureImage) << "embedded as it was";
        EXPECT_EQ(back.surfaceMaterial->baseColor, crate.surfaceMaterial->baseColor);
        EXPECT_EQ(back.interiorMaterial->name, options.interior.name);
        EXPECT_TRUE(back.interiorMaterial->textureImage.empty());
        for (const gltf::NodeMesh& node : back.nodes) EXPECT_TRUE(node.mesh.hasUVs()) << "the texture needs its UVs";
    }
}

TEST(GltfMaterials, JpegTexturesKeepTheirType) {
    const std::vector<gltf::ExportNode> nodes = cutCrateNodes(readCrate().mesh);
    ASSERT_FALSE(nodes.empty());
    gltf::WriteOptions options;
    // A JPEG is recognised by its signature; the reader does not decode pixels.
    options.surface.textureImage = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0x00};
    options.surface.textureMimeType = "image/jpeg";
    const gltf::EncodeResult encoded = gltf::encodeGlb(nodes, options);
    ASSERT_TRUE(encoded.ok) << encoded.error;
    const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(encoded.bytes, "jpeg.glb");
    ASSERT_TRUE(back.ok && back.surfaceMaterial) << back.error;
    EXPECT_EQ(back.surfaceMaterial->textureMimeType, "image/jpeg");
    EXPECT_EQ(back.surfaceMaterial->textureImage, options.surface.textureImage);
}

TEST(GltfMaterials, AnUnknownImageFormatIsDroppedWithAWarning) {
    const std::vector<gltf::ExportNode> nodes = cutCrateNodes(readCrate().mesh);
    ASSERT_FALSE(nodes.empty());
    gltf::WriteOptions options;
    options.surface.name = "odd";
    options.surface.textureImage = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0};
    const gltf::EncodeResult encoded = gltf::encodeGlb(nodes, options);
    ASSERT_TRUE(encoded.ok) << encoded.error;
    const gltf::ReadNodesResult back = gltf::readGltfNodesMemory(encoded.bytes, "gif.glb");
    ASSERT_TRUE(back.ok && back.surfaceMaterial) << back.error;
    EXPECT_EQ(back.surfaceMaterial->name, "odd");
    EXPECT_TRUE(back.surfaceMaterial->textureImage.empty());
    EXPECT_TRUE(hasWarningContaining(back.warnings, "not PNG or JPEG")) << "the reader says why";
}

}  // namespace
}  // namespace freecut::test
