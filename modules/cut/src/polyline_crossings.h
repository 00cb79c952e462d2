#pragma once
// Where a polyline in the plane crosses itself (the stroke fit's check that
// its curve does not loop where the stroke's points do not).

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>

namespace freecut::detail {

/// One proper crossing of segments i and j > i + 1 (segment i runs from
/// points[i] to points[i + 1]), at first = i + s and second = j + t with s,
/// t in (0, 1): positions along the polyline in segments.
struct PolylineCrossing {
    double first = 0.0;
    double second = 0.0;
    glm::dvec2 point{0.0};
};

/// Whether the polyline's cumulative turning (the signed angles at its
/// inner points, summed from the start) stays within a range below pi. Such
/// a polyline cannot cross itself: a crossing closes a loop, and along a
/// loop that does not cross itself the turning is 2 pi less the loop's angle
/// at the crossing, more than pi (a crossing polyline has such a loop).
/// Strokes that run on in one general direction (a zigzag, a wave) do.
[[nodiscard]] bool turnsWithinHalfTurn(const std::vector<glm::dvec2>& points);
/// The same for the polyline through points[indices[0]], ...,
/// points[indices[count - 1]] (indices == nullptr: the first `count` points).
[[nodiscard]] bool turnsWithinHalfTurn(const glm::dvec2* points, const int* indices, std::size_t count);

/// Every pair of non-adjacent segments that cross properly (each segment's
/// ends strictly on both sides of the other's line: touching and collinear
/// overlaps are no crossing), sorted by (first, second). Segments are binned
/// in square cells about `cell` wide (at least a quarter of the longest
/// segment, so none spans more than a few), and only segments sharing a
/// cell are compared: linear in the segments for a polyline that does not
/// pile up in one place. A polyline that turns within a half turn is not
/// searched at all.
[[nodiscard]] std::vector<PolylineCrossing> polylineCrossings(const std::vector<glm::dvec2>& points, double cell);

}  // namespace freecut::detail
