#pragma once
// The whole cut: stroke -> ruled surface -> candidates -> intersections and
// cut paths -> split into pieces (caps and merge come with the caps stage).
// Each stage is also callable alone (see the stage headers); this runs them
// in order, times each one and says in a status why nothing was cut.

#include <cstddef>
#include <string>
#include <vector>

#include "freecut/cut/candidates.h"
#include "freecut/cut/caps.h"
#include "freecut/cut/cut_paths.h"
#include "freecut/cut/mesh.h"
#include "freecut/cut/ruled_surface.h"
#include "freecut/cut/split.h"
#include "freecut/cut/stroke.h"
#include "freecut/cut/tolerances.h"
#include "freecut/cut/validate.h"

namespace freecut {

enum class CutStatus {
    Cut,                     ///< at least one closed loop; pieces are in the result
    InvalidStroke,           ///< the stroke could not make a surface (see strokeStatus)
    InvalidMesh,             ///< structurally broken mesh data (indices, NaN, attribute sizes)
    EmptyMesh,               ///< no triangles
    NotClosed,               ///< the input has boundary or non-manifold edges (options.requireClosed)
    InsideOut,               ///< closed but inside out (negative volume): reverse its triangles' winding first
    MissesMesh,              ///< the surface crosses no triangle
    EndsInsideMesh,          ///< the stroke ends inside the silhouette: an open path, nothing cut
    SelfIntersectingStroke,  ///< the surface crosses itself inside a triangle
    /// A crossed triangle could not be subdivided consistently, or the caps
    /// would leave a piece that is not a closed 2-manifold (a cap folding onto
    /// the mesh where the cut runs along a face, even on finer cap grids), or
    /// a cut that does not separate the mesh (across one arm of a ring: the
    /// piece's two caps there would coincide).
    /// Every successful cut is checked for this on the seam it made
    /// (countOverusedEdges), so a Cut result never holds a broken piece.
    GeometryFailure,
    CapFailure,              ///< the cut loops could not be capped (they touch in the surface's domain)
};
[[nodiscard]] const char* toString(CutStatus status);

struct CutOptions {
    /// Max distance between the cut inside a triangle and the true surface
    /// curve, relative to the mesh's bounding-box diagonal.
    double chordTolerance = kDefaultChordToleranceRelative;
    /// Crossings this close to a vertex snap to it, relative to the diagonal.
    double snapTolerance = kSnapRelative;
    /// Refuse open or non-manifold input with NotClosed (pieces of an open
    /// mesh cannot be closed by caps). false cuts it anyway.
    bool requireClosed = true;
    /// Before refusing an input that is not closed, remove zero-volume
    /// doubled faces (repair.h); cut when that closes it (stats.repairedTriangles).
    bool repairDoubledFaces = true;
    /// Cap grid: N x N Steiner samples over the cap's (u,v) domain; 0 picks
    /// one that makes cap triangles about the size of the mesh's triangles
    /// near the cut. Used by the caps stage.
    int capResolution = 0;
    /// Cap texture coordinates per world unit (arc length along the stroke,
    /// distance along the view ray).
    double capUvScale = 1.0;
    /// Close every piece with its caps. false stops after the split and
    /// returns pieces with open cut boundaries (Piece::loops says where).
    bool caps = true;
    /// Share the cut's work with the module's helper thread (one thread for
    /// the whole process, started by the first cut that uses it and joined
    /// at exit): the candidates by subtree, the edges' crossings on large
    /// cuts, the subdivision of the crossed triangles in runs, the caps from
    /// the end of the subdivision on (beside the rest of the split), the
    /// pieces' triangles and vertices in chunks, the merge and the seam
    /// checks by piece. The helper looks for work for 200 us after its last
    /// task before it sleeps.
    /// The helper takes tasks while it is free and this thread runs the
    /// rest, so a cut never waits for a helper busy with another thread's
    /// cut. The pieces are the same bit for bit either way. Meshes under
    /// 1,024 triangles are always cut on the calling thread. false: the
    /// calling thread only (better where every core is busy).
    bool parallel = true;
    /// Benchmark only (the paper's Figure 17): intersect edges by the general
    /// Newton line–surface solve instead of PCI+LLI. Slower, may miss roots.
    bool newtonIntersection = false;
    FitOptions fit;  ///< B-spline fitting limits
};

/// Milliseconds per stage, as in the paper's Table 2.
struct StageTimings {
    double prepare = 0.0;        ///< prepareMesh when cutMesh had to do it (0 with a PreparedMesh); in total
    double ruledSurface = 0.0;
    double candidates = 0.0;
    double intersection = 0.0;
    double split = 0.0;
    double caps = 0.0;
    double merge = 0.0;
    double total = 0.0;
};

struct CutStats {
    std::size_t candidateFaces = 0;
    std::size_t candidateEdges = 0;
    std::size_t intersectionPoints = 0;   ///< distinct points on the cut loops
    std::size_t degenerateFaces = 0;      ///< created triangles below the degenerate threshold
    std::size_t splitTriangles = 0;       ///< input triangles that were subdivided
    std::size_t loops = 0;
    std::size_t capVertices = 0;          ///< grid (Steiner) points inside the caps
    std::size_t repairedTriangles = 0;    ///< doubled-face triangles removed from the input first
    StageTimings ms;
};

struct Piece {
    Mesh mesh;
    std::vector<PieceLoop> loops;   ///< open cut loops on this piece's boundary (only with options.caps = false)
    std::size_t capTriangles = 0;   ///< triangles in the Interior slot made by this cut
    /// Area of the zero-thickness triangle pairs (a piece triangle and a cap
    /// triangle on the same three loop points) removed from both (merge.h).
    double cancelledArea = 0.0;
    double volume = 0.0;            ///< signed volume (meaningful once closed)
    glm::dvec3 centroid{0.0};       ///< volume centroid
};

struct CutResult {
    CutStatus status = CutStatus::MissesMesh;
    StrokeStatus strokeStatus = StrokeStatus::Ok;
    std::vector<Piece> pieces;          ///< empty unless status == Cut
    std::vector<CutLoopNodes> loops;    ///< cut loops (node form, see cut_paths.h)
    std::vector<std::vector<glm::dvec3>> loopPoints;  ///< the same loops as world points
    std::vector<std::vector<glm::dvec2>> loopParameters;  ///< and as (u, v) on the surface
    std::vector<glm::dvec3> capPositions;     ///< every cap vertex (loop points, then grid points)
    std::vector<glm::dvec2> capParameters;    ///< and its (u, v): capPositions[i] = R(u, v) (loop points: to rounding)
    CutStats stats;
    std::string message;                ///< a human sentence for a status other than Cut
};

/// What the cutter needs to know of a mesh besides its data: computed once
/// per mesh (a game does it when the mesh is loaded or made) and valid for
/// every cut of that mesh while it is unchanged.
struct PreparedMesh {
    MeshDataError dataError = MeshDataError::None;
    Welding welding;        ///< topology by position
    BoundingBox bbox;
    bool closed = false;    ///< every edge used once in each direction (hasClosedOrientedEdges)
    double volume = 0.0;    ///< signed volume (meaningful when closed; negative: inside out)
    SplitTopology topology; ///< what every split reuses (triangles per welded vertex, patches)
    TriangleTree tree;      ///< boxes over the triangles, for the candidates
};
[[nodiscard]] PreparedMesh prepareMesh(const Mesh& mesh);

/// Cuts `mesh` along `surface`. The mesh is never modified; on any status
/// other than Cut the result holds no pieces. Empty mesh: EmptyMesh.
/// Input policies (README, "Bad input and policies"): bad data (NaN,
/// indices out of range, attribute sizes) is InvalidMesh; open or
/// non-manifold input is NotClosed unless removing doubled faces closes it
/// (options.repairDoubledFaces); a closed mesh with negative volume is
/// InsideOut; duplicate vertices are welded by position; zero-area input
/// triangles are kept; every component is cut, uncrossed ones come back as
/// pieces of their own; a stroke whose surface crosses itself inside the
/// mesh is SelfIntersectingStroke (a self-crossing outside it is harmless).
/// Precondition: `prepared` = prepareMesh(mesh).
[[nodiscard]] CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface,
                                const CutOptions& options = {});
/// Same, building the surface from a stroke first (its time is ms.ruledSurface).
[[nodiscard]] CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const Stroke& stroke,
                                const CutOptions& options = {});

/// Convenience forms that prepare the mesh first (ms.prepare).
[[nodiscard]] CutResult cutMesh(const Mesh& mesh, const RuledSurface& surface, const CutOptions& options = {});
[[nodiscard]] CutResult cutMesh(const Mesh& mesh, const Stroke& stroke, const CutOptions& options = {});

}  // namespace freecut
