#include "freecut/cut/merge.h"

#include <algorithm>
#include <array>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "freecut/cut/validate.h"

#include "union_find.h"

namespace freecut {

namespace {

constexpr std::uint32_t kNoPiece = ~0u;

// One use of a region by a piece: its triangles, oriented for that piece.
struct CapUse {
    std::uint32_t region = 0;
    bool flipped = false;  ///< normal -N (the piece lies on the +N side)
};

// The piece on each side of every loop (side 0 runs along the node order).
std::vector<std::array<std::uint32_t, 2>> piecesBySide(const std::vector<SplitPiece>& pieces, std::size_t loopCount) {
    std::vector<std::array<std::uint32_t, 2>> sides(loopCount, {kNoPiece, kNoPiece});
    for (std::uint32_t p = 0; p < pieces.size(); ++p) {
        for (const PieceLoop& loop : pieces[p].loops) sides[loop.loop][loop.side] = p;
    }
    return sides;
}

// Room for `vertices` and `triangles` more, so that appending the caps
// moves the piece's arrays at most once. Materials become explicit.
void reserveExtra(Mesh& mesh, std::size_t vertices, std::size_t triangles) {
    if (mesh.materials.empty()) mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    const std::size_t v = mesh.positions.size() + vertices;
    mesh.positions.reserve(v);
    if (mesh.hasNormals()) mesh.normals.reserve(v);
    if (mesh.hasUVs()) mesh.uvs.reserve(v);
    if (mesh.hasTangents()) mesh.tangents.reserve(v);
    if (mesh.hasColors()) mesh.colors.reserve(v);
    mesh.indices.reserve(mesh.indices.size() + 3 * triangles);
    mesh.materials.reserve(mesh.materials.size() + triangles);
}

// Distinct cap vertices of each region.
std::vector<std::size_t> regionVertexCounts(const Cap& cap, const std::vector<std::vector<std::uint32_t>>& regionTriangles) {
    std::vector<std::size_t> counts(regionTriangles.size(), 0);
    std::vector<std::uint32_t> seenIn(cap.positions.size(), ~0u);
    for (std::uint32_t r = 0; r < regionTriangles.size(); ++r) {
        for (std::uint32_t t : regionTriangles[r]) {
            for (std::uint32_t c : cap.triangles[t]) {
                if (seenIn[c] == r) continue;
                seenIn[c] = r;
                ++counts[r];
            }
        }
    }
    return counts;
}

// Appends the region's triangles (`triangles`, indices into cap.triangles)
// and the cap vertices they use to `mesh`; the mesh triangles made of three
// loop points go to `loopOnly` too, those with two or more to `seam`. `local` (one entry per cap vertex, all
// ~0u) is scratch and is left all ~0u again.
void appendCap(Mesh& mesh, const Cap& cap, const std::vector<std::uint32_t>& triangles, const CapUse& use,
               std::vector<std::uint32_t>& local, std::vector<std::uint32_t>& loopOnly, std::vector<std::uint32_t>& seam) {
    // Loop points come first in the cap's vertex pool, grid points after them.
    const std::size_t loopPoints = cap.positions.size() - cap.gridVertices;
    if (mesh.materials.empty()) mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    auto vertexOf = [&](std::uint32_t c) {
        if (local[c] != ~0u) return local[c];
        local[c] = static_cast<std::uint32_t>(mesh.positions.size());
        const float sign = use.flipped ? -1.0f : 1.0f;
        mesh.positions.push_back(cap.positions[c]);
        if (mesh.hasNormals()) mesh.normals.push_back(sign * cap.normals[c]);
        if (mesh.hasUVs()) mesh.uvs.push_back(cap.uvs[c]);
        if (mesh.hasTangents()) mesh.tangents.push_back(glm::vec4(glm::vec3(cap.tangents[c]), sign));
        if (mesh.hasColors()) mesh.colors.emplace_back(1.0f);
        return local[c];
    };
    for (std::uint32_t t : triangles) {
        const auto& tri = cap.triangles[t];
        const std::uint32_t a = vertexOf(tri[0]), b = vertexOf(tri[1]), c = vertexOf(tri[2]);
        const int loopCorners = (tri[0] < loopPoints) + (tri[1] < loopPoints) + (tri[2] < loopPoints);
        if (loopCorners == 3) loopOnly.push_back(static_cast<std::uint32_t>(mesh.triangleCount()));
        if (loopCorners >= 2) seam.push_back(static_cast<std::uint32_t>(mesh.triangleCount()));
        if (use.flipped) {
            mesh.indices.insert(mesh.indices.end(), {a, c, b});
        } else {
            mesh.indices.insert(mesh.indices.end(), {a, b, c});
        }
        mesh.materials.push_back(MaterialSlot::Interior);
    }
    for (std::uint32_t t : triangles) {
        for (std::uint32_t c : cap.triangles[t]) local[c] = ~0u;
    }
}

// Same three points, whatever the order (positions are bit-identical where they coincide).
struct TriangleKey {
    std::array<glm::dvec3, 3> corners;
    bool operator==(const TriangleKey&) const = default;
};

TriangleKey keyOf(const Mesh& mesh, std::size_t t) {
    TriangleKey key{{mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                     mesh.positions[mesh.indices[3 * t + 2]]}};
    std::sort(key.corners.begin(), key.corners.end(), [](const glm::dvec3& a, const glm::dvec3& b) {
        return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
    });
    return key;
}

struct TriangleKeyHash {
    std::size_t operator()(const TriangleKey& k) const {
        std::size_t h = 0;
        for (const glm::dvec3& p : k.corners) h = h * 31 + std::hash<double>{}(p.x) * 7 + std::hash<double>{}(p.y) * 3 + std::hash<double>{}(p.z);
        return h;
    }
};

glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t) {
    const glm::dvec3& a = mesh.positions[mesh.indices[3 * t]];
    return glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - a, mesh.positions[mesh.indices[3 * t + 2]] - a);
}

