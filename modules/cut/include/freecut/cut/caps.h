#pragma once
// Stage 8: caps. The cut loops, mapped to the ruled surface's domain Ω by
// their points' (u, v), bound the part of the surface that lies inside the
// solid; loops nest (holes) and one cut can make many regions. That part is
// triangulated by constrained Delaunay (exact predicates) with Steiner points
// on a uniform grid, then lifted by R(u, v). Cap boundary vertices are the
// loop points themselves, so a piece plus its cap is watertight without any
// welding tolerance.
//
// Which regions are inside: the even-odd rule over the loops, checked against
// the mesh itself — at every loop segment the mesh's outward normal must point
// away from the region that is taken as inside (a majority over the loop's
// segments decides; a contradiction is a status, never a wrong cap). A loop
// lying in the mesh's faces (kFlatLoopCosine) has no vote.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "freecut/cut/cut_paths.h"
#include "freecut/cut/ruled_surface.h"

namespace freecut {

struct CapOptions {
    /// Grid samples along the longer side of the caps' bounding box in Ω
    /// (square cells in the surface's metric); 0 picks the spacing of the
    /// loop's own points, so cap triangles are about the size of the mesh's
    /// triangles near the cut. The paper shows 6 to 50.
    int resolution = 0;
    /// World units: the grid spacing used when resolution is 0. The cut sets
    /// it to the edge length of the mesh's triangles along the cut; 0 falls
    /// back to the mean spacing of the loop's own points.
    double automaticSpacing = 0.0;
    /// World units: when resolution is 0, the grid may be coarser than
    /// automaticSpacing where the cap's flat triangles still stay within this
    /// distance of the surface. A ruled surface is straight along v, so only
    /// its bending along u asks for Steiner points; a planar cut needs none.
    /// 0 keeps the grid at automaticSpacing.
    double chordTolerance = 0.0;
    /// Cap texture coordinates per world unit of (arc length along C,
    /// distance along the generator).
    double uvScale = 1.0;
    /// World units squared: a cap triangle of less area (a degenerate one)
    /// gets a Steiner point at its circumcentre in Ω, where that lies inside
    /// the cap and clear of the loops, and the cap is triangulated again. A
    /// loop that turns tightly through many close points (a cut passing
    /// next to a mesh vertex) otherwise leaves the triangulation nothing but
    /// triangles of three nearly collinear loop points there. The cut sets
    /// it to its degenerate-area threshold; 0 keeps the triangles as made.
    double degenerateArea = 0.0;
    /// World units: a cap triangle of three loop points whose middle lies
    /// farther than this from the surface at its (u, v) gets a Steiner point
    /// there (on the surface) and the cap is triangulated again. Where the
    /// loop runs along a mesh face and leaves it by a little, its region in
    /// Ω is too narrow for any grid point, and a cap of loop points alone
    /// lies flat on that face, folding onto the piece. The cut sets it to
    /// the chord tolerance on its retries (finer grids); 0 keeps the
    /// triangles as made.
    double flatTolerance = 0.0;
};

enum class CapStatus {
    Ok,
    TriangulationFailed,  ///< loops touch or cross in Ω (the triangulation would need new vertices)
    InsideMismatch,       ///< the even-odd regions disagree with the mesh's normals
    Cancelled,            ///< the mesh's side never came (CapMeshSideSource gave none): nothing built
};

/// All cap regions of one cut, as one vertex pool.
struct Cap {
    std::vector<glm::dvec2> parameters;  ///< (u, v) per cap vertex: loop points first (loop by loop), then grid points
    std::vector<glm::dvec3> positions;   ///< loop points exactly; grid points R(u, v)
    std::vector<glm::vec3> normals;      ///< unit R_u x R_v (the +N side)
    std::vector<glm::vec2> uvs;          ///< (arc length along C, distance along the generator) * uvScale
    std::vector<glm::vec4> tangents;     ///< unit R_u, w = +1 for the +N orientation
    std::vector<std::uint32_t> loopOffset;  ///< cap vertex of node 0 of each loop
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise in Ω: normal +N
    std::vector<std::uint32_t> triangleRegion;

    struct Boundary {
        std::uint32_t loop = 0;
        bool regionOnLeft = false;  ///< the region lies left of the loop's node order in Ω
    };
    struct Region {
        std::vector<Boundary> boundaries;  ///< the loops around this region (outer and holes)
    };
    std::vector<Region> regions;
    std::size_t gridVertices = 0;  ///< Steiner points used
};

struct CapResult {
    CapStatus status = CapStatus::Ok;
    std::string message;
    Cap cap;
};

/// Preconditions: loops closed, with at least 3 points each; segmentNormals[l][i]
/// is the mesh's outward normal (any length) at loop l's segment from node i
/// to node i+1 (from the split). `pieceEdges` lists edges of the pieces'
/// surfaces between two loop points (as cap vertex indices: loopOffset +
/// node): the cap flips such an edge away where it can, so that piece and
/// cap do not touch along it. No loops: Ok with an empty cap.
[[nodiscard]] CapResult buildCaps(const RuledSurface& surface, const LoopGeometry& loops,
                                  const std::vector<std::vector<glm::dvec3>>& segmentNormals,
                                  const std::vector<std::array<std::uint32_t, 2>>& pieceEdges,
                                  const CapOptions& options = {});

/// The mesh's side of the caps, as buildCaps takes it: segmentNormals and
/// pieceEdges (both null: there is none).
struct CapMeshSide {
    const std::vector<std::vector<glm::dvec3>>* segmentNormals = nullptr;
    const std::vector<std::array<std::uint32_t, 2>>* pieceEdges = nullptr;
};
/// Gives the mesh's side when the caps need it; it may block until the
/// split has made it (the cut builds its caps beside the split this way).
using CapMeshSideSource = std::function<CapMeshSide()>;

/// The same caps, with the mesh's side asked for (once, on the calling
/// thread) only after the cap vertices are placed and first triangulated,
/// which need nothing of the mesh. A side with null members: Cancelled.
[[nodiscard]] CapResult buildCaps(const RuledSurface& surface, const LoopGeometry& loops,
                                  const CapMeshSideSource& meshSide, const CapOptions& options = {});

}  // namespace freecut
