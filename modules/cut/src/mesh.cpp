#include "freecut/cut/mesh.h"

#include <bit>
#include <cmath>

namespace freecut {

MeshDataError checkMeshData(const Mesh& mesh) {
    if (mesh.indices.size() % 3 != 0) return MeshDataError::IndexCountNotMultipleOfThree;
    const std::size_t n = mesh.positions.size();
    for (std::uint32_t index : mesh.indices) {
        if (index >= n) return MeshDataError::IndexOutOfRange;
    }
    for (const glm::dvec3& p : mesh.positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return MeshDataError::NonFinitePosition;
    }
    const auto sizeOk = [n](std::size_t size) { return size == 0 || size == n; };
    if (!sizeOk(mesh.normals.size()) || !sizeOk(mesh.uvs.size()) || !sizeOk(mesh.tangents.size()) ||
        !sizeOk(mesh.colors.size())) {
        return MeshDataError::AttributeSizeMismatch;
    }
    if (!mesh.materials.empty() && mesh.materials.size() != mesh.triangleCount()) {
        return MeshDataError::AttributeSizeMismatch;
    }
    return MeshDataError::None;
}

const char* toString(MeshDataError error) {
    switch (error) {
        case MeshDataError::None: return "ok";
        case MeshDataError::IndexCountNotMultipleOfThree: return "index count is not a multiple of 3";
        case MeshDataError::IndexOutOfRange: return "triangle index out of range";
        case MeshDataError::NonFinitePosition: return "non-finite vertex position (NaN or infinity)";
        case MeshDataError::AttributeSizeMismatch: return "attribute array size differs from the vertex count";
    }
    return "unknown";
}

namespace {

template <typename T>
void appendAttribute(std::vector<T>& into, std::size_t intoCount, const std::vector<T>& from,
                     std::size_t fromCount, const T& fallback) {
    if (into.empty() && from.empty()) return;
    if (into.empty()) into.assign(intoCount, fallback);
    if (from.empty()) {
        into.insert(into.end(), fromCount, fallback);
    } else {
        into.insert(into.end(), from.begin(), from.end());
    }
}

}  // namespace

void appendMesh(Mesh& mesh, const Mesh& other) {
    const std::size_t baseVertices = mesh.positions.size();
    const std::size_t otherVertices = other.positions.size();
    const std::size_t baseTriangles = mesh.triangleCount();
    appendAttribute(mesh.normals, baseVertices, other.normals, otherVertices, glm::vec3(0.0f));
    appendAttribute(mesh.uvs, baseVertices, other.uvs, otherVertices, glm::vec2(0.0f));
    appendAttribute(mesh.tangents, baseVertices, other.tangents, otherVertices, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    appendAttribute(mesh.colors, baseVertices, other.colors, otherVertices, glm::vec4(1.0f));
    appendAttribute(mesh.materials, baseTriangles, other.materials, other.triangleCount(), MaterialSlot::Surface);
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    mesh.indices.reserve(mesh.indices.size() + other.indices.size());
    for (std::uint32_t index : other.indices) mesh.indices.push_back(index + static_cast<std::uint32_t>(baseVertices));
}

namespace {

struct PositionKey {
    std::uint64_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};

// +0.0 and -0.0 compare equal, so they must weld: adding 0.0 turns -0.0 into +0.0.
std::uint64_t bitsOf(double value) { return std::bit_cast<std::uint64_t>(value + 0.0); }

PositionKey keyOf(const glm::dvec3& p) { return {bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)}; }

std::uint64_t hashOf(const PositionKey& k) {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (k.y + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
    h ^= (k.z + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2));
    return (h ^ (h >> 29)) * 0xBF58476D1CE4E5B9ull;
}

}  // namespace

Welding weldByPosition(const std::vector<glm::dvec3>& positions) {
    Welding welding;
    welding.canonical.resize(positions.size());
    // Open addressing, at most half full: each slot holds the first vertex
    // with a position (its key compared from `positions`), so there is no
    // node per vertex as in a node-based map.
    std::size_t slots = 16;
    while (slots < 2 * positions.size()) slots *= 2;
    constexpr std::uint32_t kEmpty = ~0u;
    std::vector<std::uint32_t> first(slots, kEmpty);
    const std::size_t mask = slots - 1;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const PositionKey key = keyOf(positions[i]);
        std::size_t slot = static_cast<std::size_t>(hashOf(key) >> 20) & mask;
        while (first[slot] != kEmpty && !(keyOf(positions[first[slot]]) == key)) slot = (slot + 1) & mask;
        if (first[slot] == kEmpty) {
            first[slot] = static_cast<std::uint32_t>(i);
            welding.canonical[i] = welding.weldedCount++;
        } else {
            welding.canonical[i] = welding.canonical[first[slot]];
        }
    }
    return welding;
}

}  // namespace freecut
