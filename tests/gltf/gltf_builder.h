#pragma once
// Hand-made glTF files for the reader tests: a JSON document plus a binary
// blob, packed as GLB (or .gltf + .bin). Each test states exactly the accessor
// layout it exercises, which no exporter would produce on demand.

#include <cstdint>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace freecut::test {

// glTF enums, spelled out so the test files read like the spec.
inline constexpr int kByte = 5120;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kShort = 5122;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;
inline constexpr int kModePoints = 0;
inline constexpr int kModeLines = 1;
inline constexpr int kModeTriangles = 4;
inline constexpr int kModeStrip = 5;
inline constexpr int kModeFan = 6;

class GltfBuilder {
public:
    nlohmann::json json{{"asset", {{"version", "2.0"}}},
                        {"buffers", nlohmann::json::array()},
                        {"bufferViews", nlohmann::json::array()},
                        {"accessors", nlohmann::json::array()},
                        {"meshes", nlohmann::json::array()},
                        {"nodes", nlohmann::json::array()},
                        {"scenes", nlohmann::json::array()}};
    std::vector<unsigned char> bin;

    /// Appends raw values (4-byte aligned) and a bufferView over them.
    template <typename T>
    int addView(const std::vector<T>& values, int target = 0, int byteStride = 0) {
        while (bin.size() % 4 != 0) bin.push_back(0);
        nlohmann::json view{{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", values.size() * sizeof(T)}};
        if (target != 0) view["target"] = target;
        if (byteStride != 0) view["byteStride"] = byteStride;
        const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
        bin.insert(bin.end(), bytes, bytes + values.size() * sizeof(T));
        return push("bufferViews", view);
    }

    int addAccessor(int view, int componentType, const std::string& type, std::size_t count, bool normalized = false,
                    std::size_t byteOffset = 0) {
        nlohmann::json accessor{{"componentType", componentType}, {"type", type}, {"count", count}};
        if (view >= 0) accessor["bufferView"] = view;
        if (byteOffset != 0) accessor["byteOffset"] = byteOffset;
        if (normalized) accessor["normalized"] = true;
        return push("accessors", accessor);
    }

    /// A float accessor over a new view, with min/max (needed for POSITION).
    int addFloats(const std::vector<float>& values, const std::string& type, int width) {
        const int view = addView(values, kArrayBuffer);
        const int accessor = addAccessor(view, kFloat, type, values.size() / static_cast<std::size_t>(width));
        nlohmann::json min = nlohmann::json::array(), max = nlohmann::json::array();
        for (int c = 0; c < width; ++c) {
            float lo = values[static_cast<std::size_t>(c)], hi = lo;
            for (std::size_t i = static_cast<std::size_t>(c); i < values.size(); i += static_cast<std::size_t>(width)) {
                lo = std::min(lo, values[i]);
                hi = std::max(hi, values[i]);
            }
            min.push_back(lo);
            max.push_back(hi);
        }
        json["accessors"][static_cast<std::size_t>(accessor)]["min"] = min;
        json["accessors"][static_cast<std::size_t>(accessor)]["max"] = max;
        return accessor;
    }

    int addIndices(const std::vector<std::uint32_t>& indices) {
        return addAccessor(addView(indices, kElementArrayBuffer), kUnsignedInt, "SCALAR", indices.size());
    }

    /// A mesh with one primitive; returns the mesh index.
    int addMesh(const nlohmann::json& attributes, int indices = -1, int mode = kModeTriangles, int material = -1) {
        nlohmann::json primitive{{"attributes", attributes}, {"mode", mode}};
        if (indices >= 0) primitive["indices"] = indices;
        if (material >= 0) primitive["material"] = material;
        return push("meshes", {{"primitives", nlohmann::json::array({primitive})}});
    }

    int addNode(nlohmann::json node) { return push("nodes", std::move(node)); }

    void addScene(const std::vector<int>& nodes) { push("scenes", {{"nodes", nodes}}); }

    /// The GLB file: buffer 0 is the BIN chunk.
    [[nodiscard]] std::vector<unsigned char> glb() const {
        nlohmann::json root = withBinBuffer();
        std::string text = root.dump();
        while (text.size() % 4 != 0) text.push_back(' ');
        std::vector<unsigned char> binChunk = bin;
        while (binChunk.size() % 4 != 0) binChunk.push_back(0);
        std::vector<unsigned char> out;
        const bool hasBin = !binChunk.empty();
        const auto total = static_cast<std::uint32_t>(12 + 8 + text.size() + (hasBin ? 8 + binChunk.size() : 0));
        appendU32(out, 0x46546C67);
        appendU32(out, 2);
        appendU32(out, total);
        appendU32(out, static_cast<std::uint32_t>(text.size()));
        appendU32(out, 0x4E4F534A);
        out.insert(out.end(), text.begin(), text.end());
        if (hasBin) {
            appendU32(out, static_cast<std::uint32_t>(binChunk.size()));
            appendU32(out, 0x004E4942);
            out.insert(out.end(), binChunk.begin(), binChunk.end());
        }
        return out;
    }

    /// The .gltf text with buffer 0 at `binUri` (the caller writes `bin` there, or not).
    [[nodiscard]] std::string gltfText(const std::string& binUri) const {
        nlohmann::json root = withBinBuffer();
        root["buffers"][0]["uri"] = binUri;
        return root.dump(2);
    }

private:
    int push(const char* array, nlohmann::json value) {
        json[array].push_back(std::move(value));
        return static_cast<int>(json[array].size() - 1);
    }

    [[nodiscard]] nlohmann::json withBinBuffer() const {
        nlohmann::json root = json;
        if (root["buffers"].empty() && !bin.empty()) root["buffers"].push_back({{"byteLength", bin.size()}});
        for (const char* key : {"buffers", "bufferViews", "accessors", "meshes", "nodes", "scenes"}) {
            if (root[key].empty()) root.erase(key);  // glTF forbids empty top-level arrays
        }
        return root;
    }

    static void appendU32(std::vector<unsigned char>& out, std::uint32_t value) {
        unsigned char bytes[4];
        std::memcpy(bytes, &value, 4);
        out.insert(out.end(), bytes, bytes + 4);
    }
};

}  // namespace freecut::test
