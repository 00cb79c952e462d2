#include "freecut/cut/cut.h"

#include <chrono>
#include <unordered_map>

#include "freecut/cut/assert.h"
#include "freecut/cut/candidates.h"
#include "freecut/cut/split.h"

namespace freecut {

const char* toString(CutStatus status) {
    switch (status) {
        case CutStatus::Cut: return "cut";
        case CutStatus::InvalidStroke: return "invalid_stroke";
        case CutStatus::InvalidMesh: return "invalid_mesh";
        case CutStatus::EmptyMesh: return "empty_mesh";
        case CutStatus::NotClosed: return "not_closed";
        case CutStatus::MissesMesh: return "misses_mesh";
        case CutStatus::EndsInsideMesh: return "ends_inside_mesh";
        case CutStatus::SelfIntersectingStroke: return "self_intersecting_stroke";
        case CutStatus::GeometryFailure: return "geometry_failure";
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

void describeLoops(const Mesh& mesh, const Welding& welding, const CutPaths& paths, CutResult& result) {
    std::vector<std::uint32_t> representative(welding.weldedCount, 0);
    for (std::uint32_t v = static_cast<std::uint32_t>(mesh.positions.size()); v-- > 0;) representative[welding.canonical[v]] = v;
    std::unordered_map<std::uint32_t, LineHit> snapped;
    for (std::size_t i = 0; i < paths.snappedVertices.size(); ++i) snapped.emplace(paths.snappedVertices[i], paths.snappedHits[i]);
    std::size_t points = 0;
    for (const CutLoopNodes& loop : paths.loops) {
        std::vector<glm::dvec3> world;
        std::vector<glm::dvec2> parameters;
        for (const PathNode& node : loop.nodes) {
            switch (node.kind) {
                case PathNode::Kind::Edge: {
                    const LineHit& hit = paths.crossings[node.id].hit;
                    world.push_back(hit.point);
                    parameters.emplace_back(hit.u, hit.v);
                    break;
                }
                case PathNode::Kind::Vertex: {
                    world.push_back(mesh.positions[representative[node.id]]);
                    const auto it = snapped.find(node.id);
                    parameters.emplace_back(it != snapped.end() ? glm::dvec2(it->second.u, it->second.v) : glm::dvec2(0.0));
                    break;
                }
                case PathNode::Kind::Interior: {
                    const InteriorPoint& p = paths.interior[node.id];
                    world.push_back(p.position);
                    parameters.emplace_back(p.u, p.v);
                    break;
                }
            }
        }
        points += world.size();
        result.loopPoints.push_back(std::move(world));
        result.loopParameters.push_back(std::move(parameters));
    }
    result.stats.intersectionPoints = points;
    result.stats.loops = paths.loops.size();
    result.loops = paths.loops;
}

}  // namespace

PreparedMesh prepareMesh(const Mesh& mesh) {
    PreparedMesh prepared;
    prepared.dataError = checkMeshData(mesh);
    if (prepared.dataError != MeshDataError::None) return prepared;
    prepared.welding = weldByPosition(mesh.positions);
    prepared.bbox = boundingBox(mesh);
    prepared.closed = hasClosedOrientedEdges(mesh, prepared.welding);
    return prepared;
}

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
        return failure(std::move(result), CutStatus::NotClosed,
                       "the mesh is not closed and consistently oriented (an edge is not used once in each direction)");
    }
    const BoundingBox& box = prepared.bbox;
    const double diagonal = box.diagonal();
    const Welding& welding = prepared.welding;
    const SurfaceImage image(surface);

    Clock::time_point stage = Clock::now();
    const CandidateResult candidates = findCandidates(mesh, image);
    result.stats.ms.candidates = millisecondsSince(stage);
    result.stats.candidateFaces = candidates.triangles.size();

    stage = Clock::now();
    CutPathOptions pathOptions;
    pathOptions.snapDistance = options.snapTolerance * diagonal;
    pathOptions.chordTolerance = options.chordTolerance * diagonal;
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
    describeLoops(mesh, welding, paths, result);

    stage = Clock::now();
    SplitResult split = splitMesh(mesh, welding, paths, degenerateAreaThreshold(box));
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
    for (SplitPiece& splitPiece : split.pieces) {
        Piece piece;
        piece.mesh = std::move(splitPiece.mesh);
        piece.loops = std::move(splitPiece.loops);
        piece.volume = signedVolume(piece.mesh);
        piece.centroid = volumeCentroid(piece.mesh);
        result.pieces.push_back(std::move(piece));
    }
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
