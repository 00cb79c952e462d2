#pragma once
// Stage 9: merge. Each cap region is attached to the piece on each side of
// it, oriented outward for that piece: the cap's triangles run along each
// loop opposite to the piece's own triangles there, so the region is flipped
// for one side and kept for the other. Pieces that meet one region from the
// same side (a cut through a hollow shell: outer and inner wall) become one
// piece. The cap triangles go in the Interior material slot. A cap triangle
// that coincides with one of the piece's own (same three points, opposite
// orientation) cancels with it; cap triangles that lie in the plane of the
// piece's face, overlapping it, can be subtracted from it (MergeOptions).

#include <array>
#include <cstdint>
#include <vector>

#include "freecut/cut/caps.h"
#include "freecut/cut/split.h"
#include "freecut/cut/validate.h"

namespace freecut {

struct MergedPiece {
    Mesh mesh;
    std::size_t capTriangles = 0;
    /// A triangle of three cut-loop points can be both a piece triangle and a
    /// cap triangle (three points fix a triangle): such a pair has no
    /// thickness and is removed from both. Counted here, with its area.
    std::size_t cancelledPairs = 0;
    double cancelledArea = 0.0;
    /// The seam this cut made: the piece's re-triangulated (split) triangles
    /// and its cap triangles with a loop-point corner. Every triangle on an
    /// edge with a new (loop) endpoint, and every triangle around a loop
    /// point, is one of them, so checkSeam (validate.h) over them finds every
    /// edge the cut made non-manifold and every point where the piece touches
    /// itself; cut.cpp checks it (MergeOptions::checkSeams).
    std::vector<std::uint32_t> seamTriangles;
    /// checkSeam(mesh, seamTriangles), made in the piece's own task when
    /// MergeOptions::checkSeams is set (else all zero).
    SeamReport seam;
    /// The volume moments of `mesh` about SplitPiece::moments.reference,
    /// carried through the merge without a pass over the piece: its split
    /// pieces' moments, plus its cap triangles', minus those of the
    /// triangles cancelled or subtracted, plus those of the triangles the
    /// subtraction made. Closed: volumeProperties(moments) is the piece's
    /// volume and centroid.
    VolumeMoments moments;
};

enum class MergeStatus {
    Ok,
    UnmatchedLoop,   ///< a loop bounds a cap region but has no piece on one of its sides
    /// One piece on both sides of a loop (a cut across one arm of a ring):
    /// its two caps would coincide, the piece touching itself along them.
    SamePieceOnBothSides,
};

struct MergeResult {
    MergeStatus status = MergeStatus::Ok;
    std::vector<MergedPiece> pieces;
};

struct MergeOptions {
    /// World units, 0: off. Cap triangles of three loop points whose corners
    /// are this close to the plane of one of the piece's re-triangulated
    /// triangles, facing the other way, overlap the piece's face (the cut
    /// runs along it): they are subtracted from the face and both replaced by
    /// a triangulation of what remains (cut.cpp: kCoplanarRelative x diagonal).
    double planeTolerance = 0.0;
    /// World units squared: a subtraction that would make a triangle smaller
    /// than this is not done (cut.cpp: degenerateAreaThreshold).
    double degenerateArea = 0.0;
    /// Each merged piece takes its caps in a task of its own, on both
    /// threads (the same pieces; CutOptions::parallel).
    bool parallel = false;
    /// Check each merged piece's seam (MergedPiece::seam) in its task, as
    /// soon as it is merged.
    bool checkSeams = false;
};

/// The cap's regions as the merge appends them (each region's vertices in
/// the order its triangles first use them): made by the merge itself, or
/// beforehand by whoever holds the cap (cut.cpp: on the caps' thread,
/// beside the split) to take them off the merge's path.
struct CapRegionMeshes {
    struct Region {
        std::vector<std::uint32_t> triangles;               ///< indices into cap.triangles, increasing
        std::vector<std::uint32_t> vertices;                ///< cap vertex ids
        std::vector<std::array<std::uint32_t, 3>> corners;  ///< per triangle: its corners in `vertices`
    };
    std::vector<Region> regions;  ///< one per Cap::regions entry
};
[[nodiscard]] CapRegionMeshes capRegionMeshes(const Cap& cap);

/// Preconditions: `cap` was built from the loops `pieces` refer to. Pieces
/// are consumed. No cap regions: the pieces come back unchanged. Pieces left
/// with no triangles (a flat sliver whose faces and cap cancel) are dropped.
[[nodiscard]] MergeResult mergeCaps(std::vector<SplitPiece>&& pieces, const Cap& cap, std::size_t loopCount,
                                    const MergeOptions& options = {});
/// The same with the cap's regions prepared (capRegionMeshes(cap)).
[[nodiscard]] MergeResult mergeCaps(std::vector<SplitPiece>&& pieces, const Cap& cap, const CapRegionMeshes& regions,
                                    std::size_t loopCount, const MergeOptions& options = {});

}  // namespace freecut
