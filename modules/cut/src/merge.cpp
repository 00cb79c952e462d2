#include "freecut/cut/merge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/validate.h"

#include "background.h"
#include "polygon_triangulate.h"
#include "position_hash.h"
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
    mesh.materials.reserve(mesh.triangleCount() + triangles);  // before filling: one allocation
    if (mesh.materials.empty()) mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    const std::size_t v = mesh.positions.size() + vertices;
    mesh.positions.reserve(v);
    if (mesh.hasNormals()) mesh.normals.reserve(v);
    if (mesh.hasUVs()) mesh.uvs.reserve(v);
    if (mesh.hasTangents()) mesh.tangents.reserve(v);
    if (mesh.hasColors()) mesh.colors.reserve(v);
    mesh.indices.reserve(mesh.indices.size() + 3 * triangles);
}

using RegionMesh = CapRegionMeshes::Region;

// Appends the region's triangles and the cap vertices they use to `mesh`, and
// their moments to `moments`; the mesh triangles made of three loop points go
// to `loopOnly` too, those with one or more to `seam`.
void appendCap(Mesh& mesh, VolumeMoments& moments, const Cap& cap, const RegionMesh& region, const CapUse& use,
               std::vector<std::uint32_t>& loopOnly, std::vector<std::uint32_t>& seam) {
    // Loop points come first in the cap's vertex pool, grid points after them.
    const std::size_t loopPoints = cap.positions.size() - cap.gridVertices;
    if (mesh.materials.empty()) mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const float sign = use.flipped ? -1.0f : 1.0f;
    const bool normals = mesh.hasNormals(), uvs = mesh.hasUVs(), tangents = mesh.hasTangents();
    for (const std::uint32_t c : region.vertices) mesh.positions.push_back(cap.positions[c]);
    if (normals) {
        for (const std::uint32_t c : region.vertices) mesh.normals.push_back(sign * cap.normals[c]);
    }
    if (uvs) {
        for (const std::uint32_t c : region.vertices) mesh.uvs.push_back(cap.uvs[c]);
    }
    if (tangents) {
        for (const std::uint32_t c : region.vertices) mesh.tangents.push_back(glm::vec4(glm::vec3(cap.tangents[c]), sign));
    }
    if (mesh.hasColors()) mesh.colors.insert(mesh.colors.end(), region.vertices.size(), glm::vec4(1.0f));
    const auto first = static_cast<std::uint32_t>(mesh.triangleCount());
    for (std::size_t i = 0; i < region.triangles.size(); ++i) {
        const auto& tri = cap.triangles[region.triangles[i]];
        const std::array<std::uint32_t, 3>& local = region.corners[i];
        const int loopCorners = (tri[0] < loopPoints) + (tri[1] < loopPoints) + (tri[2] < loopPoints);
        const auto triangle = first + static_cast<std::uint32_t>(i);
        if (loopCorners == 3) loopOnly.push_back(triangle);
        if (loopCorners >= 1) seam.push_back(triangle);
        const glm::dvec3 &pa = cap.positions[tri[0]], &pb = cap.positions[tri[1]], &pc = cap.positions[tri[2]];
        mesh.indices.push_back(base + local[0]);
        if (use.flipped) {
            mesh.indices.push_back(base + local[2]);
            mesh.indices.push_back(base + local[1]);
            moments += triangleMoments(pa, pc, pb, moments.reference);
        } else {
            mesh.indices.push_back(base + local[1]);
            mesh.indices.push_back(base + local[2]);
            moments += triangleMoments(pa, pb, pc, moments.reference);
        }
    }
    mesh.materials.insert(mesh.materials.end(), region.triangles.size(), MaterialSlot::Interior);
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

std::size_t positionHash(const glm::dvec3& p) { return static_cast<std::size_t>(detail::positionHash(p)); }

glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t) {
    const glm::dvec3& a = mesh.positions[mesh.indices[3 * t]];
    return glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - a, mesh.positions[mesh.indices[3 * t + 2]] - a);
}

struct PositionHash {
    std::size_t operator()(const glm::dvec3& p) const { return positionHash(p); }
};

