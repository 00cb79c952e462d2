// freecut's constrained Delaunay triangulation (cdt.h). Points go in one at a time (Bowyer-Watson:
// remove the triangles whose circumcircle holds the point strictly, fan the hole from it), in rounds
// along a Hilbert curve so that each is located by a short visibility walk from the previous point's
// triangle. The outside of the convex hull is tiled by ghost triangles (a hull edge and a vertex at
// infinity), so a point beyond the hull needs no special case. Segments that are edges already are
// only marked; each other segment removes the triangles it crosses and the two holes beside it are
// retriangulated (Anglada's pseudo-polygon recursion). Every decision is an exact predicate (exact_predicates.h), so
// the result is a valid constrained Delaunay triangulation whatever the rounding; a cocircular four
// (incircle == 0, frequent on the Steiner grid) never flips, which keeps the output deterministic.

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

#include <glm/common.hpp>

#include "cdt.h"
#include "freecut/cut/assert.h"
#include "exact_predicates.h"
#include "radix_sort.h"

namespace freecut::detail {
namespace {

using Index = std::uint32_t;
using Side = int;

/// Vertex index of the point at infinity every ghost triangle has (always as its third vertex).
constexpr Index kInfinite = std::numeric_limits<Index>::max();
/// Depth of a triangle the flood fill has not reached yet.
constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();
/// The Hilbert curve's grid has at least as many cells as points (fewer levels, fewer shared cells
/// than points) and at most 2^16 per side, so that a key fits 32 bits.
constexpr int kMaxHilbertLevels = 16;
/// Insertion goes in rounds over the Hilbert order (a deterministic BRIO): first every step-th point,
/// with at most kCoarsestRound points in that round, then each round kRoundRatio times denser. A loop
/// inserted along itself meets near-cocircular neighbours all the way (a smooth curve's points), so its
/// cavities grow; coarse points first keep them small. Both measured on the freeform caps
/// (bunny-8k, armadillo, dragon-100k: 4 beats 2 and 8 by 1-7%; 16 to 256 points first, within 1%).
constexpr std::size_t kCoarsestRound = 64;
constexpr std::size_t kRoundRatio = 4;
static_assert((kRoundRatio & (kRoundRatio - 1)) == 0, "the rounds' steps are powers of two (masked, not divided)");
/// Enough digits to tell apart any two distinct doubles in a message.
constexpr int kMessageDigits = std::numeric_limits<double>::max_digits10;

constexpr Side next(Side s) {
    return s == 2 ? 0 : s + 1;
}
constexpr Side prev(Side s) {
    return s == 0 ? 2 : s - 1;
}

/// A triangle's side as one index: 4 t + s (the low two bits the side, so that a link names the
/// side it comes back through and nothing searches for it).
using Link = std::uint32_t;
constexpr Link link(Index t, Side s) {
    return (t << 2) | static_cast<Link>(s);
}
constexpr Index linkedTriangle(Link l) {
    return l >> 2;
}
constexpr Side linkedSide(Link l) {
    return static_cast<Side>(l & 3U);
}
/// Links address 2^30 triangles; a triangulation of n points has 2n - 2 with the ghosts.
constexpr std::size_t kMaxPoints = std::size_t{1} << 29;

/// Counter-clockwise vertices; across[s] is the neighbour's side across the edge opposite vertex[s],
/// that is the edge (vertex[s + 1], vertex[s + 2]).
struct Triangle {
    std::array<Index, 3> vertex;
    std::array<Link, 3> across;
};

// ---------------------------------------------------------------------------------------------
// Messages that name the culprits.

}  // namespace

CdtResult cdtFailure(CdtStatus status, const std::string& message) {
    CdtResult result;
    result.status = status;
    result.message = message;
    return result;
}

std::string describeCdtPoint(const CdtInput& input, std::uint32_t index) {
    std::ostringstream text;
    text.precision(kMessageDigits);
    text << "point " << index << " (" << input.points[index].x << ", " << input.points[index].y << ")";
    return text.str();
}

namespace {

std::string describeSegment(const CdtInput& input, std::size_t segment) {
    const auto [a, b] = input.segments[segment];
    return "segment " + std::to_string(segment) + " (points " + std::to_string(a) + "-" + std::to_string(b) + ")";
}

CdtResult duplicateFailure(const CdtInput& input, Index first, Index second) {
    return cdtFailure(CdtStatus::DuplicatePoint, "points " + std::to_string(std::min(first, second)) + " and " +
                                                  std::to_string(std::max(first, second)) +
                                                  " are at the same position: " + describeCdtPoint(input, second));
}

/// Lexicographic order, which on a line is the order along it (exact: no arithmetic).
bool lexicographicLess(const glm::dvec2& p, const glm::dvec2& q) {
    return p.x < q.x || (p.x == q.x && p.y < q.y);
}

/// p strictly between a and b, given the three collinear.
bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& p, const glm::dvec2& b) {
    return lexicographicLess(a, b) ? lexicographicLess(a, p) && lexicographicLess(p, b)
                                   : lexicographicLess(b, p) && lexicographicLess(p, a);
}

bool liesInsideSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    return orient2d(a, b, p) == 0 && strictlyBetween(a, p, b);
}

