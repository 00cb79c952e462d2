#include "freecut/cut/caps.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <optional>
#include <utility>

#include <glm/geometric.hpp>

#include "freecut/cut/tolerances.h"
#include "cdt.h"
#include "polyline_crossings.h"
#include "ring_index.h"
#include "union_find.h"

namespace freecut {

namespace {

/// Grid points closer than this fraction of the grid spacing to a loop are
/// dropped: they would make slivers against the loop's own points.
constexpr double kGridClearance = 0.5;
/// A fold of the loop in (u, v) spans a few points; crossings between loop
/// pieces at most this many segments apart are untangled, farther ones (two
/// parts of the mesh meeting: a self-intersecting mesh) are a failure.
constexpr std::size_t kUntangleReach = 8;
constexpr int kUntangleAttempts = 4;
/// Triangulations per cap: the first, one with Steiner points on the piece
/// edges the flips could not remove, on degenerate triangles and where the
/// cap leaves the surface, one more for such triangles the second still has.
constexpr int kTriangulationPasses = 3;
/// A degenerate cap triangle's circumcentre becomes a Steiner point only
/// when every loop segment is at least this fraction of the circumradius
/// away from it: the triangles it makes with the loop segments near it are
/// then about as high as the tight turn of the loop is wide, not slivers.
constexpr double kSliverPointClearance = 0.5;
/// Upper bound on Steiner points per cut, whatever the resolution asks.
constexpr std::size_t kMaxGridPoints = std::size_t{1} << 18;

// Arc length of the directrix from its start, by 5-point Gauss–Legendre per span
// (exact for the polynomial |C'|^2 of a line; far below a texel for cubics).
class ArcLength {
public:
    explicit ArcLength(const RuledSurface& surface) : surface_(surface) {
        cumulative_.push_back(0.0);
        for (const PolynomialSpan& span : surface.spans) cumulative_.push_back(cumulative_.back() + within(span, 1.0));
    }

    [[nodiscard]] double at(double u) const {
        const std::vector<PolynomialSpan>& spans = surface_.spans;
        if (spans.empty()) return 0.0;
        std::size_t i = 0;
        while (i + 1 < spans.size() && u > spans[i].u1) ++i;
        const double s = std::clamp((u - spans[i].u0) / (spans[i].u1 - spans[i].u0), 0.0, 1.0);
        return cumulative_[i] + within(spans[i], s);
    }

private:
    // Length of the span from its start to local parameter s.
    static double within(const PolynomialSpan& span, double s) {
        static constexpr double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                            0.9061798459386640};
        static constexpr double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                              0.4786286704993665, 0.2369268850561891};
        const auto& a = span.coefficients;
        double length = 0.0;
        for (int k = 0; k < 5; ++k) {
            const double x = 0.5 * s * (nodes[k] + 1.0);
            const glm::dvec3 derivative = a[1] + x * (2.0 * a[2] + 3.0 * x * a[3]);
            length += weights[k] * glm::length(derivative);
        }
        return 0.5 * s * length;
    }

    const RuledSurface& surface_;
    std::vector<double> cumulative_;
};

// dR/du from C'(u): C' on a cylinder, v C' on a cone.
glm::dvec3 partialUFrom(const RuledSurface& surface, const glm::dvec3& curveDerivative, double v) {
    return surface.kind == SurfaceKind::Cylinder ? curveDerivative : v * curveDerivative;
}

glm::dvec3 partialU(const RuledSurface& surface, double u, double v) {
    return partialUFrom(surface, surface.curveDerivative(u), v);
}

glm::dvec3 partialV(const RuledSurface& surface, double u) {
    return surface.kind == SurfaceKind::Cylinder ? surface.direction : surface.curvePoint(u) - surface.apex;
}

// Ω scaled by the surface's mean metric, so that Delaunay triangles and a
// square grid in these coordinates are nearly shaped so on the surface.
struct DomainScale {
    double u = 1.0, v = 1.0;
    [[nodiscard]] glm::dvec2 toScaled(const glm::dvec2& p) const { return {p.x * u, p.y * v}; }
    [[nodiscard]] glm::dvec2 toParameters(const glm::dvec2& q) const { return {q.x / u, q.y / v}; }
};

DomainScale domainScale(const RuledSurface& surface, const LoopGeometry& loops) {
    double su = 0.0, sv = 0.0;
    std::size_t n = 0;
    for (const auto& loop : loops.parameters) {
        for (const glm::dvec2& p : loop) {
            su += glm::length(partialU(surface, p.x, p.y));
            sv += glm::length(partialV(surface, p.x));
            ++n;
        }
    }
    DomainScale scale;
    if (n > 0 && su > 0.0 && sv > 0.0) {
        scale.u = su / double(n);
        scale.v = sv / double(n);
    }
    return scale;
}

/// Cap triangles near a loop span up to about two grid cells along u (grid
/// points within half a cell of the loop are dropped), so the bending spacing
/// is sized for a chord of twice the cell.
constexpr double kCellsPerCapTriangle = 2.0;