// A plane of the piece's surface that cap triangles of three loop points
// lie in, with the opposite orientation: where a cut runs along a mesh face,
// the cap and the piece both fill parts of that face with triangles of loop
// points (three points fix a triangle, but a polygon of loop points has many
// triangulations, and the piece's may include the face's corners). Their
// overlap has no thickness. The piece's triangles in the plane minus the
// cap's is the face as it is after the cut: it replaces both (cancelled).
class CoplanarOverlap {
public:
    CoplanarOverlap(Mesh& mesh, std::vector<bool>& removed, const MergeOptions& options)
        : mesh_(mesh), removed_(removed), tolerance_(options.planeTolerance), degenerateArea_(options.degenerateArea) {}

    /// `cut`: the piece's re-triangulated triangles, `caps`: its cap
    /// triangles of three loop points (those not cancelled yet). Appends the
    /// new piece triangles to the mesh and to `made`; false when an overlap
    /// is not a plain subtraction (the seam check then refuses the cut).
    bool resolve(const std::vector<std::uint32_t>& cut, const std::vector<std::uint32_t>& caps,
                 std::vector<std::uint32_t>& made, std::size_t& cancelledCaps, double& cancelledArea) {
        std::unordered_map<glm::dvec3, std::vector<std::uint32_t>, PositionHash> cutAt;
        for (std::uint32_t t : cut) {
            if (removed_[t]) continue;
            for (int k = 0; k < 3; ++k) cutAt[corner(t, k)].push_back(t);
        }
        std::vector<bool> done(mesh_.triangleCount(), false);
        for (std::uint32_t c : caps) {
            if (removed_[c] || done[c]) continue;
            std::uint32_t plane = ~0u;
            for (int k = 0; k < 3 && plane == ~0u; ++k) {
                const auto it = cutAt.find(corner(c, k));
                if (it == cutAt.end()) continue;
                for (std::uint32_t t : it->second) {
                    if (!removed_[t] && inPlaneOf(c, t) && glm::dot(normal(c), normal(t)) < 0.0) {
                        plane = t;
                        break;
                    }
                }
            }
            if (plane == ~0u) continue;
            std::vector<std::uint32_t> faces, holes;
            for (std::uint32_t t : cut) {
                if (!removed_[t] && inPlaneOf(t, plane) && glm::dot(normal(t), normal(plane)) > 0.0) faces.push_back(t);
            }
            for (std::uint32_t h : caps) {
                if (!removed_[h] && !done[h] && inPlaneOf(h, plane) && glm::dot(normal(h), normal(plane)) < 0.0) {
                    holes.push_back(h);
                    done[h] = true;
                }
            }
            if (!subtract(faces, holes, plane, cutAt, made)) return false;
            cancelledCaps += holes.size();
            for (std::uint32_t h : holes) cancelledArea += triangleArea(mesh_, h);
        }
        return true;
    }

private:
    [[nodiscard]] const glm::dvec3& corner(std::uint32_t t, int k) const { return mesh_.positions[mesh_.indices[3 * t + k]]; }
    [[nodiscard]] glm::dvec3 normal(std::uint32_t t) const {
        return glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
    }
    // Every corner of a within the tolerance of b's plane.
    [[nodiscard]] bool inPlaneOf(std::uint32_t a, std::uint32_t b) const {
        const glm::dvec3 n = normal(b);
        const double length = glm::length(n);
        if (!(length > 0.0)) return false;
        for (int k = 0; k < 3; ++k) {
            if (std::abs(glm::dot(corner(a, k) - corner(b, 0), n)) > tolerance_ * length) return false;
        }
        return true;
    }

