#pragma once
// Where segments in the plane cross: the stroke fit's check that its curve
// does not loop where the stroke's points do not, the split's check of a
// chord crossing itself, the caps' loops crossing each other in the domain.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace freecut::detail {

/// One proper crossing of segments i and j > i + 1 (segment i runs from
/// points[i] to points[i + 1]), at first = i + s and second = j + t with s,
/// t in (0, 1): positions along the polyline in segments. The sums are
/// doubles: one close to a segment's end can round up to the next whole
/// number, at most the segment count (the polyline's last point).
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

/// Every pair of segments without a shared end point that cross properly
/// (each segment's ends strictly on both sides of the other's line: touching
/// and collinear overlaps are no crossing), sorted by (first, second).
/// Segments are binned in square cells about `cell` wide (at least a quarter
/// of the longest segment, so none spans more than a few), and only
/// segments sharing a cell are compared: linear in the segments where they
/// do not pile up in one place.
struct SegmentCrossing {
    std::uint32_t first = 0;   ///< index into the segments
    std::uint32_t second = 0;  ///< > first
    double alongFirst = 0.0;   ///< where, as a fraction of each segment from its first point
    double alongSecond = 0.0;
    glm::dvec2 point{0.0};
};
[[nodiscard]] std::vector<SegmentCrossing> segmentCrossings(const std::vector<glm::dvec2>& points,
                                                            const std::vector<std::array<std::uint32_t, 2>>& segments,
                                                            double cell);

/// The crossings of non-adjacent segments of the polyline (segment i runs
/// from points[i] to points[i + 1]), as segmentCrossings finds them; none
/// searched where the polyline turns within a half turn.
[[nodiscard]] std::vector<PolylineCrossing> polylineCrossings(const std::vector<glm::dvec2>& points, double cell);

}  // namespace freecut::detail
