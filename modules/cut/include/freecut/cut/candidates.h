#pragma once
// Stage 3: candidate triangles — an exact superset of the triangles the ruled
// surface can touch, found without testing any edge against the surface.
//
// Every generator projects to a single point along the view: parallel
// projection along r for a cylinder, central projection through the apex for
// a cone. The surface projects onto the directrix's own image, and each
// B-spline span's image lies in the convex hull of its projected Bézier
// control points (central projection keeps convex hulls while all points are
// in front of the apex). A triangle can meet the surface only if its
// projected bounding box overlaps one of those span boxes; a small BVH over
// the span boxes answers that per triangle.

#include <cstdint>
#include <vector>

#include "freecut/cut/mesh.h"
#include "freecut/cut/ruled_surface.h"

namespace freecut {

struct CandidateResult {
    std::vector<std::uint32_t> triangles;  ///< increasing triangle indices
};

/// Preconditions: checkMeshData(mesh) == None, surface.spans filled.
/// Empty mesh or surface: no candidates. Triangles partly behind a cone's
/// apex are always candidates (conservative); wholly behind, never.
[[nodiscard]] CandidateResult findCandidates(const Mesh& mesh, const RuledSurface& surface);

}  // namespace freecut
