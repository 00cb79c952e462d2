#pragma once
// Stage 4–6 on the mesh: edge crossings (PCI+LLI once per mesh edge), the
// cut inside each crossed triangle (following the surface, not a chord), and
// the cut loops.
//
// Per candidate triangle the crossings on its three edges are events sorted
// by the curve parameter u. Between two consecutive events the generators
// either all pass through the triangle or none do, so one inside test at the
// interval's middle decides whether that stretch of the curve cuts the
// triangle; this also handles a curve entering and leaving through the same
// edge. A stretch that reaches the curve's start or end inside a triangle
// means the stroke ends inside the silhouette: the path is open and nothing
// is cut.
//
// Tie-break rule for a vertex on the surface (written once, here): a crossing
// within kSnapRelative * diagonal of an edge's end vertex *is* that vertex;
// every triangle around the vertex sees the same vertex node, and each
// triangle's inside tests decide on their own whether the cut passes through
// its interior there.
//
// Tie-break rule for a triangle seen edge-on (its plane through the cone's
// apex, so the generators that meet it lie in its plane), written once,
// here: where the generator is inside the triangle's edges to
// kInsideRelative it counts as crossing the triangle when any corner lies in
// front of the apex. The exact intersection point of the generator with the
// plane (0 / 0 there) is never used to decide.
//
// Tie-break rule for a surface running along a mesh edge (both triangles of
// the edge see it, kInsideRelative): it cuts along the edge unless the two
// triangles' third corners lie strictly on the same side of the surface
// (beyond kInsideRelative), which is a touch that cuts nothing (a plane
// tangent along a ring of vertices). Two straight chords of the edge's two
// triangles between two crossings of that edge (the surface crossing it
// twice, within the chord tolerance) enclose nothing and are both dropped.

#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include <glm/vec3.hpp>

#include "freecut/cut/candidates.h"
#include "freecut/cut/intersect.h"
#include "freecut/cut/mesh.h"
#include "freecut/cut/ruled_surface.h"

namespace freecut {

/// A crossing on the mesh edge between welded vertices low < high; hit.t runs low -> high.
struct EdgeCrossing {
    std::uint32_t low = 0, high = 0;
    LineHit hit;
};

/// A point of a cut path: a crossing on an edge, a mesh vertex the surface
/// passes through (snapped), or a point the cut follows inside a triangle.
struct PathNode {
    enum class Kind : std::uint8_t { Edge, Vertex, Interior };
    Kind kind = Kind::Edge;
    std::uint32_t id = 0;  ///< Edge: index into crossings; Vertex: welded id; Interior: index into interior
    bool operator==(const PathNode&) const = default;
};

struct InteriorPoint {
    glm::dvec3 position{0.0};
    double u = 0.0, v = 0.0;
    std::uint32_t triangle = 0;
    glm::dvec3 barycentric{0.0};  ///< weights of the triangle's corners 0, 1, 2
};

/// The cut across one triangle: from one boundary node to another, through
/// interior points in order.
struct TriangleChord {
    std::uint32_t triangle = 0;
    PathNode start, end;
    std::uint32_t interiorBegin = 0, interiorEnd = 0;  ///< range in CutPaths::interior
};

/// A closed cut loop: nodes in order (the first is not repeated at the end).
struct CutLoopNodes {
    std::vector<PathNode> nodes;
};

enum class CutPathStatus {
    Ok,
    NoCrossing,        ///< the surface crosses no triangle
    OpenPath,          ///< the stroke ends inside the silhouette (or a path could not be closed)
};

struct CutPaths {
    CutPathStatus status = CutPathStatus::Ok;
    std::vector<EdgeCrossing> crossings;
    std::vector<InteriorPoint> interior;
    std::vector<TriangleChord> chords;        ///< grouped by triangle, triangles increasing
    std::vector<std::uint32_t> snappedVertices;  ///< welded ids the surface passes through (in the order found)
    std::vector<LineHit> snappedHits;         ///< per snapped vertex: (u, v), point = the vertex
    std::vector<CutLoopNodes> loops;
    std::size_t candidateEdges = 0;
};

struct CutPathOptions {
    double snapDistance = 0.0;     ///< world units; crossings this close to a vertex become the vertex
    double chordTolerance = 0.0;   ///< world units; max distance of the in-triangle cut from the true curve
    bool newtonReference = false;  ///< benchmark only: intersect edges by the general Newton solve, not PCI+LLI
    /// On a cylinder, leave a chord straight without sampling it when a
    /// bound on the cut's bending there (from the directrix's second
    /// derivative) says no sample could be off by the tolerance. The same
    /// points either way; false samples every chord (a reference for tests).
    bool boundStraightChords = true;
    /// Cross the candidate edges with the surface and trace the candidate
    /// triangles on both threads (the module's helper takes parts as it is
    /// free; the same paths in the same order as one pass;
    /// CutOptions::parallel). Small cuts stay on this thread.
    bool parallel = false;
};

/// The cut loops as geometry: per loop, per node, the world point (bit-identical
/// to the pieces' vertices there) and its (u, v) on the surface (for a vertex
/// the surface passes through: the parameters of the crossing that snapped to it).
struct LoopGeometry {
    std::vector<std::vector<glm::dvec3>> points;
    std::vector<std::vector<glm::dvec2>> parameters;
    [[nodiscard]] std::size_t pointCount() const;
    /// Index of each loop's node 0 when all loops' points are numbered in
    /// order, loop by loop (how the caps number their boundary vertices).
    [[nodiscard]] std::vector<std::uint32_t> offsets() const;
};
[[nodiscard]] LoopGeometry loopGeometry(const CutPaths& paths);

/// Preconditions: welding = weldByPosition(mesh.positions); surface.spans
/// filled; image = SurfaceImage(surface). Empty candidates give NoCrossing.
[[nodiscard]] CutPaths traceCutPaths(const Mesh& mesh, const Welding& welding, const CandidateResult& candidates,
                                     const RuledSurface& surface, const SurfaceImage& image,
                                     const CutPathOptions& options);

struct SplitTopology;  // split.h

/// The same paths, bit for bit, finding each candidate edge's first
/// candidate triangle (which crosses it) through the mesh's neighbours
/// instead of a table of the edges met so far, so that both threads gather
/// the edges as they cross them (options.parallel); a topology without
/// SplitTopology::simpleEdges gets the table. Precondition as above, and
/// topology = splitTopology(mesh, welding, ...) (prepareMesh's).
[[nodiscard]] CutPaths traceCutPaths(const Mesh& mesh, const Welding& welding, const SplitTopology& topology,
                                     const CandidateResult& candidates, const RuledSurface& surface,
                                     const SurfaceImage& image, const CutPathOptions& options);

}  // namespace freecut