/// p on the closed segment a-b.
bool liesOnSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    return p == a || p == b || liesInsideSegment(p, a, b);
}

/// True when segments s and t meet anywhere but at one shared endpoint (crossing, touching, overlapping).
bool segmentsConflict(const CdtInput& input, std::size_t s, std::size_t t) {
    const auto [a, b] = input.segments[s];
    const auto [c, d] = input.segments[t];
    const glm::dvec2 &pa = input.points[a], &pb = input.points[b];
    const glm::dvec2 &pc = input.points[c], &pd = input.points[d];
    const int shared = int(a == c) + int(a == d) + int(b == c) + int(b == d);
    if (shared == 2) return true;  // the same edge twice
    if (shared == 1) {
        // Points are distinct, so two segments from one endpoint only conflict when one runs along the other.
        const Index farOfT = (c == a || c == b) ? d : c;
        const Index farOfS = (a == c || a == d) ? b : a;
        return liesInsideSegment(input.points[farOfT], pa, pb) || liesInsideSegment(input.points[farOfS], pc, pd);
    }
    const int c1 = orient2d(pa, pb, pc), c2 = orient2d(pa, pb, pd);
    const int c3 = orient2d(pc, pd, pa), c4 = orient2d(pc, pd, pb);
    if (c1 * c2 < 0 && c3 * c4 < 0) return true;
    return (c1 == 0 && liesOnSegment(pc, pa, pb)) || (c2 == 0 && liesOnSegment(pd, pa, pb)) ||
           (c3 == 0 && liesOnSegment(pa, pc, pd)) || (c4 == 0 && liesOnSegment(pb, pc, pd));
}

}  // namespace

CdtResult describeCdtCrossing(const CdtInput& input, std::size_t segment) {
    for (std::size_t other = 0; other < input.segments.size(); ++other) {
        if (other != segment && segmentsConflict(input, segment, other))
            return cdtFailure(CdtStatus::CrossingSegments,
                           describeSegment(input, segment) + " crosses or overlaps " + describeSegment(input, other));
    }
    return cdtFailure(CdtStatus::CrossingSegments, describeSegment(input, segment) + " crosses another constraint");
}

namespace {

CdtResult pointInsideSegment(const CdtInput& input, std::size_t segment, Index point) {
    return cdtFailure(CdtStatus::CrossingSegments,
                      describeCdtPoint(input, point) + " lies inside " + describeSegment(input, segment));
}

}  // namespace

CdtResult describeCdtPointInsideSegment(const CdtInput& input, std::size_t segment) {
    const auto [a, b] = input.segments[segment];
    for (Index p = 0; p < input.points.size(); ++p) {
        if (liesInsideSegment(input.points[p], input.points[a], input.points[b])) return pointInsideSegment(input, segment, p);
    }
    return cdtFailure(CdtStatus::CrossingSegments, describeSegment(input, segment) + " is not an edge of the result");
}

