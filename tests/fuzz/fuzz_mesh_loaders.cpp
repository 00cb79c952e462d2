// libFuzzer harness for one mesh reader, chosen at compile time by
// FREECUT_FUZZ_FORMAT (obj, ply, off, stl, gltf): the bytes are a file of that
// format. A reader must never crash, hang or leak, and a successful result
// must hold at least one triangle and pass checkMeshData (mesh_io.h).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

#include "freecut/cut/mesh.h"
#include "freecut/gltf/gltf.h"
#include "freecut/io/mesh_io.h"

namespace {

constexpr std::string_view kFormat = FREECUT_FUZZ_FORMAT;  // set per harness by tests/fuzz/CMakeLists.txt

freecut::io::LoadResult readBytes(const std::uint8_t* data, std::size_t size) {
    const std::span<const unsigned char> bytes(data, size);
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if constexpr (kFormat == "obj") return freecut::io::readObj(text, "fuzz.obj");
    if constexpr (kFormat == "ply") return freecut::io::readPly(bytes, "fuzz.ply");
    if constexpr (kFormat == "off") return freecut::io::readOff(text, "fuzz.off");
    if constexpr (kFormat == "stl") return freecut::io::readStl(bytes, "fuzz.stl");
    // glTF: JSON or GLB (with KHR_draco_mesh_compression), no external files.
    const freecut::gltf::ReadResult read = freecut::gltf::readGltfMemory({data, data + size}, "fuzz.glb");
    freecut::io::LoadResult result;
    result.ok = read.ok;
    result.mesh = read.mesh;
    return result;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const freecut::io::LoadResult result = readBytes(data, size);
    if (result.ok &&
        (result.mesh.triangleCount() == 0 || freecut::checkMeshData(result.mesh) != freecut::MeshDataError::None)) {
        std::abort();  // a reader said ok to a mesh the cutter cannot take
    }
    return 0;
}