// Removes each cap triangle that coincides with one of the piece's
// re-triangulated triangles, together with that triangle. Only cap triangles
// of three loop points (`loopOnlyCaps`, increasing) can: a piece triangle
// has no grid point.
// `seam` (indices before the removal) becomes piece.seamTriangles (after it).
// The first `cutCount` seam entries are the piece's re-triangulated triangles.
void cancelCoincidentTriangles(MergedPiece& piece, std::size_t cutCount, const std::vector<std::uint32_t>& loopOnlyCaps,
                               std::vector<std::uint32_t>&& seam) {
    Mesh& mesh = piece.mesh;
    std::unordered_map<TriangleKey, std::size_t, TriangleKeyHash> caps;
    caps.reserve(loopOnlyCaps.size());
    for (std::uint32_t t : loopOnlyCaps) caps.emplace(keyOf(mesh, t), t);
    std::vector<bool> removed(mesh.triangleCount(), false);
    for (std::size_t i = 0; i < cutCount; ++i) {
        const std::uint32_t t = seam[i];
        const auto it = caps.find(keyOf(mesh, t));
        if (it == caps.end() || removed[it->second]) continue;
        if (glm::dot(faceNormal(mesh, t), faceNormal(mesh, it->second)) >= 0.0) continue;  // not a zero-thickness pocket
        removed[t] = removed[it->second] = true;
        ++piece.cancelledPairs;
        piece.cancelledArea += triangleArea(mesh, t);
    }
    if (piece.cancelledPairs == 0) {
        piece.seamTriangles = std::move(seam);
        return;
    }
    std::vector<std::uint32_t> keptIndex(mesh.triangleCount());
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        keptIndex[t] = static_cast<std::uint32_t>(kept);
        if (removed[t]) continue;
        for (int k = 0; k < 3; ++k) mesh.indices[3 * kept + k] = mesh.indices[3 * t + k];
        if (!mesh.materials.empty()) mesh.materials[kept] = mesh.materials[t];
        ++kept;
    }
    mesh.indices.resize(3 * kept);
    if (!mesh.materials.empty()) mesh.materials.resize(kept);
    piece.capTriangles -= piece.cancelledPairs;
    for (std::uint32_t t : seam) {
        if (!removed[t]) piece.seamTriangles.push_back(keptIndex[t]);
    }
}

}  // namespace