std::optional<CdtResult> checkCdtInput(const CdtInput& input) {
    // kInfinite is an index too: one fewer point than 32 bits can count.
    if (input.points.size() >= kMaxPoints)
        return cdtFailure(CdtStatus::InvalidInput, "more points than the triangulation's 32-bit links can address");
    for (std::size_t i = 0; i < input.points.size(); ++i) {
        if (!std::isfinite(input.points[i].x) || !std::isfinite(input.points[i].y))
            return cdtFailure(CdtStatus::InvalidInput, "non-finite coordinate at point " + std::to_string(i));
    }
    for (std::size_t s = 0; s < input.segments.size(); ++s) {
        const auto [a, b] = input.segments[s];
        if (a >= input.points.size() || b >= input.points.size())
            return cdtFailure(CdtStatus::InvalidInput, describeSegment(input, s) + " indexes past the " +
                                                        std::to_string(input.points.size()) + " points");
        if (a == b) return cdtFailure(CdtStatus::InvalidInput, describeSegment(input, s) + " has zero length");
    }
    return std::nullopt;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Fewer than three points, or all on one line: no triangle, only the checks.

/// Every point on one line: lexicographic order is the order along it, so a segment is valid when it
/// joins two consecutive points and no other segment joins the same two.
CdtResult checkCollinear(const CdtInput& input) {
    std::vector<Index> order(input.points.size());
    std::iota(order.begin(), order.end(), Index{0});
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
        const glm::dvec2 &p = input.points[a], &q = input.points[b];
        return lexicographicLess(p, q) || (p == q && a < b);
    });
    for (std::size_t k = 1; k < order.size(); ++k) {
        if (input.points[order[k - 1]] == input.points[order[k]])
            return duplicateFailure(input, order[k - 1], order[k]);
    }
    std::vector<Index> rank(input.points.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<Index>(k);
    constexpr std::size_t kNoSegment = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> segmentFrom(input.points.size(), kNoSegment);  // by the lower rank
    for (std::size_t s = 0; s < input.segments.size(); ++s) {
        const auto [a, b] = input.segments[s];
        const Index low = std::min(rank[a], rank[b]), high = std::max(rank[a], rank[b]);
        if (high - low > 1) return pointInsideSegment(input, s, order[low + 1]);
        if (segmentFrom[low] != kNoSegment)
            return cdtFailure(CdtStatus::CrossingSegments, describeSegment(input, s) + " crosses or overlaps " +
                                                            describeSegment(input, segmentFrom[low]));
        segmentFrom[low] = s;
    }
    return {};
}

// ---------------------------------------------------------------------------------------------
// The triangulation.

class Triangulator {
public:
    explicit Triangulator(const CdtInput& input) : input_(input), points_(input.points) {}

    /// Ok with triangles, or the first failure. Precondition: checkCdtInput passed.
    CdtResult run() {
        if (points_.size() >= 3) chooseInsertionOrder();
        const std::optional<std::size_t> third = firstTriangleApex();
        if (!third) return checkCollinear(input_);
        if (auto failed = insertPoints(*third)) return *failed;
        if (auto failed = insertSegments()) return *failed;
        CdtResult result;
        floodFillDepth(result);
        return result;
    }

private:
    struct BoundaryEdge {
        Index from, to;    ///< the edge as the removed triangle ran it (counter-clockwise around the hole)
        Index outside;     ///< the triangle across it, kept
        Side outsideSide;  ///< which of outside's sides it is
        bool constrained;
    };

    const CdtInput& input_;
    const std::vector<glm::dvec2>& points_;
    std::vector<Triangle> triangles_;
    std::vector<std::uint8_t> constrained_;  ///< bit s: the edge opposite vertex s is a segment
    std::vector<std::uint32_t> mark_;        ///< per triangle, compared with stamp_ (no clearing per search)
    std::uint32_t stamp_ = 0;
    std::vector<Index> vertexTriangle_;  ///< per point: a triangle having it (kInfinite before insertion)
    Index lastTriangle_ = 0;             ///< a real triangle near the previous point: where walks start
    Index slots_ = 0;                    ///< triangles in use (while the points go in)
    std::uint32_t hilbertSide_ = 1;      ///< cells per side of the Hilbert curve's grid, a power of two

    // Working memory, kept across points and segments so that neither allocates once grown.
    std::vector<Index> pending_, removed_, leftChain_, rightChain_, freeSlots_;
    std::vector<BoundaryEdge> boundary_;
    struct DigEdge {
        Index from, to;    ///< counter-clockwise around p
        Index outside;     ///< the triangle beyond, to be tested
        Side outsideSide;  ///< the edge's side in it
    };
    std::vector<DigEdge> dig_;
    std::vector<std::array<Index, 3>> newTriangles_;
    struct Range {
        Index from, to;
        std::uint32_t low, high;
    };
    std::vector<Range> ranges_;
    struct KeyedPoint {
        std::uint32_t key;
        Index point;
    };
    std::vector<KeyedPoint> keyed_, keyedScratch_;
    std::vector<Index> order_;  ///< insertion order