// The largest grid spacing (scaled Ω units) at which a chord of
// kCellsPerCapTriangle cells along u stays within `tolerance` of the surface
// over the caps' box [lo, hi] (scaled): a chord of length h in u deviates by
// h^2 |R_uu| / 8, with R_uu = C'' on a cylinder and v C'' on a cone.
// Infinite when the surface does not bend (a straight stroke: a plane).
double bendingSpacing(const RuledSurface& surface, const DomainScale& scale, glm::dvec2 lo, glm::dvec2 hi,
                      double tolerance) {
    if (!(tolerance > 0.0)) return 0.0;
    const double u0 = lo.x / scale.u, u1 = hi.x / scale.u;
    double bending = 0.0;
    for (const PolynomialSpan& span : surface.spans) {
        if (span.u1 < u0 || span.u0 > u1 || !(span.u1 > span.u0)) continue;
        bending = std::max(bending, maxSecondDerivative(span));
    }
    if (surface.kind == SurfaceKind::Cone) bending *= std::max(std::abs(lo.y), std::abs(hi.y)) / scale.v;
    if (!(bending > 0.0)) return std::numeric_limits<double>::infinity();
    return scale.u * std::sqrt(8.0 * tolerance / bending) / kCellsPerCapTriangle;
}

struct Segment {
    glm::dvec2 a, b;
};

double distanceToSegment(const glm::dvec2& p, const Segment& s) {
    const glm::dvec2 ab = s.b - s.a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (s.a + t * ab));
}

// Cell centres of the caps' grid, row by row, with their columns: a
// column's centres share their u exactly (the same expression of the
// column), so what depends on u alone is found once per column.
struct GridPoints {
    std::vector<glm::dvec2> points;
    std::vector<std::uint32_t> columns;  // per point
    std::size_t columnCount = 0;
};

// A value per grid column, made at its first use.
template <typename T>
class PerColumn {
public:
    explicit PerColumn(std::size_t columns) : values_(columns), made_(columns, 0) {}
    template <typename Make>
    const T& get(std::uint32_t column, const Make& make) {
        if (made_[column] == 0) {
            values_[column] = make();
            made_[column] = 1;
        }
        return values_[column];
    }

private:
    std::vector<T> values_;
    std::vector<std::uint8_t> made_;
};

// Steiner points: cell centres of a square grid that are inside the loops
// (even-odd, by scanline) and clear of every loop segment.
GridPoints gridPoints(const std::vector<Segment>& segments, double spacing, glm::dvec2 lo, glm::dvec2 hi) {
    GridPoints grid;
    std::vector<glm::dvec2>& points = grid.points;
    if (!(spacing > 0.0)) return grid;
    const auto columns = static_cast<std::size_t>(std::ceil((hi.x - lo.x) / spacing));
    const auto rows = static_cast<std::size_t>(std::ceil((hi.y - lo.y) / spacing));
    if (columns == 0 || rows == 0 || columns * rows > 4 * kMaxGridPoints) return grid;
    grid.columnCount = columns;
    std::vector<std::uint8_t> blocked(columns * rows, 0);
    const double clearance = kGridClearance * spacing;
    auto cellCentre = [&](std::size_t i, std::size_t j) {
        return glm::dvec2(lo.x + (double(i) + 0.5) * spacing, lo.y + (double(j) + 0.5) * spacing);
    };
    for (const Segment& s : segments) {
        const glm::dvec2 smin = glm::min(s.a, s.b) - clearance, smax = glm::max(s.a, s.b) + clearance;
        const auto i0 = static_cast<std::size_t>(std::max(0.0, std::floor((smin.x - lo.x) / spacing)));
        const auto j0 = static_cast<std::size_t>(std::max(0.0, std::floor((smin.y - lo.y) / spacing)));
        const std::size_t i1 = std::min(columns - 1, static_cast<std::size_t>(std::max(0.0, (smax.x - lo.x) / spacing)));
        const std::size_t j1 = std::min(rows - 1, static_cast<std::size_t>(std::max(0.0, (smax.y - lo.y) / spacing)));
        for (std::size_t j = j0; j <= j1; ++j) {
            for (std::size_t i = i0; i <= i1; ++i) {
                if (distanceToSegment(cellCentre(i, j), s) < clearance) blocked[j * columns + i] = 1;
            }
        }
    }
    auto rowY = [&](std::size_t j) { return lo.y + (double(j) + 0.5) * spacing; };
    // Each segment's crossings with the scanlines it spans, as (row, x), sorted: every row's crossings in
    // order, found without testing every segment against every row. Half-open in y so a vertex on a
    // scanline counts once.
    std::vector<std::pair<std::size_t, double>> crossings;
    for (const Segment& s : segments) {
        const double top = std::max(s.a.y, s.b.y);
        // A row below the first the segment can cross, whatever the rounding.
        const double below = std::floor((std::min(s.a.y, s.b.y) - lo.y) / spacing - 0.5) - 1.0;
        for (auto j = static_cast<std::size_t>(std::max(0.0, below)); j < rows; ++j) {
            const double y = rowY(j);
            if (!(y < top)) break;  // rows only rise
            if ((s.a.y <= y) == (s.b.y <= y)) continue;
            crossings.emplace_back(j, s.a.x + (y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y));
        }
    }
    std::sort(crossings.begin(), crossings.end());
    std::size_t rowEnd = 0;
    for (std::size_t j = 0; j < rows; ++j) {
        const std::size_t rowBegin = rowEnd;
        while (rowEnd < crossings.size() && crossings[rowEnd].first == j) ++rowEnd;
        std::size_t before = rowBegin;  // the row's crossings left of the cell centre end here
        for (std::size_t i = 0; i < columns && points.size() < kMaxGridPoints; ++i) {
            if (blocked[j * columns + i]) continue;
            const glm::dvec2 c = cellCentre(i, j);
            while (before < rowEnd && crossings[before].second < c.x) ++before;
            if ((before - rowBegin) % 2 == 1) {
                points.push_back(c);
                grid.columns.push_back(static_cast<std::uint32_t>(i));
            }
        }
    }
    return grid;
}

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// A loop segment's edge: its key and where it is (loop, node = segment start).
struct ConstraintKey {
    std::uint64_t key;
    std::uint32_t loop, node;
};

