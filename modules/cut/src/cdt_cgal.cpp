// CGAL backend of triangulateConstrained (cdt.h): the only translation unit of freecut_cut that
// includes CGAL. Exact predicates, inexact constructions: with No_constraint_intersection_tag CGAL never
// constructs a point, so every vertex of the result is an input point, bit for bit.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

#include "cdt.h"

namespace freecut::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointIndex = std::uint32_t;
/// Face info is the flood-fill depth.
using FaceDepth = std::uint32_t;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<PointIndex, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<FaceDepth, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// No_constraint_intersection_tag: any crossing (or a segment inserted twice) throws instead of
// inserting a constructed intersection vertex.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;
/// The points go in through the unconstrained Delaunay triangulation on the same data structure:
/// with no constraint yet, both make the same flips, and its flips skip the constraint bookkeeping.
using Dt = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Triangulation = CGAL::Triangulation_2<Kernel, Tds>;
using Point = Cdt::Point;
using Segment = Kernel::Segment_2;
using VertexHandle = Cdt::Vertex_handle;
using FaceHandle = Cdt::Face_handle;

constexpr FaceDepth kUnvisited = std::numeric_limits<FaceDepth>::max();
/// Enough digits to tell apart any two distinct doubles in a message.
constexpr int kMessageDigits = std::numeric_limits<double>::max_digits10;

Point toPoint(const glm::dvec2& p) {
    return Point(p.x, p.y);
}

CdtResult failure(CdtStatus status, const std::string& message) {
    CdtResult result;
    result.status = status;
    result.message = message;
    return result;
}

std::string describePoint(const CdtInput& input, PointIndex index) {
    std::ostringstream text;
    text.precision(kMessageDigits);
    text << "point " << index << " (" << input.points[index].x << ", " << input.points[index].y << ")";
    return text.str();
}

std::string describeSegment(const CdtInput& input, std::size_t segment) {
    const auto [a, b] = input.segments[segment];
    return "segment " + std::to_string(segment) + " (points " + std::to_string(a) + "-" + std::to_string(b) + ")";
}

// ---------------------------------------------------------------------------------------------
// Input checks and the messages that name the culprits.

std::optional<CdtResult> checkShape(const CdtInput& input) {
    if (input.points.size() > std::numeric_limits<PointIndex>::max())
        return failure(CdtStatus::InvalidInput, "more points than a 32-bit index can address");
    for (std::size_t i = 0; i < input.points.size(); ++i) {
        if (!std::isfinite(input.points[i].x) || !std::isfinite(input.points[i].y))
            return failure(CdtStatus::InvalidInput, "non-finite coordinate at point " + std::to_string(i));
    }
    for (std::size_t s = 0; s < input.segments.size(); ++s) {
        const auto [a, b] = input.segments[s];
        if (a >= input.points.size() || b >= input.points.size())
            return failure(CdtStatus::InvalidInput, describeSegment(input, s) + " indexes past the " +
                                                        std::to_string(input.points.size()) + " points");
        if (a == b) return failure(CdtStatus::InvalidInput, describeSegment(input, s) + " has zero length");
    }
    return std::nullopt;
}

/// Names two points at one position (sorting makes them adjacent); -0.0 == 0.0 as in CGAL's comparisons.
std::optional<CdtResult> findDuplicatePoints(const CdtInput& input) {
    std::vector<PointIndex> order(input.points.size());
    std::iota(order.begin(), order.end(), PointIndex{0});
    const auto lexicographic = [&](PointIndex a, PointIndex b) {
        const glm::dvec2& p = input.points[a];
        const glm::dvec2& q = input.points[b];
        return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && a < b)));
    };
    std::sort(order.begin(), order.end(), lexicographic);
    for (std::size_t k = 1; k < order.size(); ++k) {
        if (input.points[order[k - 1]] == input.points[order[k]])
            return failure(CdtStatus::DuplicatePoint,
                           "points " + std::to_string(order[k - 1]) + " and " + std::to_string(order[k]) +
                               " are at the same position: " + describePoint(input, order[k]));
    }
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Exact geometric tests for the error messages (only run once something has gone wrong).

bool liesInsideSegment(const Point& p, const Point& a, const Point& b) {
    return CGAL::collinear(a, b, p) && CGAL::collinear_are_strictly_ordered_along_line(a, p, b);
}