    [[nodiscard]] bool isGhost(Index t) const { return triangles_[t].vertex[2] == kInfinite; }
    [[nodiscard]] const glm::dvec2& at(Index v) const { return points_[v]; }
    [[nodiscard]] Side sideOf(Index t, Index vertex) const {
        const auto& v = triangles_[t].vertex;
        return v[0] == vertex ? 0 : (v[1] == vertex ? 1 : 2);
    }
    [[nodiscard]] Index neighbour(Index t, Side s) const { return linkedTriangle(triangles_[t].across[s]); }
    /// Makes t's side s and u's side r each other's neighbour.
    void join(Index t, Side s, Index u, Side r) {
        triangles_[t].across[s] = link(u, r);
        triangles_[u].across[r] = link(t, s);
    }
    [[nodiscard]] bool isConstrained(Index t, Side s) const { return (constrained_[t] >> s) & 1U; }

    std::uint32_t newStamp() {
        if (++stamp_ == kUnvisited) {  // wrapped: old marks could match again
            std::fill(mark_.begin(), mark_.end(), 0);
            stamp_ = 1;
        }
        return stamp_;
    }

    /// The arrays are sized for all of them at the start (2n - 2 with the ghosts, whatever the hull).
    Index newSlot() {
        FREECUT_ASSERT(slots_ < triangles_.size(), "a triangulation of n points has 2n - 2 triangles with the ghosts");
        return slots_++;
    }

    // -----------------------------------------------------------------------------------------
    // Points.

    /// Insertion order: rounds (kRoundRatio) along a Hilbert curve over the points' bounding box, so
    /// that each point is found a few steps from the previous one; ties (one cell) keep the input order.
    void chooseInsertionOrder() {
        glm::dvec2 low = points_[0], high = points_[0];
        for (const glm::dvec2& p : points_) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
        const double extent = std::max(high.x - low.x, high.y - low.y);
        int levels = 1;
        while (levels < kMaxHilbertLevels && (std::size_t{1} << (2 * levels)) < points_.size()) ++levels;
        hilbertSide_ = 1U << levels;
        const double toCell = extent > 0.0 ? (hilbertSide_ - 1) / extent : 0.0;
        keyed_.resize(points_.size());
        for (Index i = 0; i < points_.size(); ++i) {
            const auto x = static_cast<std::uint32_t>((points_[i].x - low.x) * toCell);
            const auto y = static_cast<std::uint32_t>((points_[i].y - low.y) * toCell);
            keyed_[i] = {hilbertIndex(x, y), i};
        }
        radixSort(keyed_, keyedScratch_, [](const KeyedPoint& k) { return std::uint64_t{k.key}; });
        order_.clear();
        const std::size_t n = keyed_.size();
        std::size_t step = 1;
        while (step * kCoarsestRound < n) step *= kRoundRatio;
        for (std::size_t k = 0; k < n; k += step) order_.push_back(keyed_[k].point);
        for (; step > 1; step /= kRoundRatio)
            for (std::size_t k = 0; k < n; k += step / kRoundRatio)
                if ((k & (step - 1)) != 0) order_.push_back(keyed_[k].point);  // k % step: a power of two
    }

    /// Position along the Hilbert curve through the hilbertSide_^2 cells (the classic quadrant walk:
    /// each level picks a quadrant and turns the frame so that the curve stays continuous).
    [[nodiscard]] std::uint32_t hilbertIndex(std::uint32_t x, std::uint32_t y) const {
        std::uint32_t index = 0;
        for (std::uint32_t half = hilbertSide_ / 2; half > 0; half /= 2) {
            const std::uint32_t right = (x & half) != 0 ? 1U : 0U;
            const std::uint32_t up = (y & half) != 0 ? 1U : 0U;
            index += half * half * ((3U * right) ^ up);
            if (up == 0) {
                if (right == 1) {
                    x = hilbertSide_ - 1 - x;
                    y = hilbertSide_ - 1 - y;
                }
                std::swap(x, y);
            }
        }
        return index;
    }

    /// Position in order_ of the first point off the line through the first two, or nothing when
    /// every point is on it (or there are fewer than 3, or the first two coincide: checkCollinear
    /// names them).
    [[nodiscard]] std::optional<std::size_t> firstTriangleApex() const {
        if (points_.size() < 3 || at(order_[0]) == at(order_[1])) return std::nullopt;
        for (std::size_t k = 2; k < order_.size(); ++k)
            if (orient2d(at(order_[0]), at(order_[1]), at(order_[k])) != 0) return k;
        return std::nullopt;
    }