    // faces - holes as a planar chain: the directed edges left once the two
    // directions of each edge cancel bound the part of the faces the holes
    // do not cover; each of their cycles is ear-clipped into new triangles.
    bool subtract(const std::vector<std::uint32_t>& faces, const std::vector<std::uint32_t>& holes, std::uint32_t plane,
                  const std::unordered_map<glm::dvec3, std::vector<std::uint32_t>, PositionHash>& cutAt,
                  std::vector<std::uint32_t>& made) {
        std::vector<std::uint32_t> vertexOf;  // local id -> piece vertex (a surface one where the faces have it)
        std::unordered_map<glm::dvec3, int, PositionHash> idOf;
        auto id = [&](std::uint32_t t, int k) {
            const glm::dvec3& p = corner(t, k);
            const auto [it, fresh] = idOf.try_emplace(p, static_cast<int>(vertexOf.size()));
            if (fresh) {
                std::uint32_t vertex = mesh_.indices[3 * t + k];
                const auto surface = cutAt.find(p);
                if (surface != cutAt.end()) {
                    const std::uint32_t s = surface->second.front();
                    for (int j = 0; j < 3; ++j) {
                        if (corner(s, j) == p) vertex = mesh_.indices[3 * s + j];
                    }
                }
                vertexOf.push_back(vertex);
            }
            return it->second;
        };
        std::unordered_map<std::uint64_t, int> net;  // directed (a, b): uses a -> b minus uses b -> a
        auto add = [&](int a, int b) {
            if (a < b) {
                ++net[(std::uint64_t(a) << 32) | std::uint32_t(b)];
            } else {
                --net[(std::uint64_t(b) << 32) | std::uint32_t(a)];
            }
        };
        for (const std::vector<std::uint32_t>* list : {&faces, &holes}) {
            for (std::uint32_t t : *list) {
                const int a = id(t, 0), b = id(t, 1), c = id(t, 2);
                add(a, b);
                add(b, c);
                add(c, a);
            }
        }
        // The plane's frame, counter-clockwise seen from the faces' outside.
        const glm::dvec3 n = glm::normalize(normal(plane));
        const glm::dvec3 x = glm::normalize(corner(plane, 1) - corner(plane, 0));
        const glm::dvec3 y = glm::cross(n, x);
        std::vector<glm::dvec2> planar(vertexOf.size());
        for (const auto& [p, i] : idOf) planar[i] = {glm::dot(p - corner(plane, 0), x), glm::dot(p - corner(plane, 0), y)};
        std::vector<std::vector<int>> outgoing(vertexOf.size());
        std::size_t edges = 0;
        for (const auto& [key, count] : net) {
            if (count == 0) continue;
            if (count != 1 && count != -1) return false;  // the faces overlap themselves, or a hole is covered twice
            const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
            if (count > 0) {
                outgoing[a].push_back(b);
            } else {
                outgoing[b].push_back(a);
            }
            ++edges;
        }
        std::vector<std::array<int, 3>> triangles;
        std::size_t walked = 0;
        for (int start = 0; start < static_cast<int>(outgoing.size()); ++start) {
            while (!outgoing[start].empty()) {
                std::vector<int> cycle{start};
                int from = start, at = takeNext(outgoing, planar, -1, start);
                while (at != start) {
                    if (at < 0 || cycle.size() > edges) return false;
                    cycle.push_back(at);
                    const int next = takeNext(outgoing, planar, from, at);
                    from = at;
                    at = next;
                }
                walked += cycle.size();
                if (!detail::triangulatePolygon(planar, cycle, triangles)) return false;  // clockwise: a hole not inside the faces
            }
        }
        if (walked != edges) return false;
        for (const auto& tri : triangles) {
            const glm::dvec3& a = mesh_.positions[vertexOf[tri[0]]];
            const double area = 0.5 * glm::length(glm::cross(mesh_.positions[vertexOf[tri[1]]] - a, mesh_.positions[vertexOf[tri[2]]] - a));
            if (!(area >= degenerateArea_)) return false;
        }
        const MaterialSlot material = mesh_.material(plane);
        for (std::uint32_t t : faces) removed_[t] = true;
        for (std::uint32_t h : holes) removed_[h] = true;
        for (const auto& tri : triangles) {
            made.push_back(static_cast<std::uint32_t>(mesh_.triangleCount()));
            mesh_.indices.insert(mesh_.indices.end(), {vertexOf[tri[0]], vertexOf[tri[1]], vertexOf[tri[2]]});
            if (!mesh_.materials.empty()) mesh_.materials.push_back(material);
            removed_.push_back(false);
        }
        return true;
    }

