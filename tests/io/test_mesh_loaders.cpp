// The mesh loaders on the shared test meshes (counts from their README) and
// on small in-memory files that exercise each format feature.

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "freecut/cut/validate.h"
#include "freecut/io/mesh_io.h"
#include "io_test_util.h"
#include "shared_mesh_expectations.h"
#include "test_support.h"

namespace freecut::io {
namespace {

using test::kSharedMeshes;
using test::kUnknown;
using test::bytesOf;
using test::SharedMeshExpectation;

/// Fails the test with the loader's message instead of crashing on an empty mesh.
Mesh loadedOrFail(const LoadResult& result) {
    EXPECT_TRUE(result.ok) << result.error;
    return result.mesh;
}

// ---------------------------------------------------------------------------
// Shared meshes

class SharedMeshLoad : public ::testing::TestWithParam<SharedMeshExpectation> {};

TEST_P(SharedMeshLoad, MatchesReadmeCounts) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const SharedMeshExpectation& expected = GetParam();
    const LoadResult result = readMeshFile(test::sharedMesh(std::string(expected.file)).string());
    ASSERT_TRUE(result.ok) << result.error;
    const MeshReport report = analyzeMesh(result.mesh);

    EXPECT_EQ(report.triangles, expected.triangles);
    EXPECT_EQ(report.vertices, expected.weldedVertices);
    if (expected.storedVertices != kUnknown) {
        EXPECT_EQ(report.storedVertices, static_cast<std::size_t>(expected.storedVertices));
    }
    EXPECT_EQ(report.closed, expected.closed);
    EXPECT_EQ(report.boundaryEdges, expected.boundaryEdges);
    EXPECT_EQ(report.nonManifoldEdges, expected.nonManifoldEdges);
    EXPECT_EQ(report.unreferencedVertices, expected.unreferencedVertices);
    if (expected.closed) {
        EXPECT_TRUE(isValidSolid(report)) << "README: every closed mesh is manifold, oriented, one component, "
                                             "without degenerate faces and with positive volume";
        EXPECT_EQ(report.components, 1u);
    }
    if (expected.genus != kUnknown) {
        EXPECT_EQ(report.genus, expected.genus);
    }
}

std::string testNameOf(const ::testing::TestParamInfo<SharedMeshExpectation>& info) {
    return test::testNameFromFile(info.param.file);
}

INSTANTIATE_TEST_SUITE_P(ReadmeTable, SharedMeshLoad, ::testing::ValuesIn(kSharedMeshes), testNameOf);

TEST(SharedMeshAttributes, NormalsAndUvsAreKeptWhereFilesHaveThem) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const Mesh bunny = loadedOrFail(readMeshFile(test::sharedMesh("bunny-8k.ply").string()));
    EXPECT_TRUE(bunny.hasNormals());
    EXPECT_FALSE(bunny.hasUVs());

    const Mesh spot = loadedOrFail(readMeshFile(test::sharedMesh("spot.obj").string()));
    EXPECT_TRUE(spot.hasUVs());
    EXPECT_GT(spot.vertexCount(), 2930u) << "UV seams split vertices";

    const Mesh armadillo = loadedOrFail(readMeshFile(test::sharedMesh("armadillo.obj").string()));
    EXPECT_FALSE(armadillo.hasUVs());
    EXPECT_FALSE(armadillo.hasNormals());
}

TEST(SharedMeshTiming, LargeMeshesLoadQuickly) {
    FREECUT_REQUIRE_SHARED_MESHES();
    // Generous: "well under a second" in Release; this only catches accidental
    // quadratic behaviour (or per-token iostreams) in any build type.
    constexpr double kLoadBudgetSeconds = 3.0;
    for (const char* file : {"armadillo.obj", "dragon-100k.ply", "bunny-35k.off", "stanford-bunny-original.obj"}) {
        const auto start = std::chrono::steady_clock::now();
        const LoadResult result = readMeshFile(test::sharedMesh(file).string());
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        ASSERT_TRUE(result.ok) << result.error;
        EXPECT_LT(elapsed.count(), kLoadBudgetSeconds) << file;
        RecordProperty(std::string("load_ms_") + file, std::to_string(elapsed.count() * 1e3));
        std::printf("  %s loaded in %.1f ms\n", file, elapsed.count() * 1e3);
    }
}

// ---------------------------------------------------------------------------
// OBJ

