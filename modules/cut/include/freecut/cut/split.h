#pragma once
// Stage 7: split. Every crossed triangle is re-triangulated so that the cut
// paths run along mesh edges; the mesh is then opened along those edges
// (each vertex on a path gets one copy per side, decided by walking the
// triangle fan around it) and taken apart into its connected components.
// Attributes are interpolated onto new vertices (normals renormalised).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "freecut/cut/cut_paths.h"
#include "freecut/cut/mesh.h"
#include "freecut/cut/validate.h"

namespace freecut {

enum class SplitStatus {
    Ok,
    SelfIntersecting,   ///< two cut paths cross inside a triangle (a self-intersecting stroke)
    TopologyFailure,    ///< a crossed triangle could not be subdivided consistently
};

/// One side of a cut loop as it appears on a piece: the piece's vertex for
/// each node of CutPaths::loops[loop], in loop order.
struct PieceLoop {
    std::uint32_t loop = 0;
    /// 0: this piece's triangles run along the loop in node order (node i to
    /// node i+1); 1: against it. The two sides of a loop are always 0 and 1.
    std::uint8_t side = 0;
    std::vector<std::uint32_t> vertices;
};

struct SplitPiece {
    Mesh mesh;
    std::vector<PieceLoop> loops;  ///< the cut loops this piece is bounded by (one entry per side it touches)
    std::vector<std::uint32_t> cutTriangles;  ///< this piece's triangles made by re-triangulating crossed ones
    /// The volume moments of `mesh`'s triangles (open: no caps yet) about
    /// SplitTopology::momentReference, the input's bounding-box centre (set
    /// as moments.reference): the sum of its clean patches' moments and its
    /// other triangles', so that no pass over the piece is needed. Adding
    /// the caps' triangles (and subtracting any removed) gives the closed
    /// piece's volume and centroid (volumeProperties(moments)).
    VolumeMoments moments;
};

/// What the caps need from the split, known once the crossed triangles are
/// re-triangulated and before the pieces are taken apart, so that a caller
/// can build the caps beside the rest of the split (splitMesh's onBoundary).
struct SplitBoundary {
    std::size_t splitTriangles = 0;  ///< input triangles that were subdivided
    /// Per loop, per segment (node i to i+1): the mesh's normal there (the
    /// side-0 triangle's, not normalised), for the caps' inside check; zero
    /// where the segment is not an edge of exactly two triangles.
    std::vector<std::vector<glm::dvec3>> loopSegmentNormals;
    /// Edges of the re-triangulated triangles that join two loop points, as
    /// (lower, higher) loop point indices, the points numbered loop by loop
    /// in node order (LoopGeometry::offsets()); increasing, each once. A
    /// point that is several nodes counts as its first.
    std::vector<std::array<std::uint32_t, 2>> loopPointEdges;
};

struct SplitResult {
    SplitStatus status = SplitStatus::Ok;
    std::vector<SplitPiece> pieces;
    std::size_t newTriangles = 0;          ///< triangles made by re-triangulating crossed ones
    std::size_t degenerateTriangles = 0;   ///< of those, below the degenerate area threshold
    SplitBoundary boundary;
};

/// Called by splitMesh on its own thread once `boundary` is complete, before
/// the pieces are separated; the reference is valid during the call only.
using SplitBoundaryCallback = std::function<void(const SplitBoundary& boundary)>;

/// What the split reuses from cut to cut of one mesh, so that a cut labels
/// its pieces with a union-find over patches and the triangles near the cut
/// instead of over every vertex: built once per mesh (prepareMesh). About 4
/// bytes per welded vertex + 38 per triangle (+1 with pinches).
struct SplitTopology {
    std::vector<std::uint32_t> aroundBegin;   ///< per welded vertex, and one past the last: offsets into `around`
    std::vector<std::uint32_t> around;        ///< the triangles using each welded vertex, increasing
    /// Per triangle, per edge k (corner k to k+1): the one other triangle on
    /// that welded edge; ~0u on a boundary, non-manifold or collapsed edge.
    std::vector<std::uint32_t> neighbours;
    /// Every welded edge (two distinct ends) has one or two triangles and no
    /// triangle has two corners welded together: then an edge without a
    /// neighbour has one triangle only, and each edge of a triangle is
    /// another edge (traceCutPaths crosses each edge from its first
    /// candidate triangle, found through `neighbours` alone).
    bool simpleEdges = false;
    /// Per triangle, bit k: corner k is a pinch, a welded vertex whose
    /// triangles are not all joined through `neighbours` across the edges at
    /// it (two sheets meeting at a point, a non-manifold edge). Empty when
    /// the mesh has none.
    std::vector<std::uint8_t> pinchedCorners;
    /// Patches: small sets of triangles joined across their edges, which a
    /// cut that does not touch them leaves together (one label each).
    std::vector<std::uint32_t> patchOf;        ///< per triangle
    std::vector<std::uint8_t> patchSlot;       ///< per triangle: its place in its patch
    /// Per entry of `around`: its triangle's patch and slot, read in order
    /// with it (the split looks up the triangles around a vertex by patch,
    /// and patchOf/patchSlot by triangle would be two scattered reads each).
    std::vector<std::uint32_t> aroundPatch;
    std::vector<std::uint8_t> aroundSlot;
    std::vector<std::uint32_t> patchBegin;     ///< per patch, and one past the last: offsets into patchTriangles
    std::vector<std::uint32_t> patchTriangles;
    /// Per stored vertex: the patch of a triangle using it, ~0u when none
    /// does. A vertex of a patch the cut leaves clean is in that patch's
    /// piece, so the split numbers the pieces' vertices without a pass over
    /// their triangles.
    std::vector<std::uint32_t> vertexPatch;
    /// Per patch: the patches it shares an edge or a pinch with (CSR, like aroundBegin/around).
    std::vector<std::uint32_t> patchNeighbourBegin;
    std::vector<std::uint32_t> patchNeighbours;
    /// Per patch (CSR by patchInnerEdgeBegin): its triangles' `neighbours`
    /// within the patch, as the two triangles' slots, each pair once (the
    /// lower slot first; none of a triangle with itself).
    std::vector<std::uint32_t> patchInnerEdgeBegin;
    std::vector<std::array<std::uint8_t, 2>> patchInnerEdges;
    /// Per patch (CSR by patchOuterEdgeBegin): its triangles' `neighbours`
    /// in other patches, in the patch's slot order.
    struct OuterEdge {
        std::uint32_t neighbourPatch;  ///< the neighbour's patch (patchOf)
        std::uint8_t neighbourSlot;    ///< the neighbour's slot there (patchSlot)
        std::uint8_t slot;             ///< this patch's triangle, by its slot
    };
    std::vector<std::uint32_t> patchOuterEdgeBegin;
    std::vector<OuterEdge> patchOuterEdges;
    /// Per patch: its triangles' volume moments about momentReference (the
    /// mesh's bounding-box centre), from which the split sums each piece's.
    glm::dvec3 momentReference{0.0};
    std::vector<VolumeMoments> patchMoments;
};
/// Preconditions: welding = weldByPosition(mesh.positions), box = boundingBox(mesh)
/// (its centre is the patches' moment reference).
[[nodiscard]] SplitTopology splitTopology(const Mesh& mesh, const Welding& welding, const BoundingBox& box);

/// Capacity reserved in each piece's arrays beyond what the split fills, so
/// that what the caller appends (cut.cpp: the caps, which run along the
/// piece's loop segments, each an edge of one or two of its re-triangulated
/// triangles) moves no array; counted per re-triangulated triangle of the
/// piece. Zero: exactly sized.
struct PieceRoom {
    double verticesPerCutTriangle = 0.0;   ///< extra vertices (positions and each attribute the input has)
    double trianglesPerCutTriangle = 0.0;  ///< extra triangles (indices and materials)
};

/// Preconditions: paths.status == Ok (loops closed), welding = weldByPosition(mesh.positions),
/// topology = splitTopology(mesh, welding, boundingBox(mesh)).
/// `degenerateArea` is the absolute area threshold (degenerateAreaThreshold()).
/// The input mesh is never modified; on failure the result holds no pieces.
/// `onBoundary`, when set, receives result.boundary as soon as it is known
/// (not at all when the subdivision fails). parallel: the crossed triangles
/// are subdivided and the pieces built by both threads, in runs and chunks
/// (the same pieces, bit for bit; CutOptions::parallel). `onSubdivisionQueued`,
/// when set, is called once the subdivision's tasks are queued and before
/// they run, so that what a caller queues then is taken after them.
[[nodiscard]] SplitResult splitMesh(const Mesh& mesh, const Welding& welding, const SplitTopology& topology,
                                    const CutPaths& paths, double degenerateArea, const PieceRoom& room = {},
                                    const SplitBoundaryCallback& onBoundary = {}, bool parallel = false,
                                    const std::function<void()>& onSubdivisionQueued = {});

}  // namespace freecut