MergeResult mergeCaps(std::vector<SplitPiece>&& pieces, const Cap& cap, std::size_t loopCount) {
    MergeResult result;
    const std::vector<std::array<std::uint32_t, 2>> sides = piecesBySide(pieces, loopCount);
    detail::UnionFind together(pieces.size());
    std::vector<std::vector<CapUse>> uses(pieces.size());
    for (std::uint32_t r = 0; r < cap.regions.size(); ++r) {
        std::uint32_t plusPiece = kNoPiece, minusPiece = kNoPiece;
        for (const Cap::Boundary& boundary : cap.regions[r].boundaries) {
            // Region left of the loop: the ccw (+N) cap runs along the node
            // order like side 0, so side 0 needs it flipped and lies on +N.
            const std::uint32_t plus = sides[boundary.loop][boundary.regionOnLeft ? 0 : 1];
            const std::uint32_t minus = sides[boundary.loop][boundary.regionOnLeft ? 1 : 0];
            if (plus == kNoPiece || minus == kNoPiece) {
                result.status = MergeStatus::UnmatchedLoop;
                return result;
            }
            if (plusPiece == kNoPiece) plusPiece = plus;
            if (minusPiece == kNoPiece) minusPiece = minus;
            together.unite(plusPiece, plus);
            together.unite(minusPiece, minus);
        }
        if (plusPiece == kNoPiece) continue;
        uses[plusPiece].push_back({r, true});
        uses[minusPiece].push_back({r, false});
    }
    std::unordered_map<std::uint32_t, std::uint32_t> mergedOf;
    std::vector<std::vector<std::uint32_t>> cutTriangles;
    for (std::uint32_t p = 0; p < pieces.size(); ++p) {
        const auto [it, fresh] = mergedOf.try_emplace(together.find(p), static_cast<std::uint32_t>(result.pieces.size()));
        if (fresh) {
            result.pieces.emplace_back();
            cutTriangles.emplace_back();
        }
        MergedPiece& merged = result.pieces[it->second];
        const auto offset = static_cast<std::uint32_t>(merged.mesh.triangleCount());
        for (std::uint32_t t : pieces[p].cutTriangles) cutTriangles[it->second].push_back(offset + t);
        if (merged.mesh.positions.empty()) {
            merged.mesh = std::move(pieces[p].mesh);
        } else {
            appendMesh(merged.mesh, pieces[p].mesh);
        }
    }
    std::vector<std::vector<std::uint32_t>> regionTriangles(cap.regions.size());
    for (std::uint32_t t = 0; t < cap.triangles.size(); ++t) regionTriangles[cap.triangleRegion[t]].push_back(t);
    const std::vector<std::size_t> regionVertices = regionVertexCounts(cap, regionTriangles);
    std::vector<std::array<std::size_t, 2>> extra(result.pieces.size(), {0, 0});  // vertices, triangles
    for (std::uint32_t p = 0; p < pieces.size(); ++p) {
        for (const CapUse& use : uses[p]) {
            std::array<std::size_t, 2>& room = extra[mergedOf.at(together.find(p))];
            room[0] += regionVertices[use.region];
            room[1] += regionTriangles[use.region].size();
        }
    }
    for (std::size_t m = 0; m < result.pieces.size(); ++m) {
        if (extra[m][1] > 0) reserveExtra(result.pieces[m].mesh, extra[m][0], extra[m][1]);
    }
    std::vector<std::uint32_t> local(cap.positions.size(), ~0u);
    std::vector<std::vector<std::uint32_t>> loopOnlyCaps(result.pieces.size());
    // Each seam starts with the piece's cut triangles; appendCap adds its rim caps.
    std::vector<std::size_t> cutCounts(result.pieces.size());
    for (std::size_t m = 0; m < result.pieces.size(); ++m) cutCounts[m] = cutTriangles[m].size();
    std::vector<std::vector<std::uint32_t>> seams = std::move(cutTriangles);
    for (std::uint32_t p = 0; p < pieces.size(); ++p) {
        const std::uint32_t m = mergedOf.at(together.find(p));
        MergedPiece& merged = result.pieces[m];
        for (const CapUse& use : uses[p]) {
            const std::size_t before = merged.mesh.triangleCount();
            appendCap(merged.mesh, cap, regionTriangles[use.region], use, local, loopOnlyCaps[m], seams[m]);
            merged.capTriangles += merged.mesh.triangleCount() - before;
        }
    }
    for (std::size_t m = 0; m < result.pieces.size(); ++m) {
        cancelCoincidentTriangles(result.pieces[m], cutCounts[m], loopOnlyCaps[m], std::move(seams[m]));
    }
    return result;
}

}  // namespace freecut