TEST(ObjReader, ReadsAllCornerFormsAndRelativeIndices) {
    const std::string text =
        "# comment\n"
        "mtllib x.mtl\no thing\ng group\ns 1\nusemtl red\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\n"
        "f -4/-4/-1 -2/-2/-1 -1/-1/-1\n"
        "l 1 2\n";
    const Mesh mesh = loadedOrFail(readObj(text, "corners.obj"));
    ASSERT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.vertexCount(), 4u) << "each v is used with one vt/vn pair only";
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_TRUE(mesh.hasUVs());
    ASSERT_TRUE(mesh.hasNormals());
    EXPECT_FLOAT_EQ(mesh.uvs[3].x, 0.0f);
    EXPECT_FLOAT_EQ(mesh.uvs[3].y, 0.0f) << "OBJ v=1 (up) becomes the Mesh's v=0 (down)";
    EXPECT_FLOAT_EQ(mesh.normals[2].z, 1.0f);
}

TEST(ObjReader, MixedFormsDropAttributesNotOnEveryCorner) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n"
                             "f 1 2 3\nf 1//1 3//1 4//1\n";
    const Mesh mesh = loadedOrFail(readObj(text, "mixed.obj"));
    EXPECT_EQ(mesh.vertexCount(), 4u);
    EXPECT_FALSE(mesh.hasNormals());
}

TEST(ObjReader, PolygonsAreFanTriangulated) {
    const Mesh mesh = loadedOrFail(readObj("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n", "p.obj"));
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(ObjReader, KeepsOneVertexPerVAndUnreferencedOnes) {
    const Mesh mesh = loadedOrFail(readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\n", "u.obj"));
    EXPECT_EQ(mesh.vertexCount(), 4u);
    EXPECT_EQ(analyzeMesh(mesh).unreferencedVertices, 1u);
}

TEST(ObjReader, CornersWithDifferentUvsBecomeSeparateVertices) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                             "f 1/1 2/2 3/3\nf 2/4 4/2 3/3\n";
    const Mesh mesh = loadedOrFail(readObj(text, "seam.obj"));
    ASSERT_EQ(mesh.vertexCount(), 5u) << "v 2 is used with vt 2 and vt 4";
    EXPECT_EQ(mesh.indices[3], 4u);
    EXPECT_EQ(mesh.positions[4], mesh.positions[1]);
    EXPECT_FLOAT_EQ(mesh.uvs[4].x, 0.5f);
    EXPECT_EQ(analyzeMesh(mesh).vertices, 4u) << "topology welds the seam";
}

TEST(ObjReader, ReadsVertexColorsAndCrlfLines) {
    const Mesh mesh = loadedOrFail(readObj("v 0 0 0 1 0 0\r\nv 1 0 0 0 1 0\r\nv 0 1 0 0 0 1\r\nf 1 2 3\r\n", "c.obj"));
    ASSERT_TRUE(mesh.hasColors());
    EXPECT_FLOAT_EQ(mesh.colors[0].r, 1.0f);
    EXPECT_FLOAT_EQ(mesh.colors[0].g, 0.0f);
    EXPECT_FLOAT_EQ(mesh.colors[2].b, 1.0f);
}

TEST(ObjWriter, RoundTripsPositionsUvsAndNormalsExactly) {
    Mesh mesh;
    mesh.positions = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -2e-300, 7.0}, {-1.5, 1e10, 0.0}};
    mesh.uvs = {{0.25f, 0.75f}, {0.5f, 0.0f}, {1.0f, 1.0f}};
    mesh.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    mesh.indices = {0, 1, 2};
    const std::string path = (test::scratchDir() / "roundtrip.obj").string();
    std::string error;
    ASSERT_TRUE(writeObj(path, mesh, &error)) << error;
    const Mesh read = loadedOrFail(readMeshFile(path));
    EXPECT_EQ(read.positions, mesh.positions);
    EXPECT_EQ(read.uvs, mesh.uvs);
    EXPECT_EQ(read.normals, mesh.normals);
    EXPECT_EQ(read.indices, mesh.indices);
}