/// True when segments s and t meet anywhere but at one shared endpoint (crossing, touching, overlapping).
bool segmentsConflict(const CdtInput& input, std::size_t s, std::size_t t) {
    const auto [a, b] = input.segments[s];
    const auto [c, d] = input.segments[t];
    const Point pa = toPoint(input.points[a]), pb = toPoint(input.points[b]);
    const Point pc = toPoint(input.points[c]), pd = toPoint(input.points[d]);
    const int shared = int(a == c) + int(a == d) + int(b == c) + int(b == d);
    if (shared == 2) return true;  // the same edge twice
    if (shared == 1) {
        // Points are distinct, so two segments from one endpoint only conflict when one runs along the other.
        const PointIndex farOfT = (c == a || c == b) ? d : c;
        const PointIndex farOfS = (a == c || a == d) ? b : a;
        return liesInsideSegment(toPoint(input.points[farOfT]), pa, pb) ||
               liesInsideSegment(toPoint(input.points[farOfS]), pc, pd);
    }
    return CGAL::do_intersect(Segment(pa, pb), Segment(pc, pd));
}

CdtResult describeCrossing(const CdtInput& input, std::size_t segment) {
    for (std::size_t other = 0; other < input.segments.size(); ++other) {
        if (other != segment && segmentsConflict(input, segment, other))
            return failure(CdtStatus::CrossingSegments,
                           describeSegment(input, segment) + " crosses or overlaps " + describeSegment(input, other));
    }
    // CGAL also throws when a segment overlaps a part of a constraint split earlier at a point; the
    // point-inside-segment search names that case.
    return failure(CdtStatus::CrossingSegments, describeSegment(input, segment) + " crosses another constraint");
}

CdtResult describePointInsideSegment(const CdtInput& input, std::size_t segment) {
    const auto [a, b] = input.segments[segment];
    const Point pa = toPoint(input.points[a]), pb = toPoint(input.points[b]);
    for (PointIndex p = 0; p < input.points.size(); ++p) {
        if (liesInsideSegment(toPoint(input.points[p]), pa, pb))
            return failure(CdtStatus::CrossingSegments,
                           describePoint(input, p) + " lies inside " + describeSegment(input, segment));
    }
    return failure(CdtStatus::CrossingSegments, describeSegment(input, segment) + " is not an edge of the result");
}

// ---------------------------------------------------------------------------------------------
// Triangulation.

/// Bulk insertion (spatially sorted by CGAL) with each vertex carrying its input index. A Delaunay
/// triangulation is a constrained Delaunay one with no constraints, so it is handed to `cdt` as it is.
std::vector<VertexHandle> insertPoints(Cdt& cdt, const CdtInput& input) {
    std::vector<std::pair<Point, PointIndex>> indexed;
    indexed.reserve(input.points.size());
    for (PointIndex i = 0; i < input.points.size(); ++i) indexed.emplace_back(toPoint(input.points[i]), i);
    Dt delaunay;
    delaunay.insert(indexed.begin(), indexed.end());
    static_cast<Triangulation&>(cdt).swap(delaunay);

    std::vector<VertexHandle> vertexOf(input.points.size());
    for (const VertexHandle vertex : cdt.finite_vertex_handles()) vertexOf[vertex->info()] = vertex;
    return vertexOf;
}

/// Inserts every segment; a crossing or repeated segment makes CGAL throw, which names the culprit.
/// A segment that is an edge already (most are: the loops' points are dense) is only marked, without
/// CGAL's insert_constraint and the work stack it allocates per call; marking an edge keeps the
/// triangulation constrained Delaunay. Returns the segments CGAL inserted, for checkSegmentsAreEdges.
std::optional<CdtResult> insertSegments(Cdt& cdt, const CdtInput& input, const std::vector<VertexHandle>& vertexOf,
                                        std::vector<std::size_t>& inserted) {
    for (std::size_t s = 0; s < input.segments.size(); ++s) {
        const auto [a, b] = input.segments[s];
        FaceHandle face;
        int side = 0;
        if (cdt.dimension() == 2 && cdt.is_edge(vertexOf[a], vertexOf[b], face, side)) {
            // CGAL throws on a constraint inserted twice; so does this.
            if (face->is_constrained(side)) return describeCrossing(input, s);
            face->set_constraint(side, true);
            face->neighbor(side)->set_constraint(cdt.mirror_index(face, side), true);
            continue;
        }
        try {
            cdt.insert_constraint(vertexOf[a], vertexOf[b]);
        } catch (const Cdt::Intersection_of_constraints_exception&) {
            return describeCrossing(input, s);
        }
        inserted.push_back(s);
    }
    return std::nullopt;
}