    // Takes the edge out of `at` that turns most to the right coming from
    // `from` (any edge at the start), so that regions touching at a vertex
    // are walked as separate cycles.
    static int takeNext(std::vector<std::vector<int>>& outgoing, const std::vector<glm::dvec2>& planar, int from, int at) {
        std::vector<int>& out = outgoing[at];
        if (out.empty()) return -1;
        std::size_t best = 0;
        if (from >= 0 && out.size() > 1) {
            const glm::dvec2 back = planar[from] - planar[at];
            double bestAngle = 0.0;
            for (std::size_t i = 0; i < out.size(); ++i) {
                const glm::dvec2 d = planar[out[i]] - planar[at];
                double clockwise = std::atan2(d.x * back.y - d.y * back.x, glm::dot(back, d));
                if (clockwise <= 0.0) clockwise += 2.0 * std::numbers::pi;
                if (i == 0 || clockwise < bestAngle) {
                    best = i;
                    bestAngle = clockwise;
                }
            }
        }
        const int next = out[best];
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(best));
        return next;
    }

    Mesh& mesh_;
    std::vector<bool>& removed_;
    double tolerance_;
    double degenerateArea_;
};

// The loop-only cap triangles of a piece by their corners' positions: an
// open-addressing table of a few entries (twice as many slots, at least 16).
class CapTriangleTable {
public:
    CapTriangleTable(const Mesh& mesh, const std::vector<std::uint32_t>& caps) : mesh_(mesh) {
        std::size_t size = 16;
        while (size < 2 * caps.size()) size *= 2;
        slots_.assign(size, {0, kEmpty});
        std::size_t words = 16;
        while (words * 64 < 8 * 3 * caps.size()) words *= 2;  // at most an eighth of the bits set
        corners_.assign(words, 0);
        for (std::uint32_t c : caps) {
            std::size_t hash = 0;
            for (int k = 0; k < 3; ++k) {
                const std::size_t h = positionHash(corner(c, k));
                corners_[(h / 64) & (corners_.size() - 1)] |= std::uint64_t{1} << (h % 64);
                hash += h;
            }
            std::size_t slot = hash & (size - 1);
            while (slots_[slot].triangle != kEmpty) slot = (slot + 1) & (size - 1);
            slots_[slot] = {hash, c};
        }
    }

    /// The first listed cap triangle with the same three points as t, ~0u if none.
    [[nodiscard]] std::uint32_t find(std::uint32_t t) const {
        // Most of the piece's triangles have a corner that is no loop point: one bit test rules them out.
        std::size_t hash = 0;
        for (int k = 0; k < 3; ++k) {
            const std::size_t h = positionHash(corner(t, k));
            if (!((corners_[(h / 64) & (corners_.size() - 1)] >> (h % 64)) & 1u)) return kEmpty;
            hash += h;
        }
        const std::size_t mask = slots_.size() - 1;
        std::optional<TriangleKey> key;
        // Linear probing keeps the caps of one hash in the order they were listed.
        for (std::size_t slot = hash & mask; slots_[slot].triangle != kEmpty; slot = (slot + 1) & mask) {
            if (slots_[slot].hash != hash) continue;
            if (!key) key = keyOf(mesh_, t);
            if (keyOf(mesh_, slots_[slot].triangle) == *key) return slots_[slot].triangle;
        }
        return kEmpty;
    }

private:
    static constexpr std::uint32_t kEmpty = ~0u;
    struct Slot {
        std::size_t hash;  ///< the sum of its corners' positionHash: the same in any order
        std::uint32_t triangle;
    };
    [[nodiscard]] const glm::dvec3& corner(std::uint32_t t, int k) const { return mesh_.positions[mesh_.indices[3 * t + k]]; }
    const Mesh& mesh_;
    std::vector<Slot> slots_;
    std::vector<std::uint64_t> corners_;  ///< a bit per corner hash (mod the bit count) of the caps' corners
};