TEST(ObjWriter, RefusesInvalidMeshData) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}};
    mesh.indices = {0, 0, 5};
    std::string error;
    EXPECT_FALSE(writeObj((test::scratchDir() / "invalid.obj").string(), mesh, &error));
    EXPECT_NE(error.find("invalid mesh data"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// PLY

TEST(PlyReader, AsciiWithAttributesExtraPropertiesAndElements) {
    const std::string text =
        "ply\r\nformat ascii 1.0\r\ncomment test\r\n"
        "element vertex 4\r\n"
        "property float x\r\nproperty float y\r\nproperty float z\r\n"
        "property float nx\r\nproperty float ny\r\nproperty float nz\r\n"
        "property float s\r\nproperty float t\r\n"
        "property uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
        "property int flags\r\n"
        "element face 1\r\nproperty list uchar int vertex_indices\r\nproperty int flags\r\n"
        "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
        "end_header\r\n"
        "0 0 0 0 0 1 0 0 255 0 0 7\r\n"
        "1 0 0 0 0 1 1 0 0 255 0 7\r\n"
        "1 1 0 0 0 1 1 1 0 0 255 7\r\n"
        "0 1 0 0 0 1 0 1 255 255 255 7\r\n"
        "4 0 1 2 3 9\r\n"
        "0 1\r\n";
    const Mesh mesh = loadedOrFail(readPly(bytesOf(text), "attrs.ply"));
    EXPECT_EQ(mesh.vertexCount(), 4u);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_TRUE(mesh.hasNormals());
    ASSERT_TRUE(mesh.hasUVs());
    ASSERT_TRUE(mesh.hasColors());
    EXPECT_FLOAT_EQ(mesh.uvs[2].y, 0.0f) << "t=1 (up) becomes v=0 (down)";
    EXPECT_FLOAT_EQ(mesh.colors[0].r, 1.0f);
    EXPECT_FLOAT_EQ(mesh.colors[1].r, 0.0f);
    EXPECT_FLOAT_EQ(mesh.colors[3].a, 1.0f);
}

/// Writes binary PLY bodies value by value in either byte order.
class BinaryWriter {
public:
    explicit BinaryWriter(bool bigEndian) : bigEndian_(bigEndian) {}
    template <class T>
    BinaryWriter& put(T value) {
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if (bigEndian_ != (std::endian::native == std::endian::big)) {
            std::reverse(raw, raw + sizeof(T));
        }
        bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
        return *this;
    }
    std::string bytes;

private:
    bool bigEndian_;
};

std::string binaryPly(bool bigEndian) {
    std::string file = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\n"
                       "element vertex 4\n"
                       "property double x\nproperty float32 y\nproperty int16 z\nproperty int flags\n"
                       "element material 2\nproperty uchar a\nproperty ushort b\n"
                       "element face 2\nproperty list uint8 uint32 vertex_index\n"
                       "element tags 1\nproperty list int char text\n"
                       "end_header\n";
    BinaryWriter body(bigEndian);
    const double xs[] = {0.0, 1.0, 0.0, 0.0};
    const float ys[] = {0.0f, 0.0f, 1.0f, 0.0f};
    const std::int16_t zs[] = {0, 0, 0, 1};
    for (int v = 0; v < 4; ++v) {
        body.put(xs[v]).put(ys[v]).put(zs[v]).put(std::int32_t{-1});
    }
    body.put(std::uint8_t{1}).put(std::uint16_t{2}).put(std::uint8_t{3}).put(std::uint16_t{4});
    body.put(std::uint8_t{3}).put(std::uint32_t{0}).put(std::uint32_t{2}).put(std::uint32_t{1});
    body.put(std::uint8_t{3}).put(std::uint32_t{0}).put(std::uint32_t{1}).put(std::uint32_t{3});
    body.put(std::int32_t{2}).put(std::int8_t{'h'}).put(std::int8_t{'i'});
    return file + body.bytes;
}

TEST(PlyReader, BinaryLittleEndianWithMixedTypesAndSkippedElements) {
    const std::string file = binaryPly(false);
    const Mesh mesh = loadedOrFail(readPly(bytesOf(file), "le.ply"));
    EXPECT_EQ(mesh.positions, (std::vector<glm::dvec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 2, 1, 0, 1, 3}));
    EXPECT_FALSE(mesh.hasNormals());
}

TEST(PlyReader, BinaryBigEndianReadsTheSameMesh) {
    const std::string little = binaryPly(false);
    const std::string big = binaryPly(true);
    const Mesh a = loadedOrFail(readPly(bytesOf(little), "le.ply"));
    const Mesh b = loadedOrFail(readPly(bytesOf(big), "be.ply"));
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.indices, b.indices);
}

// ---------------------------------------------------------------------------
// OFF

