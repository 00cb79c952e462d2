#pragma once
// Constrained Delaunay triangulation in the plane (exact predicates), the one place
// freecut uses a triangulation library. Used by the caps stage.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace freecut::detail {

struct CdtInput {
    std::vector<glm::dvec2> points;                      ///< every vertex (loop vertices first, then Steiner points)
    std::vector<std::array<std::uint32_t, 2>> segments;  ///< constrained edges (indices into points); closed loops
};

/// InvalidInput: a segment index out of range, a segment from a point to itself, a non-finite
/// coordinate, or a failure inside the backend (the message carries its text).
enum class CdtStatus { Ok, DuplicatePoint, CrossingSegments, InvalidInput };

struct CdtResult {
    CdtStatus status = CdtStatus::Ok;
    std::string message;
    /// Every finite face of the triangulation of the convex hull, counter-clockwise, as indices into
    /// CdtInput::points (the triangulation never adds a vertex: on success every vertex is an input point).
    std::vector<std::array<std::uint32_t, 3>> triangles;
    /// Per triangle: how many constrained edges a path from the infinite face must cross to reach it
    /// (flood fill across unconstrained edges). Odd = inside the region the loops enclose (even-odd rule).
    std::vector<std::uint32_t> depth;
};

/// Precondition: finite coordinates. Two input points at the same position -> DuplicatePoint
/// (message says which indices); two segments that cross or overlap other than at a shared endpoint,
/// or a point lying in the interior of a segment -> CrossingSegments (CGAL would have to insert a vertex,
/// which would break watertightness upstream). Fewer than 3 points or all collinear: Ok with no triangles
/// (the segments are still checked as above). Never throws (catch CGAL exceptions).
/// A segment listed twice (either direction) overlaps itself -> CrossingSegments.
[[nodiscard]] CdtResult triangulateConstrained(const CdtInput& input);

}  // namespace freecut::detail