// Takes the `removed` triangles out of the piece without a pass over it: the
// removed ones are a few of its re-triangulated triangles (before firstCap),
// cap triangles, and none of the `made` ones (after the caps). Holes among
// the piece's own triangles are filled with the made triangles, then with
// the last of the piece's own; the made that are left and the kept caps
// follow (Piece::capTriangles are the last). Returns old -> new index for
// every triangle that moved, sorted by old index.
std::vector<std::array<std::uint32_t, 2>> removeTriangles(Mesh& mesh, const std::vector<bool>& removed, std::size_t firstCap,
                                                          const std::vector<std::uint32_t>& cut,
                                                          const std::vector<std::uint32_t>& made) {
    const bool materials = !mesh.materials.empty();
    auto copyTriangle = [&](std::size_t from, std::size_t to) {
        std::copy_n(mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * from), 3,
                    mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * to));
        if (materials) mesh.materials[to] = mesh.materials[from];
    };
    std::vector<std::uint32_t> holes;
    for (std::uint32_t t : cut) {
        if (removed[t]) holes.push_back(t);
    }
    std::sort(holes.begin(), holes.end());
    holes.erase(std::unique(holes.begin(), holes.end()), holes.end());
    std::vector<std::array<std::uint32_t, 2>> moved;
    std::size_t next = 0, nextMade = 0;
    for (; next < holes.size() && nextMade < made.size(); ++next, ++nextMade) {
        FREECUT_ASSERT(!removed[made[nextMade]], "a triangle made by the subtraction is removed");
        copyTriangle(made[nextMade], holes[next]);
        moved.push_back({made[nextMade], holes[next]});
    }
    std::size_t surfaceEnd = firstCap;
    for (std::size_t last = holes.size(); next < last;) {
        const auto top = static_cast<std::uint32_t>(surfaceEnd - 1);
        --surfaceEnd;
        if (holes[last - 1] == top) {
            --last;  // the last of the piece's own triangles is removed itself
            continue;
        }
        copyTriangle(top, holes[next]);
        moved.push_back({top, holes[next]});
        ++next;
    }
    // What follows the piece's own triangles, gathered first: it may overlap where it goes.
    const std::size_t capEnd = mesh.triangleCount() - made.size();
    std::vector<std::uint32_t> tail(made.begin() + static_cast<std::ptrdiff_t>(nextMade), made.end());
    for (std::uint32_t t : tail) FREECUT_ASSERT(!removed[t], "a triangle made by the subtraction is removed");
    for (std::size_t t = firstCap; t < capEnd; ++t) {
        if (!removed[t]) tail.push_back(static_cast<std::uint32_t>(t));
    }
    std::vector<std::uint32_t> tailIndices;
    std::vector<MaterialSlot> tailMaterials;
    tailIndices.reserve(3 * tail.size());
    for (std::uint32_t t : tail) {
        tailIndices.insert(tailIndices.end(), mesh.indices.begin() + 3 * t, mesh.indices.begin() + 3 * t + 3);
        if (materials) tailMaterials.push_back(mesh.materials[t]);
    }
    mesh.indices.resize(3 * surfaceEnd);
    mesh.indices.insert(mesh.indices.end(), tailIndices.begin(), tailIndices.end());
    if (materials) {
        mesh.materials.resize(surfaceEnd);
        mesh.materials.insert(mesh.materials.end(), tailMaterials.begin(), tailMaterials.end());
    }
    for (std::size_t i = 0; i < tail.size(); ++i) {
        if (tail[i] != surfaceEnd + i) moved.push_back({tail[i], static_cast<std::uint32_t>(surfaceEnd + i)});
    }
    std::sort(moved.begin(), moved.end());
    return moved;
}

