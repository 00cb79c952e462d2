// The reader on hand-made files: every accessor layout, primitive mode and
// scene-graph rule it promises, and a clear error for each malformed input.

#include <cmath>
#include <fstream>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "gltf_builder.h"
#include "test_support.h"

namespace freecut::test {
namespace {

using nlohmann::json;

// A right tetrahedron with counter-clockwise (outward) faces; volume 1/6.
const std::vector<float> kTetraPositions{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<std::uint32_t> kTetraIndices{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
constexpr double kTetraVolume = 1.0 / 6.0;

GltfBuilder tetrahedronFile(const json& node = json::object()) {
    GltfBuilder builder;
    const int positions = builder.addFloats(kTetraPositions, "VEC3", 3);
    const int indices = builder.addIndices(kTetraIndices);
    json withMesh = node;
    withMesh["mesh"] = builder.addMesh({{"POSITION", positions}}, indices);
    builder.addScene({builder.addNode(withMesh)});
    return builder;
}

gltf::ReadResult readGlb(const GltfBuilder& builder, const std::string& name = "test.glb") {
    return gltf::readGltfMemory(builder.glb(), name);
}

void expectFailure(const gltf::ReadResult& result, const std::string& name, const std::string& reason) {
    EXPECT_FALSE(result.ok);
    EXPECT_TRUE(result.mesh.empty()) << "a failed read returns no partial mesh";
    EXPECT_EQ(result.error.rfind(name + ": ", 0), 0u) << "error must start with the file name: " << result.error;
    EXPECT_NE(result.error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << result.error;
}

glm::dvec3 triangleNormal(const Mesh& mesh, std::size_t t) {
    const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]];
    return glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - a, mesh.positions[mesh.indices[3 * t + 2]] - a);
}

// ---------------------------------------------------------------- primitives

TEST(GltfReader, ReadsIndexedTriangles) {
    const gltf::ReadResult read = readGlb(tetrahedronFile());
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.indices, kTetraIndices);
    const MeshReport report = analyzeMesh(read.mesh);
    EXPECT_TRUE(isValidSolid(report));
    EXPECT_NEAR(report.volume, kTetraVolume, 1e-15);
    EXPECT_TRUE(read.warnings.empty());
}

TEST(GltfReader, TrianglesWithoutIndicesUseVertexOrder) {
    GltfBuilder file;
    const int p = file.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 2, 1, 0}, "VEC3", 3);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", p}})}})});
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

class GltfIndexTypes : public testing::TestWithParam<int> {};

TEST_P(GltfIndexTypes, EveryUnsignedIndexTypeReadsTheSame) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    int indices = -1;
    if (GetParam() == kUnsignedByte) {
        const std::vector<std::uint8_t> narrow(kTetraIndices.begin(), kTetraIndices.end());
        indices = file.addAccessor(file.addView(narrow, kElementArrayBuffer), kUnsignedByte, "SCALAR", narrow.size());
    } else {
        const std::vector<std::uint16_t> narrow(kTetraIndices.begin(), kTetraIndices.end());
        indices = file.addAccessor(file.addView(narrow, kElementArrayBuffer), kUnsignedShort, "SCALAR", narrow.size());
    }
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", positions}}, indices)}})});
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.indices, kTetraIndices);
}

INSTANTIATE_TEST_SUITE_P(NarrowIndices, GltfIndexTypes, testing::Values(kUnsignedByte, kUnsignedShort));

/// A unit quad in z = 0 as four vertices, for strips and fans.
GltfBuilder quadFile(int mode, const std::vector<std::uint32_t>& order) {
    GltfBuilder file;
    const int positions = file.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", 3);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", positions}}, file.addIndices(order), mode)}})});
    return file;
}

TEST(GltfReader, StripsAndFansBecomeCounterClockwiseTriangles) {
    struct Case {
        int mode;
        std::vector<std::uint32_t> order;
        std::size_t triangles;
    };
    const std::vector<Case> cases{
        {kModeStrip, {0, 1, 2, 3}, 2},
        {kModeFan, {0, 1, 3, 2}, 2},
        {kModeStrip, {0, 1, 2, 2, 3}, 1},  // repeated index: the stitching degenerates are dropped
    };
    for (const Case& c : cases) {
        const gltf::ReadResult read = readGlb(quadFile(c.mode, c.order));
        ASSERT_TRUE(read.ok) << read.error;
        ASSERT_EQ(read.mesh.triangleCount(), c.triangles) << "mode " << c.mode;
        for (std::size_t t = 0; t < read.mesh.triangleCount(); ++t) {
            EXPECT_GT(triangleNormal(read.mesh, t).z, 0.0) << "mode " << c.mode << " triangle " << t;
        }
    }
}

