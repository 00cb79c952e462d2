// KHR_draco_mesh_compression reading: files made here with Draco's own
// encoder (the C++ API), decoded by tinygltf inside the reader, plus the
// malformed Draco files that the reader's preflight must turn into errors.

#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "draco_test_file.h"
#include "gltf_test_meshes.h"
#include "test_support.h"

namespace freecut::test {
namespace {

using nlohmann::json;

json& dracoExtension(GltfBuilder& file) {
    return file.json["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
}

void expectDecodedBox(const gltf::ReadResult& read, const Mesh& original) {
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), original.triangleCount());
    ASSERT_TRUE(read.mesh.hasNormals() && read.mesh.hasUVs());
    const MeshReport report = analyzeMesh(read.mesh);
    EXPECT_TRUE(isValidSolid(report)) << "quantisation keeps coincident positions coincident";
    const glm::dvec3 size = 2.0 * glm::dvec3(0.1, 0.35, 1.7);
    const double quantum = 2.0 * 1.7 / ((1 << kPositionBits) - 1);  // largest extent over the grid
    EXPECT_NEAR(report.volume, size.x * size.y * size.z, 3.0 * quantum * (size.x * size.y + size.y * size.z + size.x * size.z));
    EXPECT_NEAR(report.bbox.min.x, 1.0 - 0.1, quantum) << "node translation applied after decoding";
    for (const glm::vec3& n : read.mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-2f);
}

TEST(GltfDraco, DecodesAGlbMadeWithTheDracoEncoder) {
    const Mesh box = attributedBox();
    const gltf::ReadResult read = gltf::readGltfMemory(dracoFile(encodeWithDraco(box), box).glb(), "draco.glb");
    expectDecodedBox(read, box);
}

TEST(GltfDraco, DecodesAGltfWithAnExternalDracoBuffer) {
    const Mesh box = attributedBox();
    const GltfBuilder file = dracoFile(encodeWithDraco(box), box);
    const auto dir = scratchDir() / "draco-external";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "box.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(file.bin.data()), static_cast<std::streamsize>(file.bin.size()));
    std::ofstream(dir / "box.gltf") << file.gltfText("box.bin");
    expectDecodedBox(gltf::readGltfFile((dir / "box.gltf").string()), box);
}

void expectDracoFailure(GltfBuilder file, const std::string& reason) {
    const gltf::ReadResult read = gltf::readGltfMemory(file.glb(), "bad-draco.glb");
    EXPECT_FALSE(read.ok);
    EXPECT_NE(read.error.find("bad-draco.glb: "), std::string::npos) << read.error;
    EXPECT_NE(read.error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << read.error;
}

TEST(GltfDraco, CorruptStreamIsAnError) {
    const Mesh box = attributedBox();
    DracoStream stream = encodeWithDraco(box);
    std::fill(stream.bytes.begin() + 8, stream.bytes.end(), '\x7f');
    expectDracoFailure(dracoFile(stream, box), "Draco decoding failed");
}

TEST(GltfDraco, ExtensionNamingMissingDataIsAnError) {
    const Mesh box = attributedBox();
    const DracoStream stream = encodeWithDraco(box);

    GltfBuilder unknownAttribute = dracoFile(stream, box);
    dracoExtension(unknownAttribute)["attributes"]["NORMAL"] = 99;
    expectDracoFailure(unknownAttribute, "Draco attribute NORMAL is not in the stream");

    GltfBuilder missingView = dracoFile(stream, box);
    dracoExtension(missingView)["bufferView"] = 42;
    expectDracoFailure(missingView, "'bufferView' is missing or out of range");

    GltfBuilder strayAttribute = dracoFile(stream, box);
    dracoExtension(strayAttribute)["attributes"]["COLOR_0"] = stream.uvId;
    expectDracoFailure(strayAttribute, "COLOR_0 is not an attribute of the primitive");

    GltfBuilder badAccessor = dracoFile(stream, box);
    badAccessor.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 77;
    expectDracoFailure(badAccessor, "out of range");

    GltfBuilder shortNormals = dracoFile(stream, box);
    shortNormals.json["accessors"][1]["componentType"] = kUnsignedShort;  // NORMAL as shorts: stride mismatch
    expectDracoFailure(shortNormals, "does not match its accessor's component type");
}

}  // namespace
}  // namespace freecut::test