/// CGAL splits a constraint at a point in its interior instead of throwing; then the segment is no
/// edge of the triangulation (no edge can pass through a vertex). Only segments CGAL inserted can be
/// split so: every vertex is in before the first segment, and a constrained edge is never flipped.
std::optional<CdtResult> checkSegmentsAreEdges(const Cdt& cdt, const CdtInput& input,
                                               const std::vector<VertexHandle>& vertexOf,
                                               const std::vector<std::size_t>& inserted) {
    for (const std::size_t s : inserted) {
        const auto [a, b] = input.segments[s];
        if (!cdt.is_edge(vertexOf[a], vertexOf[b])) return describePointInsideSegment(input, s);
    }
    return std::nullopt;
}

/// Floods the faces reachable from `start` without crossing a constraint with `depth`; the constrained
/// edges met on the way go to `border`, to seed the next depth.
void fillComponent(FaceHandle start, FaceDepth depth, std::deque<Cdt::Edge>& border) {
    start->info() = depth;
    std::vector<FaceHandle> pending{start};
    while (!pending.empty()) {
        const FaceHandle face = pending.back();
        pending.pop_back();
        for (int side = 0; side < 3; ++side) {
            const FaceHandle neighbour = face->neighbor(side);
            if (neighbour->info() != kUnvisited) continue;
            if (face->is_constrained(side)) {
                border.emplace_back(face, side);
            } else {
                neighbour->info() = depth;
                pending.push_back(neighbour);
            }
        }
    }
}

/// Breadth first over depths: every border edge of depth d is queued before any of depth d + 1,
/// so each face gets the least number of constraints a path from outside must cross.
void floodFillDepth(Cdt& cdt) {
    for (const FaceHandle face : cdt.all_face_handles()) face->info() = kUnvisited;
    std::deque<Cdt::Edge> border;
    fillComponent(cdt.infinite_face(), 0, border);
    while (!border.empty()) {
        const auto [face, side] = border.front();
        border.pop_front();
        const FaceHandle beyond = face->neighbor(side);
        if (beyond->info() == kUnvisited) fillComponent(beyond, face->info() + 1, border);
    }
}

void collectTriangles(const Cdt& cdt, CdtResult& result) {
    result.triangles.reserve(cdt.number_of_faces());
    result.depth.reserve(cdt.number_of_faces());
    for (const FaceHandle face : cdt.finite_face_handles()) {
        // CGAL stores faces counter-clockwise.
        result.triangles.push_back({face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()});
        result.depth.push_back(face->info());
    }
}

CdtResult triangulateChecked(const CdtInput& input) {
    Cdt cdt;
    const std::vector<VertexHandle> vertexOf = insertPoints(cdt, input);
    // CGAL merges equal points into one vertex; only then is it worth sorting to name them.
    if (cdt.number_of_vertices() != input.points.size()) {
        if (auto duplicate = findDuplicatePoints(input)) return *duplicate;
        return failure(CdtStatus::InvalidInput, "the backend merged points that compare unequal");
    }
    std::vector<std::size_t> inserted;
    if (auto crossing = insertSegments(cdt, input, vertexOf, inserted)) return *crossing;
    if (auto inside = checkSegmentsAreEdges(cdt, input, vertexOf, inserted)) return *inside;

    CdtResult result;
    if (cdt.dimension() < 2) return result;  // fewer than 3 points or all collinear: nothing to fill
    floodFillDepth(cdt);
    collectTriangles(cdt, result);
    return result;
}

}  // namespace

CdtResult triangulateConstrained(const CdtInput& input) {
    try {
        if (auto bad = checkShape(input)) return *bad;
        return triangulateChecked(input);
    } catch (const std::exception& error) {
        // CGAL reports broken preconditions (and allocation failures) by exception; none may escape.
        return failure(CdtStatus::InvalidInput, std::string("triangulation backend failed: ") + error.what());
    } catch (...) {
        return failure(CdtStatus::InvalidInput, "triangulation backend failed with an unknown exception");
    }
}

}  // namespace freecut::detail
