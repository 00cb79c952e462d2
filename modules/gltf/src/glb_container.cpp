#include "glb_container.h"

#include <cstring>

namespace freecut::gltf::detail {

namespace {

constexpr std::size_t kHeaderSize = 12;
constexpr std::size_t kChunkHeaderSize = 8;

std::uint32_t readU32(const std::vector<unsigned char>& bytes, std::size_t offset) {
    std::uint32_t value;
    std::memcpy(&value, bytes.data() + offset, sizeof value);  // GLB is little-endian, like our targets
    return value;
}

}  // namespace

bool hasGlbMagic(const std::vector<unsigned char>& bytes) {
    return bytes.size() >= sizeof(std::uint32_t) && readU32(bytes, 0) == kGlbMagic;
}

std::optional<GlbChunks> splitGlb(const std::vector<unsigned char>& bytes) {
    if (!hasGlbMagic(bytes) || bytes.size() < kHeaderSize + kChunkHeaderSize) return std::nullopt;
    const std::size_t declaredLength = readU32(bytes, 8);
    if (declaredLength > bytes.size()) return std::nullopt;
    const std::size_t jsonLength = readU32(bytes, kHeaderSize);
    if (readU32(bytes, kHeaderSize + 4) != kGlbJsonChunk) return std::nullopt;
    const std::size_t jsonStart = kHeaderSize + kChunkHeaderSize;
    // A declared length shorter than the two headers would wrap the subtraction (found by fuzz_gltf).
    if (declaredLength < jsonStart || jsonLength > declaredLength - jsonStart) return std::nullopt;

    GlbChunks chunks;
    chunks.json = std::string_view(reinterpret_cast<const char*>(bytes.data() + jsonStart), jsonLength);
    const std::size_t binHeader = jsonStart + jsonLength;
    if (binHeader + kChunkHeaderSize <= declaredLength && readU32(bytes, binHeader + 4) == kGlbBinChunk) {
        const std::size_t binLength = readU32(bytes, binHeader);
        if (binLength > declaredLength - binHeader - kChunkHeaderSize) return std::nullopt;
        chunks.bin = bytes.data() + binHeader + kChunkHeaderSize;
        chunks.binSize = binLength;
    }
    return chunks;
}

}  // namespace freecut::gltf::detail