TEST(GltfReader, PointAndLinePrimitivesAreIgnoredWithAWarning) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    json mesh{{"primitives",
               {{{"attributes", {{"POSITION", positions}}}, {"mode", kModePoints}},
                {{"attributes", {{"POSITION", positions}}}, {"mode", kModeLines}},
                {{"attributes", {{"POSITION", positions}}}, {"indices", file.addIndices(kTetraIndices)}}}}};
    file.json["meshes"].push_back(mesh);
    file.addScene({file.addNode({{"mesh", 0}})});
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 4u);
    ASSERT_FALSE(read.warnings.empty());
    EXPECT_NE(read.warnings.back().find("2 point or line"), std::string::npos) << read.warnings.back();
}

// ---------------------------------------------------------------- attributes

TEST(GltfReader, NormalizedAndQuantizedAttributesFollowTheSpec) {
    GltfBuilder file;
    // POSITION as plain SHORT (KHR_mesh_quantization style), 8-byte stride for 4-byte alignment.
    const std::vector<std::int16_t> positions{0, 0, 0, 0, 300, 0, 0, 0, 0, 300, 0, 0};
    const int pos = file.addAccessor(file.addView(positions, kArrayBuffer, 8), kShort, "VEC3", 3);
    // NORMAL as normalized BYTE: 127 -> 1, -128 clamps to -1.
    const std::vector<std::int8_t> normals{0, 0, 127, 0, 0, 0, -128, 0, 0, 127, 0, 0};
    const int nrm = file.addAccessor(file.addView(normals, kArrayBuffer, 4), kByte, "VEC3", 3, true);
    // TEXCOORD_0 as normalized UNSIGNED_BYTE, COLOR_0 as normalized UNSIGNED_SHORT RGB.
    const std::vector<std::uint8_t> uvs{0, 255, 0, 0, 51, 0, 0, 0, 255, 255, 0, 0};
    const int uv = file.addAccessor(file.addView(uvs, kArrayBuffer, 4), kUnsignedByte, "VEC2", 3, true);
    const std::vector<std::uint16_t> colors{65535, 0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0};
    const int col = file.addAccessor(file.addView(colors, kArrayBuffer, 8), kUnsignedShort, "VEC3", 3, true);
    file.addScene({file.addNode(
        {{"mesh", file.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"COLOR_0", col}})}})});

    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    const Mesh& mesh = read.mesh;
    EXPECT_EQ(mesh.positions[1], glm::dvec3(300, 0, 0));
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, -1));
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0, 1));
    EXPECT_FLOAT_EQ(mesh.uvs[1].x, 0.2f);
    EXPECT_EQ(mesh.colors[0], glm::vec4(1, 0, 0, 1)) << "RGB colours get alpha 1";
    EXPECT_EQ(mesh.colors[1], glm::vec4(0, 1, 0, 1));
}

