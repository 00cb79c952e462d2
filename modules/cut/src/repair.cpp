#include "freecut/cut/repair.h"

#include "freecut/cut/validate.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace freecut {

namespace {

struct FaceKey {
    std::array<std::uint32_t, 3> sorted;
    std::uint32_t triangle;
    bool evenRotation;  ///< the stored order is a rotation of the sorted one
    bool operator<(const FaceKey& o) const { return sorted != o.sorted ? sorted < o.sorted : triangle < o.triangle; }
};

FaceKey keyOf(const Mesh& mesh, const Welding& welding, std::uint32_t t) {
    const std::array<std::uint32_t, 3> w{welding.canonical[mesh.indices[3 * t]], welding.canonical[mesh.indices[3 * t + 1]],
                                         welding.canonical[mesh.indices[3 * t + 2]]};
    FaceKey key{w, t, true};
    std::sort(key.sorted.begin(), key.sorted.end());
    // (a, b, c) with a smallest is an even rotation iff b < c.
    const int first = static_cast<int>(std::min_element(w.begin(), w.end()) - w.begin());
    key.evenRotation = w[(first + 1) % 3] < w[(first + 2) % 3];
    return key;
}

}  // namespace

RepairResult removeDoubledFaces(const Mesh& mesh, const Welding& welding) {
    std::vector<FaceKey> keys;
    keys.reserve(mesh.triangleCount());
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) keys.push_back(keyOf(mesh, welding, t));
    std::sort(keys.begin(), keys.end());
    std::vector<bool> removed(mesh.triangleCount(), false);
    std::size_t count = 0;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const FaceKey &a = keys[i], &b = keys[i + 1];
        if (a.sorted != b.sorted || a.evenRotation == b.evenRotation) continue;
        if (i + 2 < keys.size() && keys[i + 2].sorted == a.sorted) continue;  // three or more: not a clean flap
        if (i > 0 && keys[i - 1].sorted == a.sorted) continue;
        removed[a.triangle] = removed[b.triangle] = true;
        count += 2;
    }
    RepairResult result;
    result.mesh = mesh;
    result.removedTriangles = count;
    if (count == 0) return result;
    Mesh& out = result.mesh;
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (removed[t]) continue;
        std::copy_n(mesh.indices.begin() + 3 * t, 3, out.indices.begin() + 3 * kept);
        if (!out.materials.empty()) out.materials[kept] = mesh.materials[t];
        ++kept;
    }
    out.indices.resize(3 * kept);
    if (!out.materials.empty()) out.materials.resize(kept);
    return result;
}

std::size_t repairAtLoad(Mesh& mesh) {
    const Welding welding = weldByPosition(mesh.positions);
    if (hasClosedOrientedEdges(mesh, welding)) return 0;
    RepairResult repaired = removeDoubledFaces(mesh, welding);
    if (repaired.removedTriangles == 0 || !hasClosedOrientedEdges(repaired.mesh, weldByPosition(repaired.mesh.positions))) {
        return 0;
    }
    mesh = std::move(repaired.mesh);
    return repaired.removedTriangles;
}

}  // namespace freecut
