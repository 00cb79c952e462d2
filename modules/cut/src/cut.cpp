#include "freecut/cut/cut.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/candidates.h"
#include "freecut/cut/merge.h"
#include "freecut/cut/repair.h"
#include "freecut/cut/split.h"

#include "radix_sort.h"

namespace freecut {

const char* toString(CutStatus status) {
    switch (status) {
        case CutStatus::Cut: return "cut";
        case CutStatus::InvalidStroke: return "invalid_stroke";
        case CutStatus::InvalidMesh: return "invalid_mesh";
        case CutStatus::EmptyMesh: return "empty_mesh";
        case CutStatus::NotClosed: return "not_closed";
        case CutStatus::InsideOut: return "inside_out";
        case CutStatus::MissesMesh: return "misses_mesh";
        case CutStatus::EndsInsideMesh: return "ends_inside_mesh";
        case CutStatus::SelfIntersectingStroke: return "self_intersecting_stroke";
        case CutStatus::GeometryFailure: return "geometry_failure";
        case CutStatus::CapFailure: return "cap_failure";
    }
    return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

CutResult failure(CutResult result, CutStatus status, std::string message) {
    result.status = status;
    result.pieces.clear();
    result.message = std::move(message);
    return result;
}

// The side of an equilateral triangle with the mean area of the crossed
// triangles: cap triangles come out about as large as the mesh's at the cut.
double typicalEdgeLength(const SplitResult& split) {
    if (split.splitTriangles == 0) return 0.0;
    const double meanArea = split.splitArea / double(split.splitTriangles);
    return std::sqrt(4.0 * meanArea / std::sqrt(3.0));
}

// Piece vertex -> cap vertex for a piece's loop vertices: open addressing
// over those alone (a piece has tens of thousands of vertices, its loops a
// few hundred), Fibonacci hashing into a power-of-two table at most half full.
class LoopVertexTable {
public:
    static constexpr std::uint32_t kNone = ~0u;

    LoopVertexTable(const SplitPiece& piece, const std::vector<std::uint32_t>& loopOffset) {
        std::size_t count = 0;
        for (const PieceLoop& loop : piece.loops) count += loop.vertices.size();
        int bits = 4;
        while ((std::size_t{1} << bits) < 2 * count) ++bits;
        shift_ = 64 - bits;
        keys_.assign(std::size_t{1} << bits, kNone);
        values_.resize(keys_.size());
        for (const PieceLoop& loop : piece.loops) {
            for (std::uint32_t i = 0; i < loop.vertices.size(); ++i) {
                const std::size_t slot = slotOf(loop.vertices[i]);
                if (keys_[slot] != kNone) continue;  // a vertex on two nodes keeps its first
                keys_[slot] = loop.vertices[i];
                values_[slot] = loopOffset[loop.loop] + i;
            }
        }
    }

    /// The cap vertex of a loop vertex, kNone for any other vertex.
    [[nodiscard]] std::uint32_t find(std::uint32_t vertex) const {
        const std::size_t slot = slotOf(vertex);
        return keys_[slot] == kNone ? kNone : values_[slot];
    }

private:
    // The key's slot, or the empty slot where it would go.
    [[nodiscard]] std::size_t slotOf(std::uint32_t vertex) const {
        const std::size_t mask = keys_.size() - 1;
        std::size_t slot = static_cast<std::size_t>((vertex * 0x9e3779b97f4a7c15ULL) >> shift_);
        while (keys_[slot] != kNone && keys_[slot] != vertex) slot = (slot + 1) & mask;
        return slot;
    }

    int shift_ = 60;
    std::vector<std::uint32_t> keys_;
    std::vector<std::uint32_t> values_;
};

// Edges of the pieces' re-triangulated triangles that join two loop points
// which are not neighbours on a loop, as cap vertex indices (loop by loop).
std::vector<std::array<std::uint32_t, 2>> edgesBetweenLoopPoints(const SplitResult& split, const LoopGeometry& loops) {
    const std::vector<std::uint32_t> loopOffset = loops.offsets();
    std::vector<std::array<std::uint32_t, 2>> edges;
    for (const SplitPiece& piece : split.pieces) {
        const LoopVertexTable capIndex(piece, loopOffset);
        for (std::uint32_t t : piece.cutTriangles) {
            const std::array<std::uint32_t, 3> cap{capIndex.find(piece.mesh.indices[3 * t]),
                                                   capIndex.find(piece.mesh.indices[3 * t + 1]),
                                                   capIndex.find(piece.mesh.indices[3 * t + 2])};
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = cap[k], b = cap[(k + 1) % 3];
                if (a == LoopVertexTable::kNone || b == LoopVertexTable::kNone) continue;
                edges.push_back({std::min(a, b), std::max(a, b)});
            }
        }
    }
    // By (lower, higher) cap vertex: a radix sort, the keys sharing their upper bytes.
    std::vector<std::array<std::uint32_t, 2>> scratch;
    detail::radixSort(edges, scratch, [](const std::array<std::uint32_t, 2>& e) {
        return (std::uint64_t{e[0]} << 32) | e[1];
    });
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

// Every cap triangle is created twice, once for the piece on each side.
std::size_t countDegenerateCapTriangles(const Cap& cap, double threshold) {
    std::size_t count = 0;
    for (const auto& tri : cap.triangles) {
        const glm::dvec3& a = cap.positions[tri[0]];
        if (0.5 * glm::length(glm::cross(cap.positions[tri[1]] - a, cap.positions[tri[2]] - a)) < threshold) count += 2;
    }
    return count;
}

}  // namespace

namespace {

// hasClosedOrientedEdges read off the split topology: every edge has exactly
// one other triangle (a neighbour; none on a boundary, a collapsed or a
// non-manifold edge) and that triangle runs along it the other way.
bool closedAndOriented(const Mesh& mesh, const Welding& welding, const SplitTopology& topology) {
    if (mesh.empty()) return false;
    auto corner = [&](std::size_t t, int k) { return welding.canonical[mesh.indices[3 * t + k]]; };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = topology.neighbours[3 * t + k];
            if (n == ~0u) return false;
            const std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
            bool reversed = false;
            for (int j = 0; j < 3; ++j) reversed = reversed || (corner(n, j) == b && corner(n, (j + 1) % 3) == a);
            if (!reversed) return false;
        }
    }
    return true;
}

}  // namespace