// The inside cap triangles on each undirected edge (one or two), with the
// loop segment on it if any; edges are grouped by their lower vertex (a
// counting sort, no comparison sort), so a lookup scans a few entries. Kept
// current through diagonal flips.
class EdgeFaces {
public:
    struct Edge {
        std::uint64_t key = 0;
        std::array<std::uint32_t, 2> faces{~0u, ~0u};  ///< increasing when count == 2
        std::uint32_t count = 0;                        ///< 0: removed by a flip
        std::uint32_t constraint = ~0u;                 ///< index into the constraint list, ~0u if none
    };

    EdgeFaces(const std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t vertexCount) {
        std::vector<std::uint32_t> usesFrom(vertexCount + 1, 0);
        for (const auto& tri : triangles) {
            for (int k = 0; k < 3; ++k) ++usesFrom[std::min(tri[k], tri[(k + 1) % 3]) + 1];
        }
        for (std::size_t v = 0; v < vertexCount; ++v) usesFrom[v + 1] += usesFrom[v];
        // Per lower vertex, in triangle order: (higher vertex, triangle).
        std::vector<std::array<std::uint32_t, 2>> uses(usesFrom.back());
        std::vector<std::uint32_t> fill(usesFrom.begin(), usesFrom.end() - 1);
        for (std::uint32_t t = 0; t < triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
                uses[fill[std::min(a, b)]++] = {std::max(a, b), t};
            }
        }
        bucketBegin_.assign(vertexCount + 1, 0);
        edges_.reserve(uses.size() / 2 + 1);
        for (std::uint32_t low = 0; low < vertexCount; ++low) {
            bucketBegin_[low] = static_cast<std::uint32_t>(edges_.size());
            for (std::uint32_t u = usesFrom[low]; u < usesFrom[low + 1]; ++u) {
                const auto [high, t] = uses[u];
                const std::uint64_t key = edgeKey(low, high);
                Edge* edge = nullptr;
                for (std::size_t e = bucketBegin_[low]; e < edges_.size(); ++e) {
                    if (edges_[e].key == key) edge = &edges_[e];
                }
                if (edge == nullptr) edge = &edges_.emplace_back(Edge{key, {t, ~0u}, 0});
                if (edge->count == 1) edge->faces[1] = t;
                ++edge->count;
            }
        }
        bucketBegin_[vertexCount] = static_cast<std::uint32_t>(edges_.size());
    }

    [[nodiscard]] const Edge* find(std::uint64_t key) const {
        const auto low = static_cast<std::uint32_t>(key >> 32);
        if (low + 1 < bucketBegin_.size()) {
            for (std::uint32_t e = bucketBegin_[low]; e < bucketBegin_[low + 1]; ++e) {
                if (edges_[e].key == key && edges_[e].count > 0) return &edges_[e];
            }
        }
        for (const Edge& e : created_) {
            if (e.key == key && e.count > 0) return &e;
        }
        return nullptr;
    }

    /// Records that constraint `index` lies on edge `key` (if a cap triangle has that edge).
    void markConstraint(std::uint64_t key, std::uint32_t index) {
        Edge* edge = mutableFind(key);
        if (edge != nullptr && edge->constraint == ~0u) edge->constraint = index;
    }

    /// t1 = (p, q, x) and t2 = (q, p, y) became (x, p, y) and (y, q, x) (see flipEdge).
    void flipped(std::uint32_t t1, std::uint32_t t2, const std::array<std::uint32_t, 3>& now1,
                 const std::array<std::uint32_t, 3>& now2) {
        const std::uint32_t x = now1[0], p = now1[1], y = now1[2], q = now2[1];
        mutableFind(edgeKey(p, q))->count = 0;
        moveFace(edgeKey(q, x), t1, t2);
        moveFace(edgeKey(p, y), t2, t1);
        created_.push_back({edgeKey(x, y), {std::min(t1, t2), std::max(t1, t2)}, 2});
    }

    /// Calls f(edge) for every edge between two triangles.
    template <typename F>
    void forEachShared(F&& f) const {
        for (const std::vector<Edge>* list : {&edges_, &created_}) {
            for (const Edge& e : *list) {
                if (e.count == 2) f(e);
            }
        }
    }

private:
    Edge* mutableFind(std::uint64_t key) { return const_cast<Edge*>(find(key)); }

    void moveFace(std::uint64_t key, std::uint32_t from, std::uint32_t to) {
        Edge* edge = mutableFind(key);
        if (edge == nullptr) return;
        for (std::uint32_t& face : edge->faces) {
            if (face == from) {
                face = to;
                break;
            }
        }
        if (edge->count == 2 && edge->faces[0] > edge->faces[1]) std::swap(edge->faces[0], edge->faces[1]);
    }

    std::vector<Edge> edges_;                 // grouped by lower vertex
    std::vector<std::uint32_t> bucketBegin_;  // per vertex: its first edge in edges_
    std::vector<Edge> created_;               // edges made by flips (few)
};

