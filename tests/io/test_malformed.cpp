// Bad input of every format: each must give a clear error naming the file,
// the place (line or byte offset) and the reason; none may crash, throw or
// yield a partial mesh.

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "freecut/io/mesh_io.h"
#include "io_test_util.h"
#include "test_support.h"

namespace freecut::io {
namespace {

using test::bytesOf;
using test::readBytes;

struct MalformedCase {
    const char* file;    ///< under tests/data/malformed
    const char* place;   ///< "line N", "byte N", or "" for whole-file problems
    const char* reason;  ///< a phrase the message must contain
};

// clang-format off
const MalformedCase kMalformedCases[] = {
    {"obj-empty.obj",                        "",         "empty file"},
    {"obj-no-faces.obj",                     "",         "no triangles"},
    {"obj-index-out-of-range.obj",           "line 5",   "vertex index 9 out of range"},
    {"obj-relative-index-out-of-range.obj",  "line 4",   "relative vertex index -4 out of range"},
    {"obj-zero-index.obj",                   "line 4",   "index 0 is invalid"},
    {"obj-nan-coordinate.obj",               "line 2",   "non-finite vertex x 'nan'"},
    {"obj-malformed-number.obj",             "line 3",   "malformed number '1.0abc'"},
    {"obj-short-face.obj",                   "line 4",   "face with 2 corners"},
    {"obj-missing-coordinate.obj",           "line 2",   "missing vertex z"},

    {"ply-empty.ply",                        "",         "empty file"},
    {"ply-not-ply.ply",                      "line 1",   "not a PLY file"},
    {"ply-bad-type.ply",                     "line 5",   "unknown property type 'flot'"},
    {"ply-no-end-header.ply",                "line 8",   "no end_header"},
    {"ply-ascii-truncated.ply",              "line 12",  "truncated: data ends at vertex 3 (0-based) of 4"},
    {"ply-ascii-index-out-of-range.ply",     "line 15",  "vertex index 4 out of range in face 1 (4 vertices)"},
    {"ply-ascii-nan.ply",                    "line 12",  "non-finite y"},
    {"ply-ascii-malformed-number.ply",       "line 13",  "malformed number '1,5'"},
    {"ply-short-face.ply",                   "line 15",  "face 1 has 2 corners"},
    {"ply-binary-truncated.ply",             "byte 236", "truncated: data ends at face 1 (0-based) of 2"},
    {"ply-binary-truncated-vertices.ply",    "byte 193", "truncated: data ends at vertex 2 (0-based) of 4"},
    {"ply-binary-nan.ply",                   "byte 197", "non-finite y"},
    {"ply-binary-index-out-of-range.ply",    "byte 235", "vertex index -1 out of range in face 1"},

    {"off-empty.off",                        "",         "empty file"},
    {"off-no-faces.off",                     "",         "no triangles"},
    {"off-bad-header.off",                   "line 1",   "not an OFF file"},
    {"off-truncated-vertices.off",           "line 7",   "truncated: header declares 8 vertices, file has 5"},
    {"off-truncated-faces.off",              "line 8",   "truncated: header declares 4 faces, file has 2"},
    {"off-index-out-of-range.off",           "line 8",   "vertex index 7 out of range (4 vertices)"},
    {"off-nan-coordinate.off",               "line 5",   "non-finite vertex z 'NaN'"},
    {"off-face-count-mismatch.off",          "line 8",   "face lists 4 corners but only 3 indices follow"},

    {"stl-empty.stl",                        "",         "empty file"},
    {"stl-too-short.stl",                    "byte 10",  "shorter than a binary STL header"},
    {"stl-binary-truncated.stl",             "byte 284", "truncated: header declares 12 facets (684 bytes)"},
    {"stl-binary-nan.stl",                   "byte 234", "non-finite coordinate (NaN or infinity) in facet 3"},
    {"stl-ascii-truncated.stl",              "line 11",  "truncated: file ends inside a facet"},
    {"stl-ascii-nan.stl",                    "line 5",   "non-finite vertex y 'nan'"},
    {"stl-ascii-no-facets.stl",              "",         "no triangles"},
    {"stl-ascii-bad-keyword.stl",            "line 11",  "unexpected 'vertx'"},
};
// clang-format on

class MalformedFile : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedFile, FailsWithFilePlaceAndReason) {
    const MalformedCase& bad = GetParam();
    const std::string path = test::testDataPath(std::string("malformed/") + bad.file).string();
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const LoadResult result = readMeshFile(path);
    ASSERT_FALSE(result.ok) << bad.file << " loaded";
    EXPECT_TRUE(result.mesh.positions.empty() && result.mesh.indices.empty()) << "no partial mesh on failure";
    EXPECT_EQ(result.error.rfind(path, 0), 0u) << "message starts with the file: " << result.error;
    if (*bad.place != '\0') {
        EXPECT_NE(result.error.find(path + ": " + bad.place + ": "), std::string::npos) << result.error;
    }
    EXPECT_NE(result.error.find(bad.reason), std::string::npos) << result.error;
}

std::string caseName(const ::testing::TestParamInfo<MalformedCase>& info) {
    return test::testNameFromFile(info.param.file);
}

INSTANTIATE_TEST_SUITE_P(HandMade, MalformedFile, ::testing::ValuesIn(kMalformedCases), caseName);

// ---------------------------------------------------------------------------
// Declared counts far beyond the data: an error, without allocating for the claim.

TEST(MalformedCounts, HugeDeclaredCountsFailCleanly) {
    const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 5000000000\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n";
    const LoadResult tooMany = readPly(bytesOf(ply), "huge.ply");
    EXPECT_FALSE(tooMany.ok);
    EXPECT_NE(tooMany.error.find("too many vertices"), std::string::npos) << tooMany.error;

    const std::string plyAscii = "ply\nformat ascii 1.0\nelement vertex 400000000\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n0 0 0\n";
    const LoadResult truncated = readPly(bytesOf(plyAscii), "claims.ply");
    EXPECT_FALSE(truncated.ok);
    EXPECT_NE(truncated.error.find("truncated"), std::string::npos) << truncated.error;

    const LoadResult off = readOff("OFF\n2000000000 2000000000 0\n0 0 0\n", "claims.off");
    EXPECT_FALSE(off.ok);
    EXPECT_NE(off.error.find("truncated: header declares 2000000000 vertices"), std::string::npos) << off.error;

    std::string stl(84, '\0');
    stl[80] = stl[81] = stl[82] = stl[83] = '\xff';
    const LoadResult binary = readStl(bytesOf(stl), "claims.stl");
    EXPECT_FALSE(binary.ok);
    EXPECT_NE(binary.error.find("truncated: header declares 4294967295 facets"), std::string::npos) << binary.error;

    // Three uchar vertices, then one face whose list claims 2^32-1 corners but has 3.
    const char body[] = "\x00\x00\x00" "\x01\x00\x00" "\x00\x01\x00" "\xff\xff\xff\xff" "\x00\x01\x02";
    const std::string listClaim = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty uchar x\n"
                                  "property uchar y\nproperty uchar z\nelement face 1\n"
                                  "property list uint uchar vertex_indices\nend_header\n" +
                                  std::string(body, sizeof(body) - 1);
    const LoadResult list = readPly(bytesOf(listClaim), "list.ply");
    EXPECT_FALSE(list.ok);
    EXPECT_NE(list.error.find("truncated: data ends at face 0"), std::string::npos) << list.error;
}

TEST(MalformedCounts, UnsupportedVariantsAreNamed) {
    const LoadResult binaryOff = readOff("OFF BINARY\n", "b.off");
    EXPECT_NE(binaryOff.error.find("binary OFF is not supported"), std::string::npos) << binaryOff.error;
    const LoadResult fourD = readOff("4OFF\n", "4.off");
    EXPECT_NE(fourD.error.find("not 3D"), std::string::npos) << fourD.error;
    const LoadResult noXyz = readPly(bytesOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                             "end_header\n0\n"),
                                     "x.ply");
    EXPECT_NE(noXyz.error.find("lacks an x, y or z"), std::string::npos) << noXyz.error;
}

