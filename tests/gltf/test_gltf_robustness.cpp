// The reader never crashes or throws, whatever the bytes: every truncation
// and a deterministic set of byte mutations of valid files either read or
// fail with a message naming the file.

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "freecut/gltf/gltf.h"
#include "draco_test_file.h"
#include "gltf_test_meshes.h"
#include "test_support.h"

namespace freecut::test {
namespace {

constexpr int kMutationsPerFile = 3000;

/// splitmix64: a fixed, portable sequence, so failures reproduce.
std::uint64_t nextRandom(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void expectGracefulRead(const std::vector<unsigned char>& bytes, const std::string& label) {
    const gltf::ReadResult read = gltf::readGltfMemory(bytes, "mutant.glb");
    if (!read.ok) {
        ASSERT_EQ(read.error.rfind("mutant.glb: ", 0), 0u) << label << ": " << read.error;
    } else {
        ASSERT_EQ(checkMeshData(read.mesh), MeshDataError::None) << label;
    }
}

std::vector<unsigned char> validGlb() {
    gltf::WriteOptions options;
    options.surface.textureImage = gltf::encodePng(1, 1, 3, {10, 20, 30});
    return gltf::encodeGlb({{"piece", attributedBox(), glm::dvec3(0.5)}}, options).bytes;
}

TEST(GltfRobustness, EveryTruncationFailsCleanly) {
    const std::vector<unsigned char> glb = validGlb();
    ASSERT_FALSE(glb.empty());
    for (std::size_t length = 0; length < glb.size(); ++length) {
        const std::vector<unsigned char> prefix(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(length));
        const gltf::ReadResult read = gltf::readGltfMemory(prefix, "mutant.glb");
        ASSERT_FALSE(read.ok) << "length " << length;
        ASSERT_EQ(read.error.rfind("mutant.glb: ", 0), 0u) << read.error;
    }
}

/// Mutates `glb` kMutationsPerFile times; every mutant must read or fail cleanly.
void mutateAndRead(const std::vector<unsigned char>& glb, std::uint64_t seed) {
    std::uint64_t state = seed;
    for (int trial = 0; trial < kMutationsPerFile; ++trial) {
        std::vector<unsigned char> mutant = glb;
        const int edits = 1 + static_cast<int>(nextRandom(state) % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = nextRandom(state) % mutant.size();
            // Digits and JSON punctuation make the JSON chunk's mutations meaningful.
            static constexpr unsigned char kInteresting[] = {'0', '9', '-', '"', ',', '{', '}', 0xFF, 0x00, 0x7F};
            mutant[at] = nextRandom(state) % 2 == 0 ? kInteresting[nextRandom(state) % sizeof kInteresting]
                                                     : static_cast<unsigned char>(nextRandom(state));
        }
        expectGracefulRead(mutant, "trial " + std::to_string(trial));
    }
}

TEST(GltfRobustness, ByteMutationsOfAPlainGlbNeverCrash) {
    mutateAndRead(validGlb(), 20240611);
}

TEST(GltfRobustness, ByteMutationsOfADracoGlbNeverCrash) {
    const Mesh box = attributedBox();
    const DracoStream stream = encodeWithDraco(box);
    ASSERT_FALSE(stream.bytes.empty());
    const std::vector<unsigned char> glb = dracoFile(stream, box).glb();
    ASSERT_TRUE(gltf::readGltfMemory(glb, "draco.glb").ok);
    mutateAndRead(glb, 7);
}

}  // namespace
}  // namespace freecut::test

namespace freecut::test {
namespace {

// Found by fuzz_gltf (tests/fuzz/corpus/gltf/crash-glb-declared-length-below-headers):
// a GLB header declaring a total length shorter than its own two headers
// wrapped an unsigned subtraction, and the Draco preflight then searched a
// JSON chunk view running past the end of the file (heap-buffer-overflow).
TEST(GltfRobustness, GlbDeclaringLessThanItsHeadersFailsCleanly) {
    const std::string json = R"({"extensionsUsed":["KHR_draco_mesh_compression"],"asset":{"version":"2.0"}})";
    std::vector<unsigned char> bytes;
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    u32(0x46546C67u);  // "glTF"
    u32(2u);
    u32(11u);          // total length: less than the 20 bytes of the two headers
    u32(4096u);        // JSON chunk length, far beyond the file
    u32(0x4E4F534Au);  // "JSON"
    bytes.insert(bytes.end(), json.begin(), json.end());
    const gltf::ReadResult read = gltf::readGltfMemory(bytes, "short.glb");
    EXPECT_FALSE(read.ok);
    EXPECT_FALSE(read.error.empty());
}

// tests/data/malformed/`file` fails to read with `reason` in its error, and no mesh.
void expectMalformedFileFails(const char* file, const char* reason) {
    const std::string path = testDataPath(std::string("malformed/") + file).string();
    const gltf::ReadResult read = gltf::readGltfFile(path);
    EXPECT_FALSE(read.ok) << file;
    EXPECT_NE(read.error.find(reason), std::string::npos) << read.error;
    EXPECT_TRUE(read.mesh.empty()) << file;
}

// Found by fuzz_gltf (tests/data/malformed/glb-bin-chunk-past-declared-length.glb,
// also in the fuzz corpus): a GLB whose BIN chunk runs 7 bytes past the
// length its header declares, with a Draco bufferView naming a buffer that
// does not exist. The chunk split refused it, so the Draco preflight was
// skipped, while tinygltf read the file to its real end and indexed the
// missing buffer in its Draco decoding (heap-buffer-overflow).
TEST(GltfRobustness, GlbWhoseBinChunkRunsPastTheDeclaredLengthFailsCleanly) {
    expectMalformedFileFails("glb-bin-chunk-past-declared-length.glb", "malformed GLB");
}

// Found by CI's fuzz_gltf: a Draco primitive whose indices accessor has
// component type 5127 (no such type). tinygltf takes its size as -1 and
// asked for a decoded index buffer of 2^32 - 9 bytes (out of memory). The
// Draco preflight now refuses unknown component types of a Draco
// primitive's indices and attributes before anything is decoded.
TEST(GltfRobustness, DracoIndicesOfAnUnknownComponentTypeFailCleanly) {
    expectMalformedFileFails("glb-draco-indices-of-unknown-component-type.glb", "component type");
}

}  // namespace
}  // namespace freecut::test