PreparedMesh prepareMesh(const Mesh& mesh) {
    PreparedMesh prepared;
    prepared.dataError = checkMeshData(mesh);
    if (prepared.dataError != MeshDataError::None) return prepared;
    prepared.welding = weldByPosition(mesh.positions);
    prepared.bbox = boundingBox(mesh);
    prepared.topology = splitTopology(mesh, prepared.welding, prepared.bbox);
    prepared.closed = closedAndOriented(mesh, prepared.welding, prepared.topology);
    // The patches' moments cover every triangle once: their sum is the mesh's (no second pass).
    VolumeMoments moments{0.0, glm::dvec3(0.0), prepared.topology.momentReference};
    for (const VolumeMoments& patch : prepared.topology.patchMoments) moments += patch;
    prepared.volume = moments.volume;
    prepared.tree = buildTriangleTree(mesh, prepared.topology.patchBegin, prepared.topology.patchTriangles);
    return prepared;
}

namespace {

/// Tries of the caps stage, each with a cap grid twice as fine as the last.
constexpr int kCapAttempts = 3;
/// Per grid, first a plain merge, then one that subtracts the cap triangles
/// lying in a face's plane from the face (merge.h): that subtraction is only
/// needed where the cut runs along a face, and it can pinch a piece where
/// the plain merge leaves a valid one.
constexpr int kMergeTries = 2;
/// A closed piece whose volume is below this fraction of the diagonal cubed
/// may be a zero-thickness double layer (rounding leaves ~1e-16 relative)...
constexpr double kMinPieceVolumeRelative = 1e-14;
/// ...which it is when its volume is also below this fraction of diagonal x
/// its area: rounding leaves ~1e-16 of that, while a real chip of size s
/// (volume ~ s * area) passes for s down to ~1e-12 of the diagonal (soak
/// seed 67511 on the UV sphere cuts off a chip 2e-5 of the diagonal across).
constexpr double kMinPieceThicknessRelative = 1e-12;

/// Room the split leaves in each piece for its caps, per re-triangulated
/// triangle of the piece (the merge appends the caps, so they move no
/// array). On the bench meshes a piece's caps need 0.77-1.31 vertices and
/// 0.9-1.94 triangles per re-triangulated triangle (caps of n loop points
/// and g grid points: n + g vertices, about n + 2g triangles). A larger cap
/// costs the one copy of the piece's arrays every cap cost before; more room
/// would raise every cut's peak memory (knot: 2.45x the mesh before, 2.81x
/// with 2 and 3).
constexpr double kCapVerticesPerCutTriangle = 1.5;
constexpr double kCapTrianglesPerCutTriangle = 2.0;

enum class SeamOutcome { Closed, Open, Failed };

/// The caps at grid level `level` (each level's grid twice as fine as the
/// last) and their statistics; the merge tries of one level share them.
CapResult capsAtLevel(const RuledSurface& surface, const LoopGeometry& loops, const SplitResult& split,
                      const BoundingBox& box, const CutOptions& options, int level, CutResult& result) {
    const Clock::time_point stage = Clock::now();
    CapOptions capOptions;
    const double finer = std::ldexp(1.0, -level);
    capOptions.resolution = options.capResolution > 0 ? (options.capResolution << level) : 0;
    capOptions.uvScale = options.capUvScale;
    capOptions.automaticSpacing = typicalEdgeLength(split) * finer;
    // The bending spacing grows as the square root of the tolerance: a
    // quarter of it halves the spacing on a retry, as for automaticSpacing.
    capOptions.chordTolerance = options.chordTolerance * box.diagonal() * finer * finer;
    capOptions.degenerateArea = degenerateAreaThreshold(box);
    CapResult caps = buildCaps(surface, loops, split.loopSegmentNormals, edgesBetweenLoopPoints(split, loops), capOptions);
    result.stats.ms.caps += millisecondsSince(stage);
    if (caps.status == CapStatus::Ok) {
        result.stats.capVertices = caps.cap.gridVertices;
        result.capPositions = caps.cap.positions;
        result.capParameters = caps.cap.parameters;
        result.stats.degenerateFaces =
            split.degenerateTriangles + countDegenerateCapTriangles(caps.cap, degenerateAreaThreshold(box));
    }
    return caps;
}

/// The merge of one try; fills result.pieces (with volumes). Open: a piece
/// has an over-used seam edge or no volume (try again: subtracting coplanar
/// caps, or a finer grid). Failed: result holds the failure status already.
SeamOutcome mergeAndCheck(const Cap& cap, SplitResult& split, std::size_t loopCount, const BoundingBox& box,
                          bool subtractCoplanar, CutResult& result) {
    MergeOptions mergeOptions;
    if (subtractCoplanar) mergeOptions.planeTolerance = kCoplanarRelative * box.diagonal();
    mergeOptions.degenerateArea = degenerateAreaThreshold(box);
    const Clock::time_point stage = Clock::now();
    MergeResult merged = mergeCaps(std::move(split.pieces), cap, loopCount, mergeOptions);
    result.stats.ms.merge += millisecondsSince(stage);
    if (merged.status == MergeStatus::SamePieceOnBothSides) {
        result = failure(std::move(result), CutStatus::GeometryFailure,
                         "the cut does not separate the mesh (it crosses one arm of a ring): the piece would touch "
                         "itself along the cut; nothing was cut");
        return SeamOutcome::Failed;
    }
    if (merged.status != MergeStatus::Ok) {
        result = failure(std::move(result), CutStatus::CapFailure, "a cap region has no piece on one side");
        return SeamOutcome::Failed;
    }
    const double diagonal = box.diagonal();
    const double minVolume = kMinPieceVolumeRelative * diagonal * diagonal * diagonal;
    bool closed = true;
    for (MergedPiece& mergedPiece : merged.pieces) {
        const std::vector<std::uint32_t> seam = std::move(mergedPiece.seamTriangles);
        Piece piece;
        piece.mesh = std::move(mergedPiece.mesh);
        piece.capTriangles = mergedPiece.capTriangles;
        piece.cancelledArea = mergedPiece.cancelledArea;
        // Carried through the split and the merge: no pass over the piece.
        const VolumeProperties properties = volumeProperties(mergedPiece.moments);
        piece.volume = properties.volume;
        piece.centroid = properties.centroid;
        const bool solid = piece.volume > minVolume ||
                           piece.volume > kMinPieceThicknessRelative * diagonal * surfaceArea(piece.mesh);
        closed = closed && solid && checkSeam(piece.mesh, seam).clean();
        result.pieces.push_back(std::move(piece));
    }
    return closed ? SeamOutcome::Closed : SeamOutcome::Open;
}

}  // namespace

CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface,
                  const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    CutResult result;
    if (prepared.dataError != MeshDataError::None) {
        return failure(std::move(result), CutStatus::InvalidMesh, toString(prepared.dataError));
    }
    FREECUT_ASSERT(prepared.welding.canonical.size() == mesh.positions.size(), "prepared for another mesh");
    if (mesh.empty()) return failure(std::move(result), CutStatus::EmptyMesh, "the mesh has no triangles");
    if (options.requireClosed && !prepared.closed) {
        if (options.repairDoubledFaces) {
            RepairResult repaired = removeDoubledFaces(mesh, prepared.welding);
            const PreparedMesh again = prepareMesh(repaired.mesh);
            if (repaired.removedTriangles > 0 && again.closed) {
                CutResult cut = cutMesh(repaired.mesh, again, surface, options);
                cut.stats.repairedTriangles = repaired.removedTriangles;
                return cut;
            }
        }
        return failure(std::move(result), CutStatus::NotClosed,
                       "the mesh is not closed and consistently oriented (an edge is not used once in each direction)");
    }
    if (prepared.closed && prepared.volume < 0.0) {
        return failure(std::move(result), CutStatus::InsideOut,
                       "the mesh is inside out (negative volume): its triangles are wound clockwise seen from outside");
    }
    const BoundingBox& box = prepared.bbox;
    const double diagonal = box.diagonal();
    const Welding& welding = prepared.welding;
    const SurfaceImage image(surface);

    Clock::time_point stage = Clock::now();
    const CandidateResult candidates = findCandidates(mesh, image, prepared.tree);
    result.stats.ms.candidates = millisecondsSince(stage);
    result.stats.candidateFaces = candidates.triangles.size();

    stage = Clock::now();
    CutPathOptions pathOptions;
    pathOptions.snapDistance = options.snapTolerance * diagonal;
    pathOptions.chordTolerance = options.chordTolerance * diagonal;
    pathOptions.newtonReference = options.newtonIntersection;
    const CutPaths paths = traceCutPaths(mesh, welding, candidates, surface, image, pathOptions);
    result.stats.ms.intersection = millisecondsSince(stage);
    result.stats.candidateEdges = paths.candidateEdges;
    switch (paths.status) {
        case CutPathStatus::Ok: break;
        case CutPathStatus::NoCrossing:
            return failure(std::move(result), CutStatus::MissesMesh, "the stroke's surface does not cross the mesh");
        case CutPathStatus::OpenPath:
            return failure(std::move(result), CutStatus::EndsInsideMesh,
                           "the stroke ends inside the mesh's silhouette, so its cut is not closed");
    }
    LoopGeometry loops = loopGeometry(paths);
    result.stats.intersectionPoints = loops.pointCount();
    result.stats.loops = paths.loops.size();
    result.loops = paths.loops;

    stage = Clock::now();
    PieceRoom room;
    if (options.caps) room = {kCapVerticesPerCutTriangle, kCapTrianglesPerCutTriangle};
    SplitResult split = splitMesh(mesh, welding, prepared.topology, paths, degenerateAreaThreshold(box), room);
    result.stats.ms.split = millisecondsSince(stage);
    if (split.status == SplitStatus::SelfIntersecting) {
        return failure(std::move(result), CutStatus::SelfIntersectingStroke,
                       "the stroke crosses itself over the mesh; draw it without a loop");
    }
    if (split.status != SplitStatus::Ok) {
        return failure(std::move(result), CutStatus::GeometryFailure, "a crossed triangle could not be subdivided");
    }
    result.stats.degenerateFaces = split.degenerateTriangles;
    result.stats.splitTriangles = split.splitTriangles;
    if (options.caps) {
        // A cap grid can fold onto a face where the loop runs along it; a
        // finer grid separates them. The split is redone for each try (the
        // merge consumes its pieces), the caps once per grid (both merge
        // tries use them); only a failed try costs anything.
        CapResult caps;
        for (int attempt = 0;; ++attempt) {
            if (attempt > 0) split = splitMesh(mesh, welding, prepared.topology, paths, degenerateAreaThreshold(box), room);
            if (attempt % kMergeTries == 0) {
                caps = capsAtLevel(surface, loops, split, box, options, attempt / kMergeTries, result);
                if (caps.status != CapStatus::Ok) return failure(std::move(result), CutStatus::CapFailure, caps.message);
            }
            const SeamOutcome outcome =
                mergeAndCheck(caps.cap, split, paths.loops.size(), box, attempt % kMergeTries == 1, result);
            if (outcome == SeamOutcome::Closed) break;
            if (outcome == SeamOutcome::Failed) return result;
            if (attempt + 1 == kCapAttempts * kMergeTries) {
                return failure(std::move(result), CutStatus::GeometryFailure,
                               "the caps would leave a piece that is not a closed 2-manifold (a cap folds onto the "
                               "mesh where the cut runs along a face); nothing was cut");
            }
            result.pieces.clear();
        }
    } else {
        for (SplitPiece& splitPiece : split.pieces) {
            Piece piece;
            piece.mesh = std::move(splitPiece.mesh);
            piece.loops = std::move(splitPiece.loops);
            result.pieces.push_back(std::move(piece));
        }
        for (Piece& piece : result.pieces) {
            const VolumeProperties properties = volumeProperties(piece.mesh);  // an open piece: its own box's reference
            piece.volume = properties.volume;
            piece.centroid = properties.centroid;
        }
    }
    result.loopPoints = std::move(loops.points);
    result.loopParameters = std::move(loops.parameters);
    result.status = CutStatus::Cut;
    result.stats.ms.total = millisecondsSince(start);
    return result;
}

CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const Stroke& stroke, const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    const StrokeSurfaceResult surface = buildRuledSurface(stroke, options.fit);
    const double surfaceMs = millisecondsSince(start);
    if (surface.status != StrokeStatus::Ok) {
        CutResult result;
        result.strokeStatus = surface.status;
        result.stats.ms.ruledSurface = surfaceMs;
        return failure(std::move(result), CutStatus::InvalidStroke, toString(surface.status));
    }
    CutResult result = cutMesh(mesh, prepared, surface.surface, options);
    result.stats.ms.ruledSurface = surfaceMs;
    result.stats.ms.total += surfaceMs;
    return result;
}

namespace {

template <typename Surface>
CutResult prepareAndCut(const Mesh& mesh, const Surface& surface, const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    const PreparedMesh prepared = prepareMesh(mesh);
    const double prepareMs = millisecondsSince(start);
    CutResult result = cutMesh(mesh, prepared, surface, options);
    result.stats.ms.prepare = prepareMs;
    result.stats.ms.total += prepareMs;
    return result;
}

}  // namespace

CutResult cutMesh(const Mesh& mesh, const RuledSurface& surface, const CutOptions& options) {
    return prepareAndCut(mesh, surface, options);
}

CutResult cutMesh(const Mesh& mesh, const Stroke& stroke, const CutOptions& options) {
    return prepareAndCut(mesh, stroke, options);
}

}  // namespace freecut