    std::optional<CdtResult> insertPoints(std::size_t apex) {
        const std::size_t n = points_.size();
        vertexTriangle_.assign(n, kInfinite);
        const std::size_t capacity = 2 * n - 2;  // n >= 3
        triangles_.resize(capacity);
        // A cavity frees at most every triangle and queues two edges per freed one, plus one.
        freeSlots_.resize(capacity);
        dig_.resize(2 * capacity + 1);
        constrained_.assign(capacity, 0);
        mark_.assign(capacity, 0);
        makeFirstTriangle(order_[0], order_[1], order_[apex]);
        for (std::size_t k = 2; k < n; ++k) {
            if (k == apex) continue;
            if (auto duplicate = insertPoint(order_[k])) return duplicate;
        }
        triangles_.resize(slots_);  // all used now: the rest of the code goes by size()
        return std::nullopt;
    }

    /// a, b and apex, counter-clockwise, and a ghost behind each of its edges.
    void makeFirstTriangle(Index a, Index b, Index apex) {
        if (orient2d(at(a), at(b), at(apex)) < 0) std::swap(a, b);
        const Index real = newSlot();
        triangles_[real].vertex = {a, b, apex};
        vertexTriangle_[a] = vertexTriangle_[b] = vertexTriangle_[apex] = real;
        lastTriangle_ = real;
        // The ghost behind side s runs that edge backwards, with infinity as its apex.
        std::array<Index, 3> ghost{};
        for (Side s = 0; s < 3; ++s) {
            ghost[s] = newSlot();
            const auto& v = triangles_[real].vertex;
            triangles_[ghost[s]].vertex = {v[prev(s)], v[next(s)], kInfinite};
            join(real, s, ghost[s], 2);
        }
        // Across a ghost's (vertex[1], infinity): the ghost behind the previous side, which starts
        // there, through its (infinity, vertex[0]).
        for (Side s = 0; s < 3; ++s) join(ghost[s], 0, ghost[prev(s)], 1);
    }

    /// Whether p lies strictly inside t's circumcircle; for a ghost, strictly outside its hull edge or
    /// inside that edge itself (the limit of the circumcircles as the apex goes to infinity).
    [[nodiscard]] bool circumcircleHolds(Index t, const glm::dvec2& p) const {
        const auto& v = triangles_[t].vertex;
        if (v[2] == kInfinite) {
            const int side = orient2d(at(v[0]), at(v[1]), p);
            return side > 0 || (side == 0 && strictlyBetween(at(v[0]), p, at(v[1])));
        }
        return incircle(at(v[0]), at(v[1]), at(v[2]), p) > 0;
    }

    /// A triangle whose closure holds p (a ghost when p lies outside the hull). Walks towards p from
    /// the last triangle; a visibility walk ends in a Delaunay triangulation, but a scan backs it up.
    [[nodiscard]] Index locate(const glm::dvec2& p) const {
        Index t = lastTriangle_;
        Side cameFrom = -1;
        const std::size_t stepLimit = slots_ + 16;  // more steps than triangles: a cycle
        for (std::size_t step = 0; step < stepLimit; ++step) {
            if (isGhost(t)) return t;
            const Triangle& tri = triangles_[t];
            Side exit = -1;
            for (Side s = 0; s < 3 && exit < 0; ++s) {
                if (s != cameFrom && orient2d(at(tri.vertex[next(s)]), at(tri.vertex[prev(s)]), p) < 0) exit = s;
            }
            if (exit < 0) return t;
            cameFrom = linkedSide(tri.across[exit]);
            t = linkedTriangle(tri.across[exit]);
        }
        return locateByScan(p);
    }

    [[nodiscard]] Index locateByScan(const glm::dvec2& p) const {
        for (Index t = 0; t < slots_; ++t) {
            const auto& v = triangles_[t].vertex;
            if (v[2] == kInfinite) continue;
            if (orient2d(at(v[0]), at(v[1]), p) >= 0 && orient2d(at(v[1]), at(v[2]), p) >= 0 &&
                orient2d(at(v[2]), at(v[0]), p) >= 0)
                return t;
        }
        for (Index t = 0; t < slots_; ++t)
            if (isGhost(t) && orient2d(at(triangles_[t].vertex[0]), at(triangles_[t].vertex[1]), p) > 0) return t;
        return 0;  // unreachable: every point is inside the hull or beyond one of its edges
    }

