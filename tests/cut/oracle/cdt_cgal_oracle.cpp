// CGAL's constrained Delaunay triangulation behind freecut's cdt.h interface: the oracle the property
// tests (test_cdt_oracle.cpp) compare freecut's own triangulation (modules/cut/src/cdt.cpp) with; it was
// the caps' backend before. Exact predicates, inexact constructions: with No_constraint_intersection_tag
// CGAL never constructs a point, so every vertex of the result is an input point, bit for bit.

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
#include <utility>

#include "cdt_cgal_oracle.h"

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
using VertexHandle = Cdt::Vertex_handle;
using FaceHandle = Cdt::Face_handle;

constexpr FaceDepth kUnvisited = std::numeric_limits<FaceDepth>::max();
Point toPoint(const glm::dvec2& p) {
    return Point(p.x, p.y);
}

// ---------------------------------------------------------------------------------------------
// Input checks and the messages that name the culprits: freecut's (cdt.h), so that both say the same;
// only the decisions are CGAL's.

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
            return cdtFailure(CdtStatus::DuplicatePoint,
                           "points " + std::to_string(order[k - 1]) + " and " + std::to_string(order[k]) +
                               " are at the same position: " + describeCdtPoint(input, order[k]));
    }
    return std::nullopt;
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
            if (face->is_constrained(side)) return describeCdtCrossing(input, s);
            face->set_constraint(side, true);
            face->neighbor(side)->set_constraint(cdt.mirror_index(face, side), true);
            continue;
        }
        try {
            cdt.insert_constraint(vertexOf[a], vertexOf[b]);
        } catch (const Cdt::Intersection_of_constraints_exception&) {
            return describeCdtCrossing(input, s);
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
        if (!cdt.is_edge(vertexOf[a], vertexOf[b])) return describeCdtPointInsideSegment(input, s);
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
        return cdtFailure(CdtStatus::InvalidInput, "the backend merged points that compare unequal");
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

CdtResult triangulateConstrainedCgal(const CdtInput& input) {
    try {
        if (auto bad = checkCdtInput(input)) return *bad;
        return triangulateChecked(input);
    } catch (const std::exception& error) {
        // CGAL reports broken preconditions (and allocation failures) by exception; none may escape.
        return cdtFailure(CdtStatus::InvalidInput, std::string("triangulation backend failed: ") + error.what());
    } catch (...) {
        return cdtFailure(CdtStatus::InvalidInput, "triangulation backend failed with an unknown exception");
    }
}

}  // namespace freecut::detail