// Removes each cap triangle that coincides with one of the piece's
// re-triangulated triangles, together with that triangle, then subtracts the
// remaining cap triangles that lie in the plane of the piece's own
// (CoplanarOverlap). Only cap triangles of three loop points
// (`loopOnlyCaps`, increasing) can: a piece triangle has no grid point.
// `seam` (indices before the removal) becomes piece.seamTriangles (after it,
// with the triangles made for the subtraction).
// The first `cutCount` seam entries are the piece's re-triangulated triangles.
void cancelCoincidentTriangles(MergedPiece& piece, std::size_t cutCount, const std::vector<std::uint32_t>& loopOnlyCaps,
                               std::vector<std::uint32_t>&& seam, const MergeOptions& options) {
    if (loopOnlyCaps.empty()) {
        piece.seamTriangles = std::move(seam);
        return;
    }
    Mesh& mesh = piece.mesh;
    const std::size_t firstCap = mesh.triangleCount() - piece.capTriangles;
    const CapTriangleTable caps(mesh, loopOnlyCaps);
    std::vector<bool> removed(mesh.triangleCount(), false);
    std::size_t cancelledCaps = 0;
    for (std::size_t i = 0; i < cutCount; ++i) {
        const std::uint32_t t = seam[i];
        const std::uint32_t c = caps.find(t);
        if (c == ~0u || removed[c]) continue;
        if (glm::dot(faceNormal(mesh, t), faceNormal(mesh, c)) >= 0.0) continue;  // not a zero-thickness pocket
        removed[t] = removed[c] = true;
        ++piece.cancelledPairs;
        ++cancelledCaps;
        piece.cancelledArea += triangleArea(mesh, t);
    }
    const std::vector<std::uint32_t> cut(seam.begin(), seam.begin() + static_cast<std::ptrdiff_t>(cutCount));
    std::vector<std::uint32_t> made;
    if (options.planeTolerance > 0.0) {
        CoplanarOverlap overlap(mesh, removed, options);
        std::size_t subtracted = 0;
        // On failure what was subtracted stays; the seam check finds the rest.
        (void)overlap.resolve(cut, loopOnlyCaps, made, subtracted, piece.cancelledArea);
        cancelledCaps += subtracted;
    }
    if (cancelledCaps == 0) {
        piece.seamTriangles = std::move(seam);
        return;
    }
    // Removed: a few of the piece's own triangles and loop-only caps (both kinds of cancellation); made: all kept.
    auto addMoments = [&](std::uint32_t t, bool reversed) {
        const glm::dvec3& a = mesh.positions[mesh.indices[3 * t]];
        const glm::dvec3& b = mesh.positions[mesh.indices[3 * t + 1]];
        const glm::dvec3& c = mesh.positions[mesh.indices[3 * t + 2]];
        piece.moments += reversed ? triangleMoments(a, c, b, piece.moments.reference)
                                  : triangleMoments(a, b, c, piece.moments.reference);
    };
    for (const std::vector<std::uint32_t>* list : {&cut, &loopOnlyCaps}) {
        for (std::uint32_t t : *list) {
            if (removed[t]) addMoments(t, true);
        }
    }
    for (std::uint32_t t : made) addMoments(t, false);
    const std::vector<std::array<std::uint32_t, 2>> moved = removeTriangles(mesh, removed, firstCap, cut, made);
    piece.capTriangles -= cancelledCaps;
    auto newIndex = [&](std::uint32_t t) {
        const auto it = std::lower_bound(moved.begin(), moved.end(), std::array<std::uint32_t, 2>{t, 0});
        return it != moved.end() && (*it)[0] == t ? (*it)[1] : t;
    };
    for (const std::vector<std::uint32_t>* list : {&seam, &made}) {
        for (std::uint32_t t : *list) {
            if (!removed[t]) piece.seamTriangles.push_back(newIndex(t));
        }
    }
}

}  // namespace

CapRegionMeshes capRegionMeshes(const Cap& cap) {
    CapRegionMeshes result;
    std::vector<RegionMesh>& regions = result.regions;
    regions.resize(cap.regions.size());
    for (std::uint32_t t = 0; t < cap.triangles.size(); ++t) regions[cap.triangleRegion[t]].triangles.push_back(t);
    std::vector<std::uint32_t> seenIn(cap.positions.size(), ~0u), localOf(cap.positions.size());
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
        RegionMesh& region = regions[r];
        region.corners.reserve(region.triangles.size());
        for (const std::uint32_t t : region.triangles) {
            std::array<std::uint32_t, 3>& local = region.corners.emplace_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t c = cap.triangles[t][k];
                if (seenIn[c] != r) {
                    seenIn[c] = r;
                    localOf[c] = static_cast<std::uint32_t>(region.vertices.size());
                    region.vertices.push_back(c);
                }
                local[k] = localOf[c];
            }
        }
    }
    return result;
}

MergeResult mergeCaps(std::vector<SplitPiece>&& pieces, const Cap& cap, std::size_t loopCount,
                      const MergeOptions& options) {
    return mergeCaps(std::move(pieces), cap, capRegionMeshes(cap), loopCount, options);
}