class CapBuilder {
public:
    CapBuilder(const RuledSurface& surface, const LoopGeometry& loops, const CapOptions& options)
        : surface_(surface), loops_(loops), options_(options), scale_(domainScale(surface, loops)) {}

    CapResult build(const CapMeshSideSource& meshSide) {
        CapResult result;
        addLoopVertices();
        addGridVertices();
        std::optional<EdgeFaces> edgeFaces;
        CapMeshSide side;
        for (int pass = 0; pass < kTriangulationPasses; ++pass) {
            std::vector<glm::dvec2> planar;
            if (!triangulate(planar, result)) return result;
            if (pass == 0) {
                side = meshSide();
                if (side.segmentNormals == nullptr || side.pieceEdges == nullptr) {
                    result.status = CapStatus::Cancelled;
                    result.message = "the caps were cancelled: the split gave no boundary";
                    return result;
                }
            }
            const std::vector<std::array<std::uint32_t, 2>>& pieceEdges = *side.pieceEdges;
            edgeFaces.emplace(cap_.triangles, cap_.positions.size());
            for (std::uint32_t c = 0; c < constraintKeys_.size(); ++c) edgeFaces->markConstraint(constraintKeys_[c].key, c);
            flipAwayFrom(pieceEdges, planar, *edgeFaces);
            if (pass + 1 == kTriangulationPasses) break;
            const bool split = pass == 0 && splitRemainingPieceEdges(pieceEdges, planar, *edgeFaces);
            const bool degenerate = addPointsInDegenerateTriangles(planar);
            const bool strayed = addPointsWhereTheCapLeavesTheSurface(planar);
            if (!split && !degenerate && !strayed) break;
            cap_.triangles.clear();
        }
        findRegions(*edgeFaces);
        if (!insideAgreesWithMesh(*side.segmentNormals)) {
            result.status = CapStatus::InsideMismatch;
            result.message = "the loops' inside (even-odd) disagrees with the mesh's normals";
            return result;
        }
        liftAttributes();
        result.cap = std::move(cap_);
        return result;
    }

private:
    // The inside triangles of the constrained Delaunay triangulation of the
    // cap vertices, into cap_.triangles; `planar` gets the points as
    // triangulated (scaled Ω, folds untangled).
    bool triangulate(std::vector<glm::dvec2>& planar, CapResult& result) {
        detail::CdtInput input;
        input.points.reserve(cap_.parameters.size());
        for (const glm::dvec2& p : cap_.parameters) input.points.push_back(scale_.toScaled(p));
        input.segments = constraints_;
        detail::CdtResult cdt = detail::triangulateConstrained(input);
        for (int attempt = 0; attempt < kUntangleAttempts && cdt.status == detail::CdtStatus::CrossingSegments; ++attempt) {
            if (!untangleLocalCrossings(input.points) && !separateCrossingLoops(input.points)) break;
            cdt = detail::triangulateConstrained(input);
        }
        if (cdt.status != detail::CdtStatus::Ok) {
            result.status = CapStatus::TriangulationFailed;
            result.message = "cap triangulation failed: " + cdt.message;
            return false;
        }
        for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
            if (cdt.depth[t] % 2 == 1) cap_.triangles.push_back(cdt.triangles[t]);
        }
        planar = std::move(input.points);
        return true;
    }

    // A cap edge that is also a piece edge and could not be flipped away (its
    // quadrilateral is not convex: the loop runs off a mesh edge and back, and
    // the cap would hinge on that edge) gets a Steiner point at its middle in
    // Ω, on the surface, so that the next triangulation has no such edge.
    // Returns whether any was added.
    bool splitRemainingPieceEdges(const std::vector<std::array<std::uint32_t, 2>>& pieceEdges,
                                  const std::vector<glm::dvec2>& planar, const EdgeFaces& edgeFaces) {
        bool added = false;
        for (const auto& [a, b] : pieceEdges) {
            const EdgeFaces::Edge* edge = edgeFaces.find(edgeKey(a, b));
            if (edge == nullptr || edge->count != 2) continue;
            const glm::dvec2 uv = scale_.toParameters(0.5 * (planar[a] + planar[b]));
            cap_.parameters.push_back(uv);
            cap_.positions.push_back(surface_.point(uv.x, uv.y));
            ++cap_.gridVertices;
            added = true;
        }
        return added;
    }

    // A cap triangle below options_.degenerateArea (three close, nearly
    // collinear loop points where the loop turns tightly) gets a Steiner
    // point at its circumcentre in Ω when that lies inside the cap, clear of
    // the loop segments and of every cap vertex (those added too): the next
    // Delaunay triangulation then joins those loop points to it instead of
    // to each other. Returns whether any was added.
    bool addPointsInDegenerateTriangles(const std::vector<glm::dvec2>& planar) {
        if (!(options_.degenerateArea > 0.0)) return false;
        const std::size_t firstAdded = cap_.parameters.size();
        const double twiceArea = 2.0 * options_.degenerateArea;  // compared squared: no root per triangle
        std::vector<glm::dvec2> added;
        for (const auto& tri : cap_.triangles) {
            const glm::dvec3& a = cap_.positions[tri[0]];
            const glm::dvec3 normal = glm::cross(cap_.positions[tri[1]] - a, cap_.positions[tri[2]] - a);
            if (glm::dot(normal, normal) >= twiceArea * twiceArea) continue;
            const std::optional<glm::dvec2> centre = circumcentre(planar[tri[0]], planar[tri[1]], planar[tri[2]]);
            if (!centre) continue;
            const double clearance = kSliverPointClearance * glm::length(*centre - planar[tri[0]]);
            // Behind a loop segment a vertex can sit inside the circumcircle.
            auto near = [&](const glm::dvec2& q) { return glm::length(q - *centre) < clearance; };
            const bool crowded = std::any_of(added.begin(), added.end(), near) || std::any_of(planar.begin(), planar.end(), near);
            if (crowded || !insideCap(*centre, planar) || nearLoop(*centre, planar, clearance)) continue;
            added.push_back(*centre);
            const glm::dvec2 uv = scale_.toParameters(*centre);
            cap_.parameters.push_back(uv);
            cap_.positions.push_back(surface_.point(uv.x, uv.y));
            ++cap_.gridVertices;
        }
        return cap_.parameters.size() > firstAdded;
    }

    // A cap triangle of three loop points whose middle is farther than
    // options_.flatTolerance from the surface gets a Steiner point on the
    // surface at its middle in Ω (inside the triangle, so inside the cap).
    // Grid points keep the other triangles within the tolerance. Returns
    // whether any was added.
    bool addPointsWhereTheCapLeavesTheSurface(const std::vector<glm::dvec2>& planar) {
        if (!(options_.flatTolerance > 0.0)) return false;
        const std::size_t firstAdded = cap_.parameters.size();
        const auto loopPoints = static_cast<std::uint32_t>(loops_.pointCount());
        for (const auto& tri : cap_.triangles) {
            if (tri[0] >= loopPoints || tri[1] >= loopPoints || tri[2] >= loopPoints) continue;
            const glm::dvec2 uv = scale_.toParameters((planar[tri[0]] + planar[tri[1]] + planar[tri[2]]) / 3.0);
            const glm::dvec3 onSurface = surface_.point(uv.x, uv.y);
            const glm::dvec3 flat = (cap_.positions[tri[0]] + cap_.positions[tri[1]] + cap_.positions[tri[2]]) / 3.0;
            if (glm::length(onSurface - flat) <= options_.flatTolerance) continue;
            cap_.parameters.push_back(uv);
            cap_.positions.push_back(onSurface);
            ++cap_.gridVertices;
        }
        return cap_.parameters.size() > firstAdded;
    }

    static std::optional<glm::dvec2> circumcentre(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
        const glm::dvec2 ab = b - a, ac = c - a;
        const double twiceArea = 2.0 * (ab.x * ac.y - ab.y * ac.x);
        if (!(std::abs(twiceArea) > 0.0)) return std::nullopt;
        const double ab2 = glm::dot(ab, ab), ac2 = glm::dot(ac, ac);
        const glm::dvec2 offset((ac.y * ab2 - ab.y * ac2) / twiceArea, (ab.x * ac2 - ac.x * ab2) / twiceArea);
        if (!std::isfinite(offset.x) || !std::isfinite(offset.y)) return std::nullopt;
        return a + offset;
    }

    // Whether p lies strictly inside one of the (inside) cap triangles.
    bool insideCap(const glm::dvec2& p, const std::vector<glm::dvec2>& planar) const {
        auto side = [&](std::uint32_t i, std::uint32_t j) {
            const glm::dvec2 e = planar[j] - planar[i], f = p - planar[i];
            return e.x * f.y - e.y * f.x;
        };
        return std::any_of(cap_.triangles.begin(), cap_.triangles.end(), [&](const std::array<std::uint32_t, 3>& t) {
            return side(t[0], t[1]) > 0.0 && side(t[1], t[2]) > 0.0 && side(t[2], t[0]) > 0.0;
        });
    }

    bool nearLoop(const glm::dvec2& p, const std::vector<glm::dvec2>& planar, double clearance) const {
        return std::any_of(constraints_.begin(), constraints_.end(), [&](const std::array<std::uint32_t, 2>& c) {
            return distanceToSegment(p, {planar[c[0]], planar[c[1]]}) < clearance;
        });
    }

    void addLoopVertices() {
        cap_.loopOffset = loops_.offsets();
        const std::size_t loopPoints = loops_.pointCount();
        cap_.positions.reserve(loopPoints);
        cap_.parameters.reserve(loopPoints);
        constraints_.reserve(loopPoints);
        constraintKeys_.reserve(loopPoints);
        for (std::size_t l = 0; l < loops_.points.size(); ++l) {
            const std::uint32_t offset = cap_.loopOffset[l];
            const std::size_t n = loops_.points[l].size();
            for (std::size_t i = 0; i < n; ++i) {
                cap_.positions.push_back(loops_.points[l][i]);
                cap_.parameters.push_back(loops_.parameters[l][i]);
                constraints_.push_back({offset + static_cast<std::uint32_t>(i), offset + static_cast<std::uint32_t>(detail::nextInRing(i, n))});
                constraintKeys_.push_back({edgeKey(constraints_.back()[0], constraints_.back()[1]),
                                           static_cast<std::uint32_t>(l), static_cast<std::uint32_t>(i)});
            }
        }
        // One entry per edge, the first listed (a loop of two points lists its edge twice). The keys come
        // sorted but for each loop's closing segment (node 0 with the last), which belongs second in its
        // loop: a stable insertion sort moves it there in one pass, where a merge sort costs n log n.
        for (std::size_t i = 1; i < constraintKeys_.size(); ++i) {
            const ConstraintKey moving = constraintKeys_[i];
            std::size_t j = i;
            for (; j > 0 && constraintKeys_[j - 1].key > moving.key; --j) constraintKeys_[j] = constraintKeys_[j - 1];
            constraintKeys_[j] = moving;
        }
        constraintKeys_.erase(std::unique(constraintKeys_.begin(), constraintKeys_.end(),
                                          [](const ConstraintKey& x, const ConstraintKey& y) { return x.key == y.key; }),
                              constraintKeys_.end());
    }


    void addGridVertices() {
        std::vector<Segment> segments;
        segments.reserve(constraints_.size());
        glm::dvec2 lo(1e300), hi(-1e300);
        double length3d = 0.0;
        for (const auto& [a, b] : constraints_) {
            segments.push_back({scale_.toScaled(cap_.parameters[a]), scale_.toScaled(cap_.parameters[b])});
            lo = glm::min(lo, segments.back().a);
            hi = glm::max(hi, segments.back().a);
            length3d += glm::length(cap_.positions[b] - cap_.positions[a]);
        }
        if (segments.empty()) return;
        double spacing = options_.resolution > 0        ? std::max(hi.x - lo.x, hi.y - lo.y) / options_.resolution
                         : options_.automaticSpacing > 0.0 ? options_.automaticSpacing
                                                           : length3d / double(segments.size());
        if (options_.resolution <= 0) {
            spacing = std::max(spacing, bendingSpacing(surface_, scale_, lo, hi, options_.chordTolerance));
            if (!std::isfinite(spacing)) return;  // a flat cap: its loops alone triangulate it exactly
        }
        GridPoints grid = gridPoints(segments, spacing, lo, hi);
        firstGridVertex_ = cap_.parameters.size();
        gridColumns_ = std::move(grid.columns);
        gridColumnCount_ = grid.columnCount;
        // surface_.point(u, v), its directrix point evaluated once per column.
        PerColumn<glm::dvec3> curveAt(gridColumnCount_);
        for (std::size_t i = 0; i < grid.points.size(); ++i) {
            const glm::dvec2 uv = scale_.toParameters(grid.points[i]);
            const glm::dvec3& c = curveAt.get(gridColumns_[i], [&] { return evaluate(surface_.curve, uv.x); });
            cap_.parameters.push_back(uv);
            cap_.positions.push_back(surface_.pointFrom(c, uv.y));
            ++cap_.gridVertices;
        }
    }

    // Where a cut grazes the mesh (the view ray along the surface) the loop
    // folds over in (u, v), and its straight pieces there can cross each
    // other even though the loop itself is simple. The domain positions of a
    // few loop points next to such a crossing are smoothed along the loop;
    // their 3D positions (the cap's real vertices) stay exact, so the cap
    // stays watertight. Returns whether anything was moved.
    bool untangleLocalCrossings(std::vector<glm::dvec2>& planar) const {
        bool moved = false;
        for (std::size_t l = 0; l < loops_.points.size(); ++l) {
            const std::size_t n = loops_.points[l].size();
            const std::uint32_t offset = cap_.loopOffset[l];
            auto at = [&](std::size_t i) -> glm::dvec2& { return planar[offset + i % n]; };
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t gap = 2; gap <= kUntangleReach && gap + 1 < n; ++gap) {
                    if (!segmentsCross(at(i), at(i + 1), at(i + gap), at(i + gap + 1))) continue;
                    for (int pass = 0; pass < 4; ++pass) {
                        for (std::size_t k = i + 1; k <= i + gap; ++k) at(k) = 0.5 * (at(k - 1) + at(k + 1));
                    }
                    moved = true;
                }
            }
        }
        return moved;
    }

    // Two loops whose true curves run closer together than one of them
    // sags between its points (a cut running 0.006 from a face it follows,
    // the loop on the face sampled at chords 2 units of v long: calibration
    // cube soak seed 396770) cross in Ω although the curves do not: a point
    // of one loop lies across a segment of the other, with both its
    // neighbours on the near side. Its domain position is reflected across
    // that segment's line, to its neighbours' side (its 3D position, the
    // cap's real vertex, stays exact, so the cap stays watertight). Returns
    // whether anything was moved.
    bool separateCrossingLoops(std::vector<glm::dvec2>& planar) const {
        const std::vector<detail::SegmentCrossing> crossings = detail::segmentCrossings(planar, constraints_, 0.0);
        bool moved = false;
        for (const detail::SegmentCrossing& crossing : crossings) {
            for (const auto& [segment, other] : {std::pair(crossing.first, crossing.second),
                                                 std::pair(crossing.second, crossing.first)}) {
                for (const std::uint32_t point : constraints_[other]) {
                    if (const std::optional<glm::dvec2> across = reflectedAcross(planar, point, constraints_[segment])) {
                        planar[point] = *across;
                        moved = true;
                        break;
                    }
                }
            }
        }
        return moved;
    }

    // Loop point p reflected across the line of segment s, when p lies across
    // s (its foot inside s) from both its loop neighbours.
    [[nodiscard]] std::optional<glm::dvec2> reflectedAcross(const std::vector<glm::dvec2>& planar, std::uint32_t p,
                                                            const std::array<std::uint32_t, 2>& s) const {
        const glm::dvec2 a = planar[s[0]], b = planar[s[1]], d = b - a;
        const double length2 = glm::dot(d, d);
        if (!(length2 > 0.0)) return std::nullopt;
        const double t = glm::dot(planar[p] - a, d) / length2;
        if (!(t > 0.0 && t < 1.0)) return std::nullopt;
        const auto sideOf = [&](std::uint32_t q) { return d.x * (planar[q].y - a.y) - d.y * (planar[q].x - a.x); };
        const auto [previous, next] = loopNeighbours(p);
        const double here = sideOf(p);
        if (!(here * sideOf(previous) < 0.0 && here * sideOf(next) < 0.0)) return std::nullopt;
        const glm::dvec2 foot = a + t * d;
        return 2.0 * foot - planar[p];
    }

    [[nodiscard]] std::pair<std::uint32_t, std::uint32_t> loopNeighbours(std::uint32_t p) const {
        const auto loop = static_cast<std::size_t>(
            std::upper_bound(cap_.loopOffset.begin(), cap_.loopOffset.end(), p) - cap_.loopOffset.begin() - 1);
        const std::uint32_t first = cap_.loopOffset[loop];
        const auto n = static_cast<std::uint32_t>(loops_.points[loop].size());
        return {first + (p - first + n - 1) % n, first + (p - first + 1) % n};
    }

    static bool segmentsCross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
        auto side = [](const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
            return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
        };
        const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
        return ((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0));
    }

    // Replaces each cap edge that is also a piece edge by the other diagonal
    // of its two triangles, when their quadrilateral is strictly convex in Ω.
    void flipAwayFrom(const std::vector<std::array<std::uint32_t, 2>>& pieceEdges, const std::vector<glm::dvec2>& planar,
                      EdgeFaces& edgeFaces) {
        for (const auto& [a, b] : pieceEdges) {
            const EdgeFaces::Edge* edge = edgeFaces.find(edgeKey(a, b));
            if (edge == nullptr || edge->count != 2) continue;
            const auto [t1, t2] = edge->faces;
            if (flipEdge(cap_.triangles[t1], cap_.triangles[t2], a, b, planar)) {
                edgeFaces.flipped(t1, t2, cap_.triangles[t1], cap_.triangles[t2]);
            }
        }
    }

    // t1 and t2 share the edge a-b; replaces it by the other diagonal when the
    // quadrilateral is strictly convex in Ω. Returns whether it flipped.
    static bool flipEdge(std::array<std::uint32_t, 3>& t1, std::array<std::uint32_t, 3>& t2, std::uint32_t a,
                         std::uint32_t b, const std::vector<glm::dvec2>& planar) {
        auto cross = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
            const glm::dvec2 pq = planar[q] - planar[p], pr = planar[r] - planar[p];
            return pq.x * pr.y - pq.y * pr.x;
        };
        while (!((t1[0] == a && t1[1] == b) || (t1[0] == b && t1[1] == a))) std::rotate(t1.begin(), t1.begin() + 1, t1.end());
        const std::uint32_t p = t1[0], q = t1[1], x = t1[2];
        std::uint32_t y = t2[0];
        for (std::uint32_t v : t2) {
            if (v != p && v != q) y = v;
        }
        // t1 = (p, q, x) counter-clockwise, so t2 = (q, p, y): the quad is p, y, q, x.
        if (!(cross(x, p, y) > 0.0 && cross(y, q, x) > 0.0)) return false;
        t1 = {x, p, y};
        t2 = {y, q, x};
        return true;
    }

    // Regions: inside triangles connected across unconstrained edges.
    void findRegions(const EdgeFaces& edgeFaces) {
        const std::size_t count = cap_.triangles.size();
        detail::UnionFind regions(count);
        edgeFaces.forEachShared([&](const EdgeFaces::Edge& edge) {
            if (edge.constraint == ~0u) regions.unite(edge.faces[0], edge.faces[1]);
        });
        // Regions numbered in order of their first triangle.
        std::vector<std::uint32_t> regionOfRoot(count, ~0u);
        std::uint32_t regionCount = 0;
        cap_.triangleRegion.resize(count);
        for (std::uint32_t t = 0; t < count; ++t) {
            std::uint32_t& region = regionOfRoot[regions.find(t)];
            if (region == ~0u) region = regionCount++;
            cap_.triangleRegion[t] = region;
        }
        cap_.regions.resize(regionCount);
        boundaryFace_.assign(constraints_.size(), ~0u);
        // A loop segment joins two loop points, the first cap vertices: an edge to a Steiner point is none.
        const auto loopPoints = static_cast<std::uint32_t>(loops_.pointCount());
        for (std::uint32_t t = 0; t < count; ++t) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = cap_.triangles[t][k], b = cap_.triangles[t][(k + 1) % 3];
                if (a >= loopPoints || b >= loopPoints) continue;
                const EdgeFaces::Edge* edge = edgeFaces.find(edgeKey(a, b));
                if (edge == nullptr || edge->constraint == ~0u) continue;
                const ConstraintKey* constraint = &constraintKeys_[edge->constraint];
                const std::uint32_t loop = constraint->loop, node = constraint->node;
                boundaryFace_[cap_.loopOffset[loop] + node] = t;
                Cap::Region& region = cap_.regions[cap_.triangleRegion[t]];
                const bool known = std::any_of(region.boundaries.begin(), region.boundaries.end(),
                                               [wanted = loop](const Cap::Boundary& b2) { return b2.loop == wanted; });
                // The triangle walks a -> b counter-clockwise: the region is left of a -> b.
                const bool left = a == cap_.loopOffset[loop] + node;
                if (!known) region.boundaries.push_back({loop, left});
            }
        }
    }

    // At each loop segment, the direction into the region (on the surface)
    // must point into the solid: against the mesh's outward normal. A loop
    // lying in the mesh's faces (every cosine below kFlatLoopCosine) has no
    // vote: its cap is flat in a face and either side is as good.
    bool insideAgreesWithMesh(const std::vector<std::vector<glm::dvec3>>& segmentNormals) const {
        for (std::size_t l = 0; l < loops_.points.size(); ++l) {
            double vote = 0.0, steepest = 0.0;
            const std::size_t n = loops_.points[l].size();
            for (std::size_t i = 0; i < n && l < segmentNormals.size(); ++i) {
                const std::uint32_t segment = cap_.loopOffset[l] + static_cast<std::uint32_t>(i);
                const std::uint32_t face = boundaryFace_[segment];
                if (face == ~0u) return false;  // a loop segment with no cap on either side
                const auto& tri = cap_.triangles[face];
                std::uint32_t third = tri[0];
                for (std::uint32_t v : tri) {
                    if (v != constraints_[segment][0] && v != constraints_[segment][1]) third = v;
                }
                const glm::dvec3 middle = 0.5 * (cap_.positions[constraints_[segment][0]] + cap_.positions[constraints_[segment][1]]);
                const glm::dvec3 inward = cap_.positions[third] - middle;
                const glm::dvec3& normal = segmentNormals[l][i];
                const double lengths = glm::length(inward) * glm::length(normal);
                if (!(lengths > 0.0)) continue;
                const double cosine = glm::dot(inward, normal) / lengths;
                vote += cosine;
                steepest = std::max(steepest, std::abs(cosine));
            }
            if (vote > 0.0 && steepest > kFlatLoopCosine) return false;
        }
        return true;
    }

    // What a vertex's attributes take from its u alone (partialU before its
    // v, partialV, the arc length), the same for a grid column's vertices.
    struct AlongU {
        glm::dvec3 curveDerivative, dv;
        double along = 0.0;
    };
    [[nodiscard]] AlongU alongU(const ArcLength& arc, double u) const {
        return {surface_.curveDerivative(u), partialV(surface_, u), arc.at(u)};
    }

    void liftAttributes() {
        const ArcLength arc(surface_);
        const std::size_t n = cap_.positions.size();
        cap_.normals.resize(n);
        cap_.uvs.resize(n);
        cap_.tangents.resize(n);
        PerColumn<AlongU> columnAlongU(gridColumnCount_);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec2& p = cap_.parameters[i];
            const bool onGrid = i >= firstGridVertex_ && i - firstGridVertex_ < gridColumns_.size();
            const AlongU atU = onGrid ? columnAlongU.get(gridColumns_[i - firstGridVertex_], [&] { return alongU(arc, p.x); })
                                      : alongU(arc, p.x);
            const glm::dvec3 du = partialUFrom(surface_, atU.curveDerivative, p.y);
            const glm::dvec3& dv = atU.dv;
            const glm::dvec3 normal = glm::cross(du, dv);
            const double length = glm::length(normal);
            cap_.normals[i] = length > 0.0 ? glm::vec3(normal / length) : glm::vec3(0.0f, 0.0f, 1.0f);
            const double along = atU.along;
            const double generator = p.y * glm::length(dv);
            cap_.uvs[i] = glm::vec2(static_cast<float>(along * options_.uvScale), static_cast<float>(generator * options_.uvScale));
            const double duLength = glm::length(du);
            const glm::dvec3 tangent = duLength > 0.0 ? du / duLength : glm::dvec3(1.0, 0.0, 0.0);
            cap_.tangents[i] = glm::vec4(glm::vec3(tangent), 1.0f);
        }
    }

    const RuledSurface& surface_;
    const LoopGeometry& loops_;
    const CapOptions& options_;
    DomainScale scale_;
    Cap cap_;
    std::vector<std::array<std::uint32_t, 2>> constraints_;
    std::vector<ConstraintKey> constraintKeys_;  // sorted by key, one per loop segment's edge
    std::vector<std::uint32_t> boundaryFace_;  // per constraint: the inside triangle on it
    // The grid's vertices: cap_ vertices [firstGridVertex_, + gridColumns_.size()), by column.
    std::size_t firstGridVertex_ = 0;
    std::vector<std::uint32_t> gridColumns_;
    std::size_t gridColumnCount_ = 0;
};

}  // namespace

CapResult buildCaps(const RuledSurface& surface, const LoopGeometry& loops,
                    const std::vector<std::vector<glm::dvec3>>& segmentNormals,
                    const std::vector<std::array<std::uint32_t, 2>>& pieceEdges, const CapOptions& options) {
    return buildCaps(surface, loops, [&] { return CapMeshSide{&segmentNormals, &pieceEdges}; }, options);
}

CapResult buildCaps(const RuledSurface& surface, const LoopGeometry& loops, const CapMeshSideSource& meshSide,
                    const CapOptions& options) {
    CapBuilder builder(surface, loops, options);
    return builder.build(meshSide);
}

}  // namespace freecut