// ---------------------------------------------------------------------------
// Truncating real files anywhere inside their data must fail (formats with
// counts or structure), and corrupting bytes must never crash.

void expectTruncationsFail(const std::string& file, LoadResult (*reader)(std::span<const unsigned char>,
                                                                         const std::string&)) {
    const std::string bytes = readBytes(test::sharedMesh(file));
    ASSERT_FALSE(bytes.empty()) << file;
    ASSERT_TRUE(reader(bytesOf(bytes), file).ok) << file;
    // Cuts well inside the data: the end of the file is never just whitespace there.
    constexpr int kCuts = 40;
    constexpr double kFirstCut = 0.02;
    constexpr double kLastCut = 0.98;
    for (int cut = 0; cut < kCuts; ++cut) {
        const double fraction = kFirstCut + (kLastCut - kFirstCut) * cut / (kCuts - 1);
        const auto size = static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()));
        const std::string prefix = bytes.substr(0, size);
        const LoadResult result = reader(bytesOf(prefix), file);
        EXPECT_FALSE(result.ok) << file << " cut to " << size << " bytes loaded " << result.mesh.triangleCount()
                                << " triangles";
        EXPECT_EQ(result.error.rfind(file, 0), 0u) << result.error;
    }
}

LoadResult offFromBytes(std::span<const unsigned char> bytes, const std::string& name) {
    return readOff(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
}

TEST(Truncation, EveryCutOfCountedFormatsFails) {
    FREECUT_REQUIRE_SHARED_MESHES();
    expectTruncationsFail("bob-small.ply", readPly);    // binary PLY
    expectTruncationsFail("bunny-8k.ply", readPly);     // ascii PLY
    expectTruncationsFail("kitten.off", offFromBytes);  // OFF
    expectTruncationsFail("xyz-calibration-cube-20mm.stl", readStl);
}

TEST(Corruption, RandomBytesNeverCrash) {
    FREECUT_REQUIRE_SHARED_MESHES();
    using Reader = LoadResult (*)(std::span<const unsigned char>, const std::string&);
    const std::pair<const char*, Reader> files[] = {
        {"bob-small.ply", readPly}, {"kitten.off", offFromBytes}, {"xyz-calibration-cube-20mm.stl", readStl}};
    std::mt19937 random(12345);  // fixed seed: failures must reproduce
    constexpr int kVariantsPerFile = 150;
    constexpr int kBytesChanged = 4;
    for (const auto& [file, reader] : files) {
        const std::string original = readBytes(test::sharedMesh(file));
        ASSERT_FALSE(original.empty());
        std::uniform_int_distribution<std::size_t> position(0, original.size() - 1);
        std::uniform_int_distribution<int> value(0, 255);
        for (int variant = 0; variant < kVariantsPerFile; ++variant) {
            std::string corrupted = original;
            for (int change = 0; change < kBytesChanged; ++change) {
                // Half the changes hit the first 300 bytes, where the header lives.
                constexpr std::size_t kHeaderZone = 300;
                const std::size_t at = change % 2 == 0 ? position(random) % kHeaderZone : position(random);
                corrupted[at] = static_cast<char>(value(random));
            }
            const LoadResult result = reader(bytesOf(corrupted), file);
            EXPECT_TRUE(result.ok || !result.error.empty());
            if (result.ok) {
                EXPECT_EQ(checkMeshData(result.mesh), MeshDataError::None);
            }
        }
    }
}

TEST(MalformedObj, NonFiniteAttributesAreRejectedToo) {
    const LoadResult normal = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 inf\nf 1//1 2//1 3//1\n", "n.obj");
    EXPECT_FALSE(normal.ok);
    EXPECT_NE(normal.error.find("n.obj: line 4: non-finite normal z"), std::string::npos) << normal.error;
    const LoadResult texcoord = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 nan\nf 1/1 2/1 3/1\n", "t.obj");
    EXPECT_NE(texcoord.error.find("t.obj: line 4: non-finite texture v"), std::string::npos) << texcoord.error;
    const LoadResult badCorner = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "c.obj");
    EXPECT_NE(badCorner.error.find("more than 3 fields"), std::string::npos) << badCorner.error;
    const LoadResult texOut = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "to.obj");
    EXPECT_NE(texOut.error.find("to.obj: line 5: texture index 2 out of range (1 defined)"), std::string::npos)
        << texOut.error;
}

// Found by fuzz_ply: an element with no properties and a declared count of
// 10^15 made the reader loop over 10^15 empty records. Such records take no
// bytes, so the element is skipped at once and the rest of the file reads.
TEST(MalformedCounts, PropertylessElementWithAHugeCountIsSkipped) {
    const std::string ply =
        "ply\nformat ascii 1.0\nelement nothing 1000000000000000\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const LoadResult result = readPly(bytesOf(ply), "empty-records.ply");
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_EQ(result.mesh.triangleCount(), 4u);
}

}  // namespace
}  // namespace freecut::io