MergeResult mergeCaps(std::vector<SplitPiece>&& pieces, const Cap& cap, const CapRegionMeshes& prepared,
                      std::size_t loopCount, const MergeOptions& options) {
    FREECUT_ASSERT(prepared.regions.size() == cap.regions.size(), "the regions were prepared from this cap");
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
            if (plus == minus) {
                result.status = MergeStatus::SamePieceOnBothSides;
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
        if (fresh) {
            // Moved, not read: the split's tasks wrote them, likely on the other thread.
            cutTriangles[it->second] = std::move(pieces[p].cutTriangles);
            merged.mesh = std::move(pieces[p].mesh);
            merged.moments = pieces[p].moments;
        } else {
            const auto offset = static_cast<std::uint32_t>(merged.mesh.triangleCount());
            for (std::uint32_t t : pieces[p].cutTriangles) cutTriangles[it->second].push_back(offset + t);
            appendMesh(merged.mesh, pieces[p].mesh);
            merged.moments += pieces[p].moments;
        }
    }
    const std::vector<RegionMesh>& regions = prepared.regions;
    std::vector<std::array<std::size_t, 2>> extra(result.pieces.size(), {0, 0});  // vertices, triangles
    for (std::uint32_t p = 0; p < pieces.size(); ++p) {
        for (const CapUse& use : uses[p]) {
            std::array<std::size_t, 2>& room = extra[mergedOf.at(together.find(p))];
            room[0] += regions[use.region].vertices.size();
            room[1] += regions[use.region].triangles.size();
        }
    }
    for (std::size_t m = 0; m < result.pieces.size(); ++m) {
        if (extra[m][1] > 0) reserveExtra(result.pieces[m].mesh, extra[m][0], extra[m][1]);
    }
    std::vector<std::vector<std::uint32_t>> loopOnlyCaps(result.pieces.size());
    // Each seam starts with the piece's cut triangles; appendCap adds its rim caps.
    std::vector<std::size_t> cutCounts(result.pieces.size());
    for (std::size_t m = 0; m < result.pieces.size(); ++m) cutCounts[m] = cutTriangles[m].size();
    std::vector<std::vector<std::uint32_t>> seams = std::move(cutTriangles);
    std::vector<std::uint32_t> mergedIndex(pieces.size());  // found before the tasks: find() writes
    for (std::uint32_t p = 0; p < pieces.size(); ++p) mergedIndex[p] = mergedOf.at(together.find(p));
    // A merged piece's caps, in the order of its pieces and their uses, then its coincident triangles cancelled.
    // Each task works on its piece and lists moved out to its own stack and
    // back: they sit side by side with the other task's, and the appends
    // write their ends all the time (false sharing, detail::CacheLinePadded).
    auto finish = [&](std::uint32_t m) {
        MergedPiece merged = std::move(result.pieces[m]);
        std::vector<std::uint32_t> loopOnly = std::move(loopOnlyCaps[m]);
        std::vector<std::uint32_t> seam = std::move(seams[m]);
        for (std::uint32_t p = 0; p < pieces.size(); ++p) {
            if (mergedIndex[p] != m) continue;
            for (const CapUse& use : uses[p]) {
                const std::size_t before = merged.mesh.triangleCount();
                appendCap(merged.mesh, merged.moments, cap, regions[use.region], use, loopOnly, seam);
                merged.capTriangles += merged.mesh.triangleCount() - before;
            }
        }
        cancelCoincidentTriangles(merged, cutCounts[m], loopOnly, std::move(seam), options);
        if (options.checkSeams) merged.seam = checkSeam(merged.mesh, merged.seamTriangles);
        result.pieces[m] = std::move(merged);
    };
    {
        detail::TaskGroup tasks(options.parallel && result.pieces.size() > 1);
        for (std::uint32_t m = 0; m < result.pieces.size(); ++m) tasks.run([&finish, m] { finish(m); });
        tasks.wait();
    }
    // A sliver the cut shaved off flat (its faces and its cap cancelled
    // entirely) is no piece; its cancelled area stays counted (on a piece
    // that remains), so the pieces' cancelled areas still add up to the
    // surface the cut removed.
    double shavedArea = 0.0;
    for (const MergedPiece& piece : result.pieces) {
        if (piece.mesh.empty()) shavedArea += piece.cancelledArea;
    }
    std::erase_if(result.pieces, [](const MergedPiece& piece) { return piece.mesh.empty(); });
    if (!result.pieces.empty()) result.pieces.front().cancelledArea += shavedArea;
    return result;
}

}  // namespace freecut
