#include "polyline_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "radix_sort.h"

namespace freecut::detail {
namespace {

/// A segment's bounding box is cut into cells at most this many per axis:
/// the cell grows to a quarter of the longest segment, whatever it was asked.
constexpr double kMaxCellsPerSegmentAxis = 4.0;

double side(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
}

struct CellEntry {
    std::uint64_t cell = 0;
    std::uint32_t segment = 0;
};

}  // namespace

bool turnsWithinHalfTurn(const glm::dvec2* points, const int* indices, std::size_t count) {
    // Each segment's direction as a pseudo-angle (a monotone map of the
    // angle onto [0, 4) that adds 2 for a half turn), unwrapped from segment
    // to segment: its range is below 2 exactly where the turning's is below
    // pi, without an atan2 per point.
    const auto pseudoAngle = [](const glm::dvec2& d) {
        if (d.y >= 0.0) return d.x >= 0.0 ? d.y / (d.x + d.y) : 1.0 - d.x / (d.y - d.x);
        return d.x < 0.0 ? 2.0 - d.y / (-d.x - d.y) : 3.0 + d.x / (d.x - d.y);
    };
    double direction = 0.0, turning = 0.0, lowest = 0.0, highest = 0.0;
    bool started = false;
    for (std::size_t i = 1; i < count; ++i) {
        const glm::dvec2 d = indices != nullptr ? points[indices[i]] - points[indices[i - 1]] : points[i] - points[i - 1];
        if (d.x == 0.0 && d.y == 0.0) continue;  // no direction; the turn is counted across it
        const double next = pseudoAngle(d);
        if (started) {
            double step = next - direction;
            step -= step > 2.0 ? 4.0 : (step <= -2.0 ? -4.0 : 0.0);
            turning += step;
            lowest = std::min(lowest, turning);
            highest = std::max(highest, turning);
        }
        direction = next;
        started = true;
    }
    return highest - lowest < 2.0;
}

bool turnsWithinHalfTurn(const std::vector<glm::dvec2>& points) {
    return turnsWithinHalfTurn(points.data(), nullptr, points.size());
}

std::vector<SegmentCrossing> segmentCrossings(const std::vector<glm::dvec2>& points,
                                              const std::vector<std::array<std::uint32_t, 2>>& segments, double cell) {
    std::vector<SegmentCrossing> crossings;
    if (segments.size() < 2) return crossings;
    glm::dvec2 lo(std::numeric_limits<double>::infinity());
    double longest = 0.0;
    for (const auto& [a, b] : segments) {
        lo = glm::min(lo, glm::min(points[a], points[b]));
        longest = std::max(longest, glm::distance(points[a], points[b]));
    }
    cell = std::max(cell, longest / kMaxCellsPerSegmentAxis);
    if (!(cell > 0.0) || !std::isfinite(cell)) return crossings;
    const auto cellOf = [&](double x, double origin) { return static_cast<std::uint64_t>((x - origin) / cell); };
    std::vector<CellEntry> entries;
    entries.reserve(2 * segments.size());
    for (std::uint32_t i = 0; i < segments.size(); ++i) {
        const glm::dvec2 &p = points[segments[i][0]], &q = points[segments[i][1]];
        const glm::dvec2 a = glm::min(p, q), b = glm::max(p, q);
        for (std::uint64_t x = cellOf(a.x, lo.x); x <= cellOf(b.x, lo.x); ++x) {
            for (std::uint64_t y = cellOf(a.y, lo.y); y <= cellOf(b.y, lo.y); ++y) entries.push_back({x << 32 | y, i});
        }
    }
    std::vector<CellEntry> scratch;
    radixSort(entries, scratch, [](const CellEntry& e) { return e.cell; });
    for (std::size_t run = 0; run < entries.size();) {
        std::size_t end = run + 1;
        while (end < entries.size() && entries[end].cell == entries[run].cell) ++end;
        for (std::size_t a = run; a < end; ++a) {
            for (std::size_t b = a + 1; b < end; ++b) {
                // Stable sort: the segments of one cell are in increasing order.
                const std::uint32_t i = entries[a].segment, j = entries[b].segment;
                const auto [i0, i1] = segments[i];
                const auto [j0, j1] = segments[j];
                if (i0 == j0 || i0 == j1 || i1 == j0 || i1 == j1) continue;
                const glm::dvec2 &p = points[i0], &q = points[i1], &r = points[j0], &s = points[j1];
                const double d1 = side(p, q, r), d2 = side(p, q, s), d3 = side(r, s, p), d4 = side(r, s, q);
                if (!(d1 * d2 < 0.0 && d3 * d4 < 0.0)) continue;
                const double along = d3 / (d3 - d4);  // where pq meets rs, as a fraction of pq
                const glm::dvec2 point = p + along * (q - p);
                // Both segments are in every cell their boxes share; the
                // crossing counts in one of those, the one holding its point
                // (clamped into the shared cells against rounding).
                const glm::dvec2 shared0 = glm::max(glm::min(p, q), glm::min(r, s));
                const glm::dvec2 shared1 = glm::min(glm::max(p, q), glm::max(r, s));
                const std::uint64_t x = std::clamp(cellOf(point.x, lo.x), cellOf(shared0.x, lo.x), cellOf(shared1.x, lo.x));
                const std::uint64_t y = std::clamp(cellOf(point.y, lo.y), cellOf(shared0.y, lo.y), cellOf(shared1.y, lo.y));
                if ((x << 32 | y) != entries[run].cell) continue;
                crossings.push_back({i, j, along, d1 / (d1 - d2), point});
            }
        }
        run = end;
    }
    std::sort(crossings.begin(), crossings.end(), [](const SegmentCrossing& a, const SegmentCrossing& b) {
        return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    return crossings;
}

std::vector<PolylineCrossing> polylineCrossings(const std::vector<glm::dvec2>& points, double cell) {
    std::vector<PolylineCrossing> crossings;
    if (points.size() < 4 || turnsWithinHalfTurn(points)) return crossings;
    std::vector<std::array<std::uint32_t, 2>> segments(points.size() - 1);
    for (std::uint32_t i = 0; i < segments.size(); ++i) segments[i] = {i, i + 1};
    for (const SegmentCrossing& c : segmentCrossings(points, segments, cell)) {
        crossings.push_back({c.first + c.alongFirst, c.second + c.alongSecond, c.point});
    }
    return crossings;
}

}  // namespace freecut::detail