    /// Bowyer-Watson: the triangles whose circumcircle holds p strictly form a star-shaped hole around
    /// it, each seen from p through exactly one edge. The hole is dug from p's triangle outwards, depth
    /// first along its boundary, so the new triangles (p, u, v), one per boundary edge u-v, come out
    /// counter-clockwise around p and each is linked to the one before it; the dug slots are reused.
    std::optional<CdtResult> insertPoint(Index p) {
        const glm::dvec2& point = at(p);
        const Index start = locate(point);
        if (!isGhost(start)) {
            for (const Index v : triangles_[start].vertex)
                if (at(v) == point) return duplicateFailure(input_, v, p);
        }
        // Both stacks are sized for any cavity at the start (insertPoints); their tops stay local.
        DigEdge* dig = dig_.data();
        Index* freeSlots = freeSlots_.data();
        std::size_t digTop = 0, freeTop = 0;
        // Queues t's side s: its edge, counter-clockwise around p, and the triangle beyond.
        const auto queue = [&](Index t, Side s) {
            const Triangle& tri = triangles_[t];
            dig[digTop++] = {tri.vertex[next(s)], tri.vertex[prev(s)], linkedTriangle(tri.across[s]), linkedSide(tri.across[s])};
        };
        // Frees t and queues its sides that face p so that they pop counter-clockwise around p: the
        // start triangle (which holds p) all three; one reached across its side `entry` the other two,
        // the one after the entry edge's start first.
        freeSlots[freeTop++] = start;
        queue(start, 2);
        queue(start, 1);
        queue(start, 0);
        Index first = kInfinite, last = kInfinite, ghostFromInfinity = kInfinite;
        while (digTop > 0) {
            const DigEdge edge = dig[--digTop];
            if (circumcircleHolds(edge.outside, point)) {
                freeSlots[freeTop++] = edge.outside;
                queue(edge.outside, prev(edge.outsideSide));  // (apex, entry edge's end): second
                queue(edge.outside, next(edge.outsideSide));  // (entry edge's start, apex): first
                continue;
            }
            const Index slot = freeTop > 0 ? freeSlots[--freeTop] : newSlot();
            triangles_[slot].vertex = {p, edge.from, edge.to};
            constrained_[slot] = 0;
            join(slot, 0, edge.outside, edge.outsideSide);
            // Across (p, from): the triangle made before, through its (to, p), since it ends at `from`.
            if (last == kInfinite) {
                first = slot;
            } else {
                join(slot, 2, last, 1);
            }
            last = slot;
            // Each boundary vertex starts one new triangle (the ring closes), infinity at most one.
            if (edge.from == kInfinite) {
                ghostFromInfinity = slot;
            } else {
                vertexTriangle_[edge.from] = slot;
                if (edge.to != kInfinite) lastTriangle_ = slot;
            }
        }
        join(first, 2, last, 1);
        vertexTriangle_[p] = last;
        if (ghostFromInfinity != kInfinite) rotateGhost(ghostFromInfinity);
        return std::nullopt;
    }

    /// (p, inf, to) -> (to, p, inf): a ghost keeps infinity third. Side s becomes side s + 1, so its
    /// neighbours' links back are rewritten.
    void rotateGhost(Index slot) {
        Triangle& t = triangles_[slot];
        t.vertex = {t.vertex[2], t.vertex[0], t.vertex[1]};
        t.across = {t.across[2], t.across[0], t.across[1]};
        for (Side s = 0; s < 3; ++s) triangles_[linkedTriangle(t.across[s])].across[linkedSide(t.across[s])] = link(slot, s);
    }

    // -----------------------------------------------------------------------------------------
    // Segments.

    std::optional<CdtResult> insertSegments() {
        for (std::size_t s = 0; s < input_.segments.size(); ++s) {
            const auto [a, b] = input_.segments[s];
            if (const auto edge = findEdge(a, b)) {
                const auto [t, side] = *edge;
                if (isConstrained(t, side)) return describeCdtCrossing(input_, s);  // listed twice
                markConstrained(t, side);
                continue;
            }
            if (auto failed = insertSegment(s, a, b)) return failed;
        }
        return std::nullopt;
    }

    void markConstrained(Index t, Side side) {
        const Link beyond = triangles_[t].across[side];
        constrained_[t] |= std::uint8_t(1U << side);
        constrained_[linkedTriangle(beyond)] |= std::uint8_t(1U << linkedSide(beyond));
    }

    /// The triangle around a with edge a-b and that edge's side in it.
    [[nodiscard]] std::optional<std::pair<Index, Side>> findEdge(Index a, Index b) const {
        const Index first = vertexTriangle_[a];
        Index t = first;
        do {
            const Side s = sideOf(t, a);
            const auto& v = triangles_[t].vertex;
            if (v[next(s)] == b) return std::pair{t, prev(s)};
            if (v[prev(s)] == b) return std::pair{t, next(s)};
            t = neighbour(t, next(s));  // counter-clockwise around a
        } while (t != first);
        return std::nullopt;
    }

