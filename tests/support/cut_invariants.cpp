#include "cut_invariants.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>

#include "freecut/io/stroke_io.h"

namespace freecut::test {

namespace {

/// Volumes of the pieces sum to the input's to this fraction: exact cuts
/// move no volume, so only the rounding of the volume sums themselves remains.
constexpr double kVolumeConservationRelative = 1e-9;
/// A piece's volume and centroid are carried through the split and the merge
/// as moments (merge.h): they must match a pass over its mesh to this
/// fraction of the input's volume (times its diagonal for the first moment),
/// the two sums differing only in the order of their terms.
constexpr double kCarriedMomentsRelative = 1e-9;
/// Crossings are computed on the surface; their distance from R(u, v) is rounding.
constexpr double kCrossingOnSurfaceRelative = 1e-9;
/// Snapped vertices and cap vertices may sit up to the snap distance off R(u, v) (1% for rounding).
constexpr double kSnapSlack = 1.01;

std::string pieceFailure(std::size_t p, const MeshReport& report) {
    const std::string piece = "piece " + std::to_string(p) + ": ";
    if (!report.closed) {
        return piece + "not closed (" + std::to_string(report.boundaryEdges) + " boundary, " +
               std::to_string(report.nonManifoldEdges) + " non-manifold edges)";
    }
    if (!report.manifold) return piece + std::to_string(report.nonManifoldVertices) + " non-manifold vertices";
    if (!report.oriented) return piece + std::to_string(report.misorientedEdges) + " misoriented edges";
    if (!(report.volume > 0.0)) return piece + "volume " + std::to_string(report.volume) + " not positive";
    if (report.degenerateTriangles > 0)
        return piece + std::to_string(report.degenerateTriangles) + " degenerate triangles";
    return {};
}

double maxCapDistanceToSurface(const RuledSurface& surface, const CutResult& result) {
    double worst = 0.0;
    for (std::size_t i = 0; i < result.capPositions.size(); ++i) {
        const glm::dvec2 uv = result.capParameters[i];
        worst = std::max(worst, glm::length(surface.point(uv.x, uv.y) - result.capPositions[i]));
    }
    return worst;
}

}  // namespace

std::string carriedMomentsFailure(const CutInput& input, const Piece& piece) {
    const VolumeProperties direct = volumeProperties(piece.mesh);
    const double tolerance = kCarriedMomentsRelative * std::abs(input.volume);
    if (std::abs(piece.volume - direct.volume) > tolerance) {
        return "carried volume " + std::to_string(piece.volume) + ", its mesh's " + std::to_string(direct.volume);
    }
    if (glm::length(piece.centroid - direct.centroid) * std::abs(direct.volume) > tolerance * input.diagonal) {
        return "carried centroid off its mesh's by " + std::to_string(glm::length(piece.centroid - direct.centroid));
    }
    return {};
}

CutInput cutInput(const Mesh& mesh) {
    CutInput input;
    input.mesh = &mesh;
    input.prepared = prepareMesh(mesh);
    input.volume = signedVolume(mesh);
    input.diagonal = input.prepared.bbox.diagonal();
    return input;
}

double maxLoopDistanceToSurface(const RuledSurface& surface, const CutResult& result, bool snapped) {
    double worst = 0.0;
    for (std::size_t l = 0; l < result.loopPoints.size(); ++l) {
        for (std::size_t i = 0; i < result.loopPoints[l].size(); ++i) {
            if ((result.loops[l].nodes[i].kind == PathNode::Kind::Vertex) != snapped) continue;
            const glm::dvec2 uv = result.loopParameters[l][i];
            worst = std::max(worst, glm::length(surface.point(uv.x, uv.y) - result.loopPoints[l][i]));
        }
    }
    return worst;
}

std::string solidCutFailure(const CutInput& input, const RuledSurface& surface, const CutResult& result) {
    if (result.status != CutStatus::Cut)
        return std::string("status ") + toString(result.status) + ": " + result.message;
    if (result.pieces.empty()) return "no pieces";
    double volume = 0.0;
    for (std::size_t p = 0; p < result.pieces.size(); ++p) {
        const MeshReport report = analyzeMesh(result.pieces[p].mesh);
        if (std::string failure = pieceFailure(p, report); !failure.empty()) return failure;
        if (std::string failure = carriedMomentsFailure(input, result.pieces[p]); !failure.empty()) {
            return "piece " + std::to_string(p) + ": " + failure;
        }
        volume += report.volume;
    }
    if (std::abs(volume - input.volume) > kVolumeConservationRelative * std::abs(input.volume)) {
        return "volumes sum to " + std::to_string(volume) + ", the input's is " + std::to_string(input.volume);
    }
    const double snap = kSnapSlack * kSnapRelative * input.diagonal;
    if (maxLoopDistanceToSurface(surface, result, false) > kCrossingOnSurfaceRelative * input.diagonal) {
        return "a crossing is off the surface";
    }
    if (maxLoopDistanceToSurface(surface, result, true) > snap) return "a snapped vertex is off the surface";
    if (maxCapDistanceToSurface(surface, result) > snap) return "a cap vertex is off the surface";
    return {};
}

std::filesystem::path saveStrokeFile(const Stroke& stroke, const std::filesystem::path& dir, const std::string& name) {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    const std::filesystem::path path = dir / (name + ".json");
    std::ofstream out(path);
    out << io::strokeToJson(stroke) << '\n';
    return out ? path : std::filesystem::path();
}

}  // namespace freecut::test