TEST(GltfReader, InterleavedAttributesHonourByteStride) {
    GltfBuilder file;
    // position xyz, normal xyz per vertex: one view, stride 24, normals at offset 12.
    std::vector<float> interleaved;
    for (std::size_t v = 0; v < 4; ++v) {
        interleaved.insert(interleaved.end(), kTetraPositions.begin() + static_cast<long>(3 * v),
                           kTetraPositions.begin() + static_cast<long>(3 * v + 3));
        interleaved.insert(interleaved.end(), {0.0f, 0.0f, 1.0f});
    }
    const int view = file.addView(interleaved, kArrayBuffer, 24);
    const int pos = file.addAccessor(view, kFloat, "VEC3", 4);
    file.json["accessors"][static_cast<std::size_t>(pos)]["min"] = {0, 0, 0};
    file.json["accessors"][static_cast<std::size_t>(pos)]["max"] = {1, 1, 1};
    const int nrm = file.addAccessor(view, kFloat, "VEC3", 4, false, 12);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", pos}, {"NORMAL", nrm}}, file.addIndices(kTetraIndices))}})});
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.positions[3], glm::dvec3(0, 0, 1));
    for (const glm::vec3& n : read.mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(GltfReader, SparseAccessorsSubstituteValues) {
    GltfBuilder file;
    const int pos = file.addFloats(kTetraPositions, "VEC3", 3);
    // Move vertex 3 from (0,0,1) to (0,0,2) through a sparse substitution.
    const int sparseIndices = file.addView(std::vector<std::uint16_t>{3, 0});  // padded to 4 bytes
    const int sparseValues = file.addView(std::vector<float>{0, 0, 2});
    file.json["accessors"][static_cast<std::size_t>(pos)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", sparseIndices}, {"componentType", kUnsignedShort}}},
        {"values", {{"bufferView", sparseValues}}}};
    // COLOR_0 with no bufferView at all: zeros, except the sparse element.
    const int col = file.addAccessor(-1, kFloat, "VEC4", 4);
    file.json["accessors"][static_cast<std::size_t>(col)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", file.addView(std::vector<std::uint32_t>{2})}, {"componentType", kUnsignedInt}}},
        {"values", {{"bufferView", file.addView(std::vector<float>{1, 1, 1, 1})}}}};
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", pos}, {"COLOR_0", col}}, file.addIndices(kTetraIndices))}})});

    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.positions[3], glm::dvec3(0, 0, 2));
    EXPECT_NEAR(analyzeMesh(read.mesh).volume, 2 * kTetraVolume, 1e-15);
    EXPECT_EQ(read.mesh.colors[0], glm::vec4(0.0f));
    EXPECT_EQ(read.mesh.colors[2], glm::vec4(1.0f));
}

TEST(GltfReader, MaterialNamedInteriorMapsToTheInteriorSlot) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    const int indices = file.addIndices(kTetraIndices);
    file.json["materials"] = {{{"name", "skin"}}, {{"name", "interior"}}};
    file.json["meshes"].push_back({{"primitives",
                                    {{{"attributes", {{"POSITION", positions}}}, {"indices", indices}, {"material", 0}},
                                     {{"attributes", {{"POSITION", positions}}}, {"indices", indices}, {"material", 1}}}}});
    file.addScene({file.addNode({{"mesh", 0}})});
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    ASSERT_EQ(read.mesh.materials.size(), 8u);
    for (std::size_t t = 0; t < 8; ++t) {
        EXPECT_EQ(read.mesh.material(t), t < 4 ? MaterialSlot::Surface : MaterialSlot::Interior) << t;
    }
    EXPECT_EQ(read.mesh.vertexCount(), 8u) << "vertices stay split per primitive";
}

// ---------------------------------------------------------------- scene graph

/// A single triangle with a normal and a tangent, under `parent` -> `child` nodes.
gltf::ReadResult readTriangleUnder(const json& parent, const json& child) {
    GltfBuilder file;
    const int pos = file.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3", 3);
    const int nrm = file.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
    const int tan = file.addFloats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4", 4);
    json childNode = child;
    childNode["mesh"] = file.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TANGENT", tan}});
    const int childIndex = file.addNode(childNode);
    json parentNode = parent;
    parentNode["children"] = {childIndex};
    file.addScene({file.addNode(parentNode)});
    return readGlb(file);
}

TEST(GltfReader, NodeHierarchyComposesTranslationRotationScale) {
    const double s = std::sqrt(0.5);
    const gltf::ReadResult read =
        readTriangleUnder({{"translation", {10, 0, 0}}, {"scale", {2, 2, 2}}}, {{"rotation", {0, 0, s, s}}});
    ASSERT_TRUE(read.ok) << read.error;
    constexpr double kTolerance = 1e-12;
    const std::vector<glm::dvec3> expected{{10, 2, 0}, {8, 0, 0}, {10, 0, 0}};  // T + 2 * Rz(90) * p
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_LT(glm::length(read.mesh.positions[i] - expected[i]), kTolerance) << i;
        EXPECT_LT(glm::length(read.mesh.normals[i] - glm::vec3(0, 0, 1)), 1e-6f) << "unit after the scale";
        EXPECT_LT(glm::length(glm::vec3(read.mesh.tangents[i]) - glm::vec3(0, 1, 0)), 1e-6f) << "tangent rotates";
        EXPECT_EQ(read.mesh.tangents[i].w, 1.0f);
    }
}