    /// Walks from a to b through the triangles the segment crosses (crossing a constrained edge or
    /// meeting a point on the segment fails), removes them and triangulates the polygons either side.
    std::optional<CdtResult> insertSegment(std::size_t segment, Index a, Index b) {
        const glm::dvec2 &pa = at(a), &pb = at(b);
        Index t = vertexTriangle_[a];
        Side crossed = -1;
        // The triangle at a that the segment leaves through the edge opposite a.
        for (const Index first = t;;) {
            const Side s = sideOf(t, a);
            if (!isGhost(t)) {
                const auto& v = triangles_[t].vertex;
                const Index right = v[next(s)], left = v[prev(s)];
                const int turnRight = orient2d(pa, at(right), pb), turnLeft = orient2d(pa, at(left), pb);
                if (turnRight == 0 && strictlyBetween(pa, at(right), pb))
                    return pointInsideSegment(input_, segment, right);
                if (turnLeft == 0 && strictlyBetween(pa, at(left), pb))
                    return pointInsideSegment(input_, segment, left);
                if (turnRight > 0 && turnLeft < 0) {
                    crossed = s;
                    break;
                }
            }
            t = neighbour(t, next(s));
            if (t == first) return cdtFailure(CdtStatus::InvalidInput, describeSegment(input_, segment) + " leaves the hull");
        }
        const std::uint32_t inRegion = newStamp();
        removed_.assign(1, t);
        mark_[t] = inRegion;
        leftChain_.assign(1, triangles_[t].vertex[prev(crossed)]);
        rightChain_.assign(1, triangles_[t].vertex[next(crossed)]);
        while (true) {
            if (isConstrained(t, crossed)) return describeCdtCrossing(input_, segment);
            const Index u = neighbour(t, crossed);
            if (isGhost(u)) return cdtFailure(CdtStatus::InvalidInput, describeSegment(input_, segment) + " leaves the hull");
            const Side entry = linkedSide(triangles_[t].across[crossed]);
            const Index apex = triangles_[u].vertex[entry];
            removed_.push_back(u);
            mark_[u] = inRegion;
            if (apex == b) break;
            const int turn = orient2d(pa, pb, at(apex));
            if (turn == 0) return pointInsideSegment(input_, segment, apex);
            // The apex replaces the end of the crossed edge on its own side; the next crossed edge is the
            // one opposite the replaced end.
            // u runs (apex, left, right) from `entry`.
            if (turn > 0) {
                leftChain_.push_back(apex);
                crossed = next(entry);  // opposite the left end
            } else {
                rightChain_.push_back(apex);
                crossed = prev(entry);  // opposite the right end
            }
            t = u;
        }
        retriangulateAlong(a, b, inRegion);
        return std::nullopt;
    }

    /// Anglada's recursion on each side of a-b: the chain vertex c whose circle through (from, to, c)
    /// holds no other chain vertex makes triangle (from, to, c); then the chain parts before and after
    /// c. With to-from counter-clockwise around the polygon, every triangle is counter-clockwise.
    void triangulatePseudoPolygon(Index from, Index to, const std::vector<Index>& chain) {
        ranges_.clear();
        ranges_.push_back({from, to, 0, static_cast<std::uint32_t>(chain.size())});
        while (!ranges_.empty()) {
            const Range r = ranges_.back();
            ranges_.pop_back();
            if (r.low >= r.high) continue;
            std::uint32_t best = r.low;
            for (std::uint32_t k = r.low + 1; k < r.high; ++k) {
                if (incircle(at(r.from), at(r.to), at(chain[best]), at(chain[k])) > 0) best = k;
            }
            newTriangles_.push_back({r.from, r.to, chain[best]});
            ranges_.push_back({r.from, chain[best], r.low, best});
            ranges_.push_back({chain[best], r.to, best + 1, r.high});
        }
    }