TEST(OffReader, CountsOnHeaderLineCommentsPolygonsAndFaceColours) {
    const std::string text = "OFF 5 2 0 # counts here\n"
                             "# a comment line\n\n"
                             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                             "4 0 1 2 3 255 0 0\n"
                             "3 0 1 4\n";
    const Mesh mesh = loadedOrFail(readOff(text, "poly.off"));
    EXPECT_EQ(mesh.vertexCount(), 5u);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 1, 4}));
}

TEST(OffReader, ColourAndNormalVariants) {
    const Mesh coloured = loadedOrFail(
        readOff("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 128\n3 0 1 2\n", "c.off"));
    ASSERT_TRUE(coloured.hasColors());
    EXPECT_FLOAT_EQ(coloured.colors[0].r, 1.0f);
    EXPECT_NEAR(coloured.colors[2].a, 128.0f / 255.0f, 1e-6);

    const Mesh withNormals = loadedOrFail(readOff("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "n.off"));
    ASSERT_TRUE(withNormals.hasNormals());
    EXPECT_FLOAT_EQ(withNormals.normals[1].z, 1.0f);
}

// ---------------------------------------------------------------------------
// STL

constexpr const char* kAsciiTetrahedron =
    "solid tetra\n"
    "  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 0 1 0\n      vertex 1 0 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 0 -1 0\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 0 1\n"
    "    endloop\n  endfacet\n"
    "  facet normal -1 0 0\n    outer loop\n      vertex 0 0 0\n      vertex 0 0 1\n      vertex 0 1 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 1 1 1\n    outer loop\n      vertex 1 0 0\n      vertex 0 1 0\n      vertex 0 0 1\n"
    "    endloop\n  endfacet\n"
    "endsolid tetra\n";

TEST(StlReader, AsciiIsWeldedIntoAClosedMesh) {
    const Mesh mesh = loadedOrFail(readStl(bytesOf(kAsciiTetrahedron), "tetra.stl"));
    EXPECT_EQ(mesh.triangleCount(), 4u);
    EXPECT_EQ(mesh.vertexCount(), 4u);
    const MeshReport report = analyzeMesh(mesh);
    EXPECT_TRUE(report.closed);
    EXPECT_TRUE(isValidSolid(report));
}

TEST(StlWriter, BinaryRoundTripKeepsTopologyEvenWithASolidHeader) {
    const Mesh tetra = loadedOrFail(readStl(bytesOf(kAsciiTetrahedron), "tetra.stl"));
    const std::string path = (test::scratchDir() / "tetra.STL").string();
    std::string error;
    ASSERT_TRUE(writeStl(path, tetra, &error)) << error;
    const Mesh read = loadedOrFail(readMeshFile(path));
    EXPECT_EQ(read.positions, tetra.positions);
    EXPECT_EQ(read.indices, tetra.indices);

    // Many binary STL headers start with "solid"; the size decides.
    std::string bytes = test::readBytes(path);
    bytes.replace(0, 5, "solid");
    const Mesh renamed = loadedOrFail(readStl(bytesOf(bytes), "solid-header.stl"));
    EXPECT_EQ(renamed.triangleCount(), 4u);
}

TEST(StlWriter, EmptyMeshWritesAZeroFacetFile) {
    const std::string path = (test::scratchDir() / "empty.stl").string();
    std::string error;
    ASSERT_TRUE(writeStl(path, Mesh{}, &error)) << error;
    const LoadResult read = readMeshFile(path);
    EXPECT_FALSE(read.ok);
    EXPECT_NE(read.error.find("no triangles"), std::string::npos) << read.error;
}

// ---------------------------------------------------------------------------
// Dispatch

TEST(ReadMeshFile, ExtensionIsCaseInsensitive) {
    const std::string path = (test::scratchDir() / "upper.OBJ").string();
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_TRUE(readMeshFile(path).ok);
}

TEST(ReadMeshFile, UnknownExtensionAndMissingFileNameTheFile) {
    const LoadResult unknown = readMeshFile("model.xyz");
    EXPECT_FALSE(unknown.ok);
    EXPECT_NE(unknown.error.find("model.xyz"), std::string::npos) << unknown.error;
    EXPECT_NE(unknown.error.find("unsupported"), std::string::npos) << unknown.error;

    const std::string missing = (test::scratchDir() / "does-not-exist.ply").string();
    const LoadResult absent = readMeshFile(missing);
    EXPECT_FALSE(absent.ok);
    EXPECT_NE(absent.error.find(missing), std::string::npos) << absent.error;
    EXPECT_NE(absent.error.find("cannot open"), std::string::npos) << absent.error;
}

}  // namespace
}  // namespace freecut::io
