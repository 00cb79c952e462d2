#pragma once
// The GLB container (glTF 2.0 §4.4): 12-byte header, a JSON chunk, an
// optional BIN chunk. Writing is tinygltf's; this only splits a file so that
// checks can run on the JSON before tinygltf parses it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace freecut::gltf::detail {

inline constexpr std::uint32_t kGlbMagic = 0x46546C67;      ///< "glTF"
inline constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  ///< "JSON"
inline constexpr std::uint32_t kGlbBinChunk = 0x004E4942;   ///< "BIN\0"

struct GlbChunks {
    std::string_view json;
    const unsigned char* bin = nullptr;  ///< null when the file has no BIN chunk
    std::size_t binSize = 0;
};

/// True when `bytes` starts with the GLB magic.
[[nodiscard]] bool hasGlbMagic(const std::vector<unsigned char>& bytes);

/// The chunks of a well-formed GLB; nullopt when the header or chunk table is
/// inconsistent (tinygltf then reports the precise problem).
[[nodiscard]] std::optional<GlbChunks> splitGlb(const std::vector<unsigned char>& bytes);

}  // namespace freecut::gltf::detail