    void retriangulateAlong(Index a, Index b, std::uint32_t inRegion) {
        boundary_.clear();
        for (const Index t : removed_) {
            for (Side s = 0; s < 3; ++s) {
                const Link beyond = triangles_[t].across[s];
                if (mark_[linkedTriangle(beyond)] == inRegion) continue;
                const auto& v = triangles_[t].vertex;
                boundary_.push_back({v[next(s)], v[prev(s)], linkedTriangle(beyond), linkedSide(beyond), isConstrained(t, s)});
            }
        }
        newTriangles_.clear();
        triangulatePseudoPolygon(a, b, leftChain_);
        std::reverse(rightChain_.begin(), rightChain_.end());
        triangulatePseudoPolygon(b, a, rightChain_);
        FREECUT_ASSERT(newTriangles_.size() == removed_.size(), "a crossed region keeps its triangle count");
        for (std::size_t k = 0; k < newTriangles_.size(); ++k) {
            const Index slot = removed_[k];
            triangles_[slot].vertex = newTriangles_[k];
            constrained_[slot] = 0;
            for (const Index v : newTriangles_[k]) vertexTriangle_[v] = slot;
        }
        // Link each new triangle's sides: to the kept triangle across the region's boundary, or to the
        // new triangle with the same edge reversed (regions are small: a linear search).
        for (std::size_t k = 0; k < newTriangles_.size(); ++k) {
            const Index slot = removed_[k];
            for (Side s = 0; s < 3; ++s) {
                const Index from = newTriangles_[k][next(s)], to = newTriangles_[k][prev(s)];
                linkSide(slot, s, from, to, a, b);
            }
        }
        lastTriangle_ = removed_.front();
    }

    void linkSide(Index slot, Side s, Index from, Index to, Index a, Index b) {
        for (const BoundaryEdge& edge : boundary_) {
            if (edge.from == from && edge.to == to) {
                join(slot, s, edge.outside, edge.outsideSide);
                if (edge.constrained) constrained_[slot] |= std::uint8_t(1U << s);
                return;
            }
        }
        for (std::size_t j = 0; j < newTriangles_.size(); ++j) {
            const auto& other = newTriangles_[j];
            for (Side r = 0; r < 3; ++r) {
                if (other[next(r)] == to && other[prev(r)] == from) {
                    triangles_[slot].across[s] = link(removed_[j], r);
                    if ((from == a && to == b) || (from == b && to == a)) constrained_[slot] |= std::uint8_t(1U << s);
                    return;
                }
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Depth.

    /// Breadth first over depths, as cdt.h defines it: the ghosts (the infinite face) get 0; a flood
    /// across unconstrained edges gives a whole component one depth, and the constrained edges it meets
    /// queue the components beyond for depth + 1. The queue is a vector read from the front.
    void floodFillDepth(CdtResult& result) {
        std::vector<std::uint32_t> depth(triangles_.size(), kUnvisited);
        std::vector<std::pair<Index, Side>> border;
        std::size_t head = 0;
        Index ghost = 0;
        while (!isGhost(ghost)) ++ghost;
        fillComponent(ghost, 0, depth, border);
        while (head < border.size()) {
            const auto [t, side] = border[head++];
            const Index beyond = neighbour(t, side);
            if (depth[beyond] == kUnvisited) fillComponent(beyond, depth[t] + 1, depth, border);
        }
        std::size_t real = 0;
        for (Index t = 0; t < triangles_.size(); ++t) real += isGhost(t) ? 0 : 1;
        result.triangles.reserve(real);
        result.depth.reserve(real);
        for (Index t = 0; t < triangles_.size(); ++t) {
            if (isGhost(t)) continue;
            result.triangles.push_back(triangles_[t].vertex);
            result.depth.push_back(depth[t]);
        }
    }

    void fillComponent(Index start, std::uint32_t value, std::vector<std::uint32_t>& depth,
                       std::vector<std::pair<Index, Side>>& border) {
        depth[start] = value;
        pending_.assign(1, start);
        while (!pending_.empty()) {
            const Index t = pending_.back();
            pending_.pop_back();
            for (Side s = 0; s < 3; ++s) {
                const Index u = neighbour(t, s);
                if (depth[u] != kUnvisited) continue;
                if (isConstrained(t, s)) {
                    border.emplace_back(t, s);
                } else {
                    depth[u] = value;
                    pending_.push_back(u);
                }
            }
        }
    }
};

}  // namespace

CdtResult triangulateConstrained(const CdtInput& input) {
    try {
        if (auto bad = checkCdtInput(input)) return *bad;
        return Triangulator(input).run();
    } catch (const std::exception& error) {
        // Only allocation can throw here; none may escape.
        return cdtFailure(CdtStatus::InvalidInput, std::string("triangulation failed: ") + error.what());
    }
}

}  // namespace freecut::detail