TEST(GltfReader, NormalsUseTheInverseTransposeUnderNonUniformScale) {
    // The triangle lies in z = 0; shear its plane by scaling a tilted frame:
    // rotate 45 degrees about y, then scale x by 3. Normals must stay
    // perpendicular to the transformed triangle.
    const double s = std::sin(std::acos(-1.0) / 8), c = std::cos(std::acos(-1.0) / 8);
    const gltf::ReadResult read = readTriangleUnder({{"scale", {3, 1, 1}}}, {{"rotation", {0, s, 0, c}}});
    ASSERT_TRUE(read.ok) << read.error;
    const glm::dvec3 faceNormal = glm::normalize(triangleNormal(read.mesh, 0));
    for (const glm::vec3& n : read.mesh.normals) {
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::dvec3(n), faceNormal), 1.0, 1e-6);
    }
}

TEST(GltfReader, MirroringTransformFlipsWindingAndTangentHandedness) {
    const gltf::ReadResult plain = readTriangleUnder(json::object(), json::object());
    const gltf::ReadResult mirrored =
        readTriangleUnder({{"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}, json::object());
    ASSERT_TRUE(plain.ok && mirrored.ok) << plain.error << mirrored.error;
    // Winding is reversed so that the face still faces where its normal points.
    EXPECT_GT(glm::dot(triangleNormal(mirrored.mesh, 0), glm::dvec3(mirrored.mesh.normals[0])), 0.0);
    EXPECT_EQ(mirrored.mesh.tangents[0].w, -1.0f);

    const gltf::ReadResult solid = readGlb(tetrahedronFile({{"scale", {1, -1, 1}}}));
    ASSERT_TRUE(solid.ok) << solid.error;
    const MeshReport report = analyzeMesh(solid.mesh);
    EXPECT_TRUE(isValidSolid(report)) << "a mirrored solid stays oriented outward";
    EXPECT_NEAR(report.volume, kTetraVolume, 1e-15);
}

TEST(GltfReader, DefaultSceneIsPreferredElseAllScenes) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    const int mesh = file.addMesh({{"POSITION", positions}}, file.addIndices(kTetraIndices));
    const int near = file.addNode({{"mesh", mesh}});
    const int far = file.addNode({{"mesh", mesh}, {"translation", {5, 0, 0}}});
    file.addScene({near});
    file.addScene({far});
    file.json["scene"] = 1;
    gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 4u);
    EXPECT_GE(boundingBox(read.mesh).min.x, 5.0);

    file.json.erase("scene");
    read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 8u) << "no default scene: every scene's roots";
    EXPECT_EQ(analyzeMesh(read.mesh).components, 2u);
}

TEST(GltfReader, WithoutScenesEveryRootNodeIsDrawn) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    const int mesh = file.addMesh({{"POSITION", positions}}, file.addIndices(kTetraIndices));
    const int child = file.addNode({{"mesh", mesh}, {"translation", {3, 0, 0}}});
    file.addNode({{"mesh", mesh}, {"children", {child}}});  // root with an instance of the same mesh
    const gltf::ReadResult read = readGlb(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 8u) << "the child is drawn once, through its parent";
}

TEST(GltfReader, CyclicHierarchyIsAnError) {
    GltfBuilder file = tetrahedronFile();
    file.json["nodes"].push_back({{"children", {0}}});
    file.json["nodes"][0]["children"] = {1};
    expectFailure(readGlb(file, "cycle.glb"), "cycle.glb", "appears twice");
}

// ---------------------------------------------------------------- files and errors

TEST(GltfReader, GltfWithExternalBufferResolvesRelativeToTheFile) {
    const GltfBuilder file = tetrahedronFile();
    const auto dir = scratchDir() / "external-buffer";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "tetra.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(file.bin.data()), static_cast<std::streamsize>(file.bin.size()));
    std::ofstream(dir / "tetra.gltf") << file.gltfText("tetra.bin");
    std::ofstream(dir / "missing.gltf") << file.gltfText("nowhere.bin");

    const gltf::ReadResult read = gltf::readGltfFile((dir / "tetra.gltf").string());
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 4u);

    const std::string missing = (dir / "missing.gltf").string();
    expectFailure(gltf::readGltfFile(missing), missing, "nowhere.bin");
}

TEST(GltfReader, MalformedFilesGiveClearErrors) {
    const std::vector<unsigned char> valid = tetrahedronFile().glb();
    expectFailure(gltf::readGltfMemory({}, "empty.glb"), "empty.glb", "empty file");
    std::vector<unsigned char> badMagic = valid;
    badMagic[0] = 'X';
    expectFailure(gltf::readGltfMemory(badMagic, "magic.glb"), "magic.glb", "bad magic");
    const std::vector<unsigned char> truncated(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2));
    expectFailure(gltf::readGltfMemory(truncated, "cut.glb"), "cut.glb", "truncated");
    const std::vector<unsigned char> tiny(valid.begin(), valid.begin() + 10);
    expectFailure(gltf::readGltfMemory(tiny, "tiny.glb"), "tiny.glb", "truncated");
    expectFailure(gltf::readGltfFile("/nonexistent/file.glb"), "/nonexistent/file.glb", "cannot open");
}

