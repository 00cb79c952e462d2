#pragma once
// Constrained Delaunay triangulation in the plane (exact predicates), freecut's own (cdt.cpp).
// Used by the caps stage; the tests compare it with CGAL's (tests/cut/oracle).

#include <array>
#include <cstdint>
#include <optional>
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
/// or a point lying in the interior of a segment -> CrossingSegments (a constrained triangulation would have to
/// insert a vertex, which would break watertightness upstream). Fewer than 3 points or all collinear: Ok with no triangles
/// (the segments are still checked as above). Never throws.
/// A segment listed twice (either direction) overlaps itself -> CrossingSegments.
[[nodiscard]] CdtResult triangulateConstrained(const CdtInput& input);

// The input checks and the messages that name the culprits, shared with the tests' CGAL oracle so
// that both say the same.

/// InvalidInput for an index past the points, a zero-length segment, a non-finite coordinate or
/// too many points; nothing when the input is well formed.
[[nodiscard]] std::optional<CdtResult> checkCdtInput(const CdtInput& input);
[[nodiscard]] CdtResult cdtFailure(CdtStatus status, const std::string& message);
/// "point i (x, y)", with every digit needed to tell two doubles apart.
[[nodiscard]] std::string describeCdtPoint(const CdtInput& input, std::uint32_t index);
/// CrossingSegments naming `segment` and the first other segment it crosses or overlaps.
[[nodiscard]] CdtResult describeCdtCrossing(const CdtInput& input, std::size_t segment);
/// CrossingSegments naming `segment` and the first point inside it.
[[nodiscard]] CdtResult describeCdtPointInsideSegment(const CdtInput& input, std::size_t segment);

}  // namespace freecut::detail
