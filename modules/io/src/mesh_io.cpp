// readMeshFile: picks the reader by extension and reads the file once into memory.

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "freecut/gltf/gltf.h"
#include "freecut/io/mesh_io.h"
#include "io_support.h"

namespace freecut::io {
namespace {

std::string lowercaseExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

LoadResult readGltf(const std::string& path) {
    LoadResult result;
    try {
        gltf::ReadResult read = gltf::readGltfFile(path);
        if (!read.ok) {
            result.error = read.error.empty() ? path + ": glTF reader failed without a message" : read.error;
            return result;
        }
        // The glTF reader has its own checks; the same final gate applies to every format.
        result = detail::guardedLoad(path, [&] { return std::move(read.mesh); });
        if (result.ok) {
            result.surfaceMaterial = std::move(read.surfaceMaterial);
            result.interiorMaterial = std::move(read.interiorMaterial);
        }
        return result;
    } catch (const std::exception& error) {
        result.error = path + ": " + error.what();
    }
    return result;
}

using MemoryReader = LoadResult (*)(std::span<const unsigned char>, const std::string&);

LoadResult readObjBytes(std::span<const unsigned char> bytes, const std::string& name) {
    return readObj(detail::asText(bytes), name);
}
LoadResult readOffBytes(std::span<const unsigned char> bytes, const std::string& name) {
    return readOff(detail::asText(bytes), name);
}

MemoryReader memoryReaderFor(const std::string& extension) {
    struct Entry {
        std::string_view extension;
        MemoryReader reader;
    };
    static constexpr std::array<Entry, 4> kReaders{{
        {".obj", readObjBytes},
        {".ply", readPly},
        {".off", readOffBytes},
        {".stl", readStl},
    }};
    for (const Entry& entry : kReaders) {
        if (entry.extension == extension) {
            return entry.reader;
        }
    }
    return nullptr;
}

}  // namespace

LoadResult readMeshFile(const std::string& path) {
    const std::string extension = lowercaseExtension(path);
    if (extension == ".gltf" || extension == ".glb") {
        return readGltf(path);
    }
    LoadResult result;
    const MemoryReader reader = memoryReaderFor(extension);
    if (reader == nullptr) {
        result.error = path + ": unsupported file extension '" + extension +
                       "' (expected .obj, .ply, .off, .stl, .gltf or .glb)";
        return result;
    }
    try {
        std::vector<unsigned char> bytes;
        if (!detail::readWholeFile(path, bytes, result.error)) {
            return result;
        }
        return reader(bytes, path);
    } catch (const std::bad_alloc&) {
        result.error = path + ": out of memory while reading the file";
    }
    return result;
}

}  // namespace freecut::io