TEST(GltfReader, BrokenJsonIsAParseError) {
    const std::string text = R"({"asset": {"version": "2.0"}, "meshes": [ )";
    expectFailure(gltf::readGltfMemory({text.begin(), text.end()}, "broken.gltf"), "broken.gltf", "parse error");
}

TEST(GltfReader, IndexOutOfRangeIsAnError) {
    GltfBuilder file;
    const int positions = file.addFloats(kTetraPositions, "VEC3", 3);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", positions}}, file.addIndices({0, 1, 7}))}})});
    expectFailure(readGlb(file, "index.glb"), "index.glb", "index 7 (at 2) out of range");
}

TEST(GltfReader, NonFinitePositionIsAnError) {
    std::vector<float> positions = kTetraPositions;
    positions[4] = std::numeric_limits<float>::quiet_NaN();
    GltfBuilder file;
    const int pos = file.addAccessor(file.addView(positions, kArrayBuffer), kFloat, "VEC3", 4);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", pos}}, file.addIndices(kTetraIndices))}})});
    expectFailure(readGlb(file, "nan.glb"), "nan.glb", "POSITION of mesh 0 primitive 0 (node 0) is not finite");

    // Finite data that a transform sends to infinity is caught too.
    expectFailure(readGlb(tetrahedronFile({{"translation", {1e308, 0, 0}}, {"scale", {1e308, 1, 1}}}), "huge.glb"), "huge.glb",
                  "non-finite position");
}

TEST(GltfReader, AccessorBeyondItsBufferViewIsAnError) {
    GltfBuilder file;
    const int view = file.addView(kTetraPositions, kArrayBuffer);
    const int pos = file.addAccessor(view, kFloat, "VEC3", 5);  // one element more than stored
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", pos}})}})});
    expectFailure(readGlb(file, "accessor.glb"), "accessor.glb", "exceed bufferView");
}

TEST(GltfReader, BufferViewBeyondItsBufferIsAnError) {
    GltfBuilder file = tetrahedronFile();
    file.json["bufferViews"][0]["byteLength"] = 4096;
    expectFailure(readGlb(file, "view.glb"), "view.glb", "exceeds buffer");
}

TEST(GltfReader, MissingBufferIsAnError) {
    GltfBuilder file = tetrahedronFile();
    file.json["bufferViews"][0]["buffer"] = 3;
    expectFailure(readGlb(file, "buffer.glb"), "buffer.glb", "missing buffer 3");
}

TEST(GltfReader, AttributeCountMismatchIsAnError) {
    GltfBuilder file;
    const int pos = file.addFloats(kTetraPositions, "VEC3", 3);
    const int nrm = file.addFloats({0, 0, 1, 0, 0, 1}, "VEC3", 3);
    file.addScene({file.addNode({{"mesh", file.addMesh({{"POSITION", pos}, {"NORMAL", nrm}}, file.addIndices(kTetraIndices))}})});
    expectFailure(readGlb(file, "count.glb"), "count.glb", "2 values for 4 vertices");
}

TEST(GltfReader, FileWithoutTrianglesIsAnError) {
    GltfBuilder points;
    const int pos = points.addFloats(kTetraPositions, "VEC3", 3);
    points.addScene({points.addNode({{"mesh", points.addMesh({{"POSITION", pos}}, -1, kModePoints)}})});
    expectFailure(readGlb(points, "points.glb"), "points.glb", "no triangles");

    GltfBuilder nothing;
    nothing.addScene({});
    expectFailure(readGlb(nothing, "nothing.glb"), "nothing.glb", "no triangles");
}

TEST(GltfReader, UnsupportedRequiredExtensionIsAnError) {
    GltfBuilder file = tetrahedronFile();
    file.json["extensionsUsed"] = {"EXT_meshopt_compression"};
    file.json["extensionsRequired"] = {"EXT_meshopt_compression"};
    expectFailure(readGlb(file, "meshopt.glb"), "meshopt.glb", "unsupported extension EXT_meshopt_compression");
}

}  // namespace
}  // namespace freecut::test
