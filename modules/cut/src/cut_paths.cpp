#include "freecut/cut/cut_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/split.h"
#include "freecut/cut/tolerances.h"

#include "background.h"
#include "edge_key_table.h"
#include "ring_index.h"

namespace freecut {

namespace {

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t low = std::min(a, b), high = std::max(a, b);
    return (static_cast<std::uint64_t>(low) << 32) | high;
}

/// A chord whose deviation bound is below this fraction of the chord
/// tolerance is left straight unsampled (straightWithinTolerance): the bound
/// is exact, and the other half keeps rounding in the sampled test from ever
/// deciding otherwise.
constexpr double kStraightBoundMargin = 0.5;

/// Scratch capacity that covers the hits on an edge and the events of
/// almost every triangle (two for a triangle a loop crosses once): the
/// buffers rarely grow.
constexpr std::size_t kTypicalEvents = 8;

/// Below this many candidates a cut's edges are crossed and its triangles
/// traced on its own thread: handing them over would cost more than it saves.
constexpr std::size_t kParallelCandidates = 256;

// Crossings of every candidate edge, computed once per undirected welded
// edge, in the order a pass over the candidates meets the edges (each from
// its first candidate triangle). Two ways to find an edge's first triangle:
// with a simple-edged topology (SplitTopology::simpleEdges) through the
// triangles' neighbours, so that both threads gather their parts' edges;
// else by a table of the edges met so far, on one thread.
class EdgeCrossingTable {
public:
    struct Range {
        std::uint32_t begin = 0, end = 0;
    };

    /// `topology`: null, or the mesh's (splitTopology).
    void build(const Mesh& mesh, const Welding& welding, const SplitTopology* topology, const CandidateResult& candidates,
               const RuledSurface& surface, const SurfaceImage& image, const CutPathOptions& options, CutPaths& paths) {
        mesh_ = &mesh;
        welding_ = &welding;
        candidates_ = &candidates.triangles;
        const EdgeCrosser crosser{surface, image, options.snapDistance, options.newtonReference};
        const bool parallel = options.parallel && candidates.triangles.size() >= kParallelCandidates;
        if (topology != nullptr && topology->simpleEdges) {
            topology_ = topology;
            markCandidates(mesh.triangleCount());
            cornerRanges_.assign(3 * candidates.triangles.size(), Range{});
            const detail::PartRanges parts(candidates.triangles.size(), kMinPartCandidates, parallel);
            crossInParts(crosser, parts.size(), parallel, paths, [&](std::size_t part, std::vector<EdgeJob>& jobs) {
                jobs.reserve(kOwnedEdgesPerCandidate * (parts.end(part) - parts.begin(part)));
                for (std::size_t i = parts.begin(part); i < parts.end(part); ++i) gatherOwnedEdges(i, jobs);
            });
            return;
        }
        // Room for three edges per candidate, the most there can be: the
        // table never grows, so the jobs can point at their ranges.
        ranges_ = detail::EdgeKeyTable<Range>(candidates.triangles.size() * 3);
        const std::size_t slots = ranges_.slotCount();
        std::vector<EdgeJob> jobs;
        jobs.reserve(candidates.triangles.size() * kOwnedEdgesPerCandidate);
        for (std::uint32_t t : candidates.triangles) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t ia = mesh.indices[3 * t + k];
                const std::uint32_t ib = mesh.indices[3 * t + (k + 1) % 3];
                const std::uint32_t a = welding.canonical[ia], b = welding.canonical[ib];
                if (a == b) continue;
                auto [range, inserted] = ranges_.tryEmplace(edgeKey(a, b));
                if (inserted) jobs.push_back(makeJob(ia, ib, a, b, range));
            }
        }
        FREECUT_ASSERT(ranges_.slotCount() == slots, "the edge table is sized for every candidate edge");
        const detail::PartRanges parts(jobs.size(), kMinPartCandidates, parallel);
        crossInParts(crosser, parts.size(), parallel, paths, [&](std::size_t part, std::vector<EdgeJob>& out) {
            out.assign(jobs.begin() + static_cast<std::ptrdiff_t>(parts.begin(part)),
                       jobs.begin() + static_cast<std::ptrdiff_t>(parts.end(part)));
        });
    }

    /// The crossings on the edge (a, b) (welded) of candidate `candidate`'s corner k.
    [[nodiscard]] Range find(std::size_t candidate, int k, std::uint32_t a, std::uint32_t b) const {
        if (topology_ == nullptr) {
            const Range* range = ranges_.find(edgeKey(a, b));
            return range == nullptr ? Range{} : *range;
        }
        const std::uint32_t t = (*candidates_)[candidate];
        if (ownsEdge(t, k)) return cornerRanges_[3 * candidate + k];
        // The neighbour owns it: an earlier candidate (they are in increasing order).
        const std::uint32_t n = topology_->neighbours[3 * std::size_t{t} + k];
        const auto first = candidates_->begin();
        const std::size_t owner = static_cast<std::size_t>(std::lower_bound(first, first + candidate, n) - first);
        const std::uint64_t key = edgeKey(a, b);
        for (int j = 0; j < 3; ++j) {
            if (topology_->neighbours[3 * std::size_t{n} + j] == t && edgeKey(weldedCorner(n, j), weldedCorner(n, (j + 1) % 3)) == key) {
                return cornerRanges_[3 * owner + j];
            }
        }
        FREECUT_ASSERT(false, "a triangle's neighbour across an edge has that edge");
        return {};
    }

private:
    struct EdgeJob {
        std::uint32_t low, high;
        const glm::dvec3* p;  // the low end's position
        const glm::dvec3* q;
        Range* range;         // the edge's entry in ranges_ or cornerRanges_
    };

    struct CrossingScratch {
        explicit CrossingScratch(std::size_t spanCount) {
            spans.reserve(spanCount);
            hits.reserve(kTypicalEvents);
        }
        std::vector<std::uint32_t> spans;
        std::vector<LineHit> hits;
    };

    // An edge's crossings with the surface, snapped to its ends within the snap distance.
    struct EdgeCrosser {
        const RuledSurface& surface;
        const SurfaceImage& image;
        double snapDistance;
        bool newton;

        void append(const EdgeJob& job, CrossingScratch& scratch, std::vector<EdgeCrossing>& out) const {
            const glm::dvec3& p = *job.p;
            const glm::dvec3& q = *job.q;
            const glm::dvec3 d = q - p;
            scratch.spans.clear();
            glm::dvec2 ip, iq;
            if (image.project(p, ip) && image.project(q, iq)) {
                ImageBox box;
                box.expand(ip);
                box.expand(iq);
                image.spansOverlapping(box, scratch.spans);
            } else {
                for (std::uint32_t s = 0; s < surface.spans.size(); ++s) scratch.spans.push_back(s);
            }
            scratch.hits.clear();
            if (newton) {
                scratch.hits = intersectLineNewton(surface, p, d);
            } else {
                intersectLineSpans(surface, p, d, scratch.spans, scratch.hits);
            }
            const double length = glm::length(d);
            const double snapT = length > 0.0 ? snapDistance / length : 0.0;
            for (LineHit hit : scratch.hits) {
                if (hit.t < -snapT || hit.t > 1.0 + snapT) continue;
                if (hit.t <= snapT) {
                    hit.t = 0.0;
                    hit.point = p;
                } else if (hit.t >= 1.0 - snapT) {
                    hit.t = 1.0;
                    hit.point = q;
                }
                out.push_back({job.low, job.high, hit});
            }
        }
    };

    /// Room for each candidate's edges in a job list: an edge is shared by
    /// two candidates where the cut crosses it, so a candidate has about 1.5
    /// edges of its own; 2 leaves a margin without the 3 a bound would take.
    static constexpr std::size_t kOwnedEdgesPerCandidate = 2;

    /// The fewest candidates (or their edges) a part of the crossings gets
    /// (detail::guidedPartEnds): ~4 us of work against ~1 us of queuing it.
    static constexpr std::size_t kMinPartCandidates = 16;

    /// The job for edge (ia, ib) (stored vertices, welded a != b).
    EdgeJob makeJob(std::uint32_t ia, std::uint32_t ib, std::uint32_t a, std::uint32_t b, Range* range) const {
        const bool aLow = a < b;
        return {std::min(a, b), std::max(a, b), &mesh_->positions[aLow ? ia : ib], &mesh_->positions[aLow ? ib : ia], range};
    }

    [[nodiscard]] std::uint32_t weldedCorner(std::uint32_t t, int k) const {
        return welding_->canonical[mesh_->indices[3 * std::size_t{t} + k]];
    }

    void markCandidates(std::size_t triangleCount) {
        isCandidate_.assign((triangleCount + 63) / 64, 0);
        for (std::uint32_t t : *candidates_) isCandidate_[t >> 6] |= std::uint64_t{1} << (t & 63);
    }

    /// Whether candidate t crosses its corner-k edge: whether it is the
    /// edge's first candidate, as no neighbour across it is an earlier one
    /// (with simple edges a triangle without a neighbour there is the edge's only one).
    [[nodiscard]] bool ownsEdge(std::uint32_t t, int k) const {
        const std::uint32_t n = topology_->neighbours[3 * std::size_t{t} + k];
        return n == ~0u || n > t || ((isCandidate_[n >> 6] >> (n & 63)) & 1U) == 0;
    }

    void gatherOwnedEdges(std::size_t candidate, std::vector<EdgeJob>& jobs) {
        const std::uint32_t t = (*candidates_)[candidate];
        const std::uint32_t* stored = &mesh_->indices[3 * std::size_t{t}];
        const std::uint32_t welded[3] = {welding_->canonical[stored[0]], welding_->canonical[stored[1]],
                                         welding_->canonical[stored[2]]};
        for (int k = 0; k < 3; ++k) {
            if (ownsEdge(t, k)) {
                const int next = detail::nextInRing(k, 3);
                jobs.push_back(makeJob(stored[k], stored[next], welded[k], welded[next], &cornerRanges_[3 * candidate + k]));
            }
        }
    }

    // Each part's jobs, gathered by `gather(part, jobs)`, crossed on either
    // thread (one part on this one when not parallel), then their crossings
    // appended in part order: the order of the jobs, as one pass makes them.
    template <typename Gather>
    void crossInParts(const EdgeCrosser& crosser, std::size_t partCount, bool parallel, CutPaths& paths, const Gather& gather) {
        struct Part {
            std::vector<EdgeCrossing> crossings;
            std::vector<EdgeJob> jobs;
            std::vector<std::uint32_t> ends;  // per job: its crossings' end in `crossings`
        };
        std::vector<detail::CacheLinePadded<Part>> parts(partCount);
        // The first part fills the paths' own (reserved) array: it needs no copy.
        parts[0].value.crossings = std::move(paths.crossings);
        {
            detail::TaskGroup tasks(parallel);
            for (std::size_t part = 0; part < partCount; ++part) {
                tasks.run([&, part] {
                    CrossingScratch scratch(crosser.surface.spans.size());
                    Part& out = parts[part].value;
                    gather(part, out.jobs);
                    out.ends.reserve(out.jobs.size());
                    for (const EdgeJob& job : out.jobs) {
                        crosser.append(job, scratch, out.crossings);
                        out.ends.push_back(static_cast<std::uint32_t>(out.crossings.size()));
                    }
                });
            }
            tasks.wait();
        }
        paths.crossings = std::move(parts[0].value.crossings);
        paths.candidateEdges = 0;
        for (auto& [part] : parts) {
            const auto base = static_cast<std::uint32_t>(&part == &parts[0].value ? 0 : paths.crossings.size());
            std::uint32_t begin = 0;
            for (std::size_t j = 0; j < part.jobs.size(); ++j) {
                *part.jobs[j].range = {base + begin, base + part.ends[j]};
                begin = part.ends[j];
            }
            paths.candidateEdges += part.jobs.size();
            if (&part != &parts[0].value) paths.crossings.insert(paths.crossings.end(), part.crossings.begin(), part.crossings.end());
        }
    }

    const Mesh* mesh_ = nullptr;
    const Welding* welding_ = nullptr;
    const std::vector<std::uint32_t>* candidates_ = nullptr;
    // By neighbours (topology_ set):
    const SplitTopology* topology_ = nullptr;
    std::vector<std::uint64_t> isCandidate_;  ///< bit per mesh triangle
    std::vector<Range> cornerRanges_;         ///< per candidate corner: its edge's crossings when it owns the edge
    // By a table of the edges (topology_ null):
    detail::EdgeKeyTable<Range> ranges_;
};

struct Event {
    double u = 0.0;
    double v = 0.0;
    PathNode node;
    glm::dvec3 point{0.0};
};

struct TriangleFrame {
    glm::dvec3 corner[3];
    glm::dvec3 normal{0.0};  // not normalised
    std::uint32_t welded[3]{};
};

// The span of the last lookup, tried first: the tracer's lookups for one
// triangle lie close together in u. The same index as spanIndexAt.
class SpanCursor {
public:
    explicit SpanCursor(const std::vector<PolynomialSpan>& spans) : spans_(spans) {}
    std::size_t at(double u) {
        const bool startsBefore = last_ == 0 || spans_[last_].u0 <= u;
        const bool nextStartsAfter = last_ + 1 == spans_.size() || u < spans_[last_ + 1].u0;
        if (!(startsBefore && nextStartsAfter)) last_ = spanIndexAt(spans_, u);
        return last_;
    }

private:
    const std::vector<PolynomialSpan>& spans_;
    std::size_t last_ = 0;
};

// Does the generator through c = C(u) pass through the triangle (and, for a cone, in front of the apex)?
bool generatorInside(const RuledSurface& surface, const glm::dvec3& c, const TriangleFrame& tri) {
    const glm::dvec3 o = surface.generatorOrigin(c);
    const glm::dvec3 g = surface.generatorDirection(c);
    int positive = 0, negative = 0;
    // |orientation| > slack compared squared: no square root (this runs a few times per candidate triangle).
    const glm::dvec3 fromOrigin[3] = {tri.corner[0] - o, tri.corner[1] - o, tri.corner[2] - o};
    const double squared[3] = {glm::dot(fromOrigin[0], fromOrigin[0]), glm::dot(fromOrigin[1], fromOrigin[1]),
                               glm::dot(fromOrigin[2], fromOrigin[2])};
    const double slackScale = kInsideRelative * kInsideRelative * glm::dot(g, g);
    for (int k = 0; k < 3; ++k) {
        const int next = (k + 1) % 3;
        const double orientation = glm::dot(g, glm::cross(fromOrigin[k], fromOrigin[next]));
        if (!(orientation * orientation > slackScale * squared[k] * squared[next])) continue;
        if (orientation > 0.0) ++positive;
        if (orientation < 0.0) ++negative;
        if (positive > 0 && negative > 0) return false;  // outside whatever the third edge says
    }
    if (surface.kind == SurfaceKind::Cone) {
        const glm::dvec3 toCorner = tri.corner[0] - o;
        const double offset = glm::dot(toCorner, tri.normal);
        if (std::abs(offset) <= kInsideRelative * glm::length(toCorner) * glm::length(tri.normal)) {
            // The plane passes through the apex (seen edge-on, cut_paths.h):
            // the generator lies in it; it counts if the triangle is in front.
            for (const glm::dvec3& corner : tri.corner) {
                if (glm::dot(corner - o, g) > 0.0) return true;
            }
            return false;
        }
        const double facing = glm::dot(g, tri.normal);
        if (facing != 0.0 && offset / facing <= 0.0) return false;
    }
    return true;
}

// The point where the generator at u meets the triangle's plane, with that
// generator (origin and direction), so that other points on it cost no
// second evaluation of the curve.
struct GeneratorHit {
    LineHit hit;
    glm::dvec3 origin{0.0}, direction{0.0};
    [[nodiscard]] glm::dvec3 at(double v) const { return origin + v * direction; }
};

// c = C(u).
bool generatorOnPlane(const RuledSurface& surface, double u, const glm::dvec3& c, const TriangleFrame& tri,
                      GeneratorHit& out) {
    out.origin = surface.generatorOrigin(c);
    out.direction = surface.generatorDirection(c);
    const double facing = glm::dot(out.direction, tri.normal);
    // Nearly edge-on: the meeting point is ill-conditioned; the chord stays straight.
    constexpr double kMinFacing = 1e-6;
    if (std::abs(facing) <= kMinFacing * glm::length(out.direction) * glm::length(tri.normal)) return false;
    out.hit.u = u;
    out.hit.v = glm::dot(tri.corner[0] - out.origin, tri.normal) / facing;
    out.hit.point = out.at(out.hit.v);
    return true;
}

glm::dvec3 barycentricOf(const TriangleFrame& tri, const glm::dvec3& p) {
    const glm::dvec3 e1 = tri.corner[1] - tri.corner[0], e2 = tri.corner[2] - tri.corner[0], w = p - tri.corner[0];
    const double nn = glm::dot(tri.normal, tri.normal);
    const double b1 = glm::dot(glm::cross(w, e2), tri.normal) / nn;
    const double b2 = glm::dot(glm::cross(e1, w), tri.normal) / nn;
    return {1.0 - b1 - b2, b1, b2};
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double s = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * ab));
}

// What the tracer finds in a run of candidate triangles: the whole list, or
// one part of it when both threads trace (traceTriangles joins the parts).
struct TracedRun {
    CutPathStatus status = CutPathStatus::Ok;
    std::vector<InteriorPoint> interior;
    std::vector<TriangleChord> chords;           ///< their interior ranges index `interior`
    std::vector<std::uint32_t> snappedVertices;  ///< welded ids, in the order this run found them
    std::vector<LineHit> snappedHits;
};

class PathTracer {
public:
    /// `crossings`: every candidate edge's (EdgeCrossingTable indexes them); the run's finds go to `out`.
    PathTracer(const Mesh& mesh, const Welding& welding, const RuledSurface& surface, const CutPathOptions& options,
               const std::vector<EdgeCrossing>& crossings, TracedRun& out)
        : mesh_(mesh), welding_(welding), surface_(surface), options_(options), crossings_(crossings), out_(out),
          spans_(surface.spans) {
        events_.reserve(kTypicalEvents);
        unique_.reserve(kTypicalEvents);
        if (surface.kind == SurfaceKind::Cylinder) {
            for (const PolynomialSpan& span : surface.spans) spanBending_.push_back(maxSecondDerivative(span));
        }
    }

    /// Traces candidates [begin, end) in turn; stops at the first that leaves the path open (out.status).
    void traceRun(const std::vector<std::uint32_t>& candidates, std::size_t begin, std::size_t end,
                  const EdgeCrossingTable& table) {
        for (std::size_t i = begin; i != end && out_.status == CutPathStatus::Ok; ++i) traceTriangle(i, candidates[i], table);
    }

private:
    void traceTriangle(std::size_t candidate, std::uint32_t t, const EdgeCrossingTable& table) {
        TriangleFrame tri;
        for (int k = 0; k < 3; ++k) {
            tri.corner[k] = mesh_.positions[mesh_.indices[3 * t + k]];
            tri.welded[k] = welding_.canonical[mesh_.indices[3 * t + k]];
        }
        tri.normal = glm::cross(tri.corner[1] - tri.corner[0], tri.corner[2] - tri.corner[0]);
        collectEvents(candidate, tri, table);
        const double uStart = domainStart(surface_.curve), uEnd = domainEnd(surface_.curve);
        if (events_.empty()) {
            if (insideAt(0.5 * (uStart + uEnd), tri)) out_.status = CutPathStatus::OpenPath;
            return;
        }
        if (insideAt(0.5 * (uStart + events_.front().u), tri) || insideAt(0.5 * (events_.back().u + uEnd), tri)) {
            out_.status = CutPathStatus::OpenPath;
            return;
        }
        for (std::size_t i = 0; i + 1 < events_.size(); ++i) {
            const Event& a = events_[i];
            const Event& b = events_[i + 1];
            if (a.node == b.node) continue;
            if (!insideAt(0.5 * (a.u + b.u), tri)) continue;
            addChord(t, tri, a, b);
        }
    }

    [[nodiscard]] glm::dvec3 curveAt(double u) const { return surface_.curvePointInSpan(spans_.at(u), u); }
    [[nodiscard]] bool insideAt(double u, const TriangleFrame& tri) const {
        return generatorInside(surface_, curveAt(u), tri);
    }
    [[nodiscard]] bool onPlaneAt(double u, const TriangleFrame& tri, GeneratorHit& hit) const {
        return generatorOnPlane(surface_, u, curveAt(u), tri, hit);
    }

    void collectEvents(std::size_t candidate, const TriangleFrame& tri, const EdgeCrossingTable& table) {
        events_.clear();
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tri.welded[k], b = tri.welded[(k + 1) % 3];
            if (a == b) continue;
            const EdgeCrossingTable::Range range = table.find(candidate, k, a, b);
            for (std::uint32_t c = range.begin; c < range.end; ++c) {
                const EdgeCrossing& crossing = crossings_[c];
                Event event;
                event.u = crossing.hit.u;
                event.v = crossing.hit.v;
                event.point = crossing.hit.point;
                if (crossing.hit.t == 0.0 || crossing.hit.t == 1.0) {
                    const std::uint32_t vertex = crossing.hit.t == 0.0 ? crossing.low : crossing.high;
                    event.node = {PathNode::Kind::Vertex, vertex};
                    noteSnapped(vertex, crossing.hit);
                } else {
                    event.node = {PathNode::Kind::Edge, c};
                }
                events_.push_back(event);
            }
        }
        // A triangle has a few events: a stable insertion sort (std::stable_sort allocates a buffer per call).
        for (std::size_t i = 1; i < events_.size(); ++i) {
            for (std::size_t j = i; j > 0 && events_[j].u < events_[j - 1].u; --j) std::swap(events_[j], events_[j - 1]);
        }
        // A vertex node reached from both of its edges in this triangle is one
        // event (the first in u): on a triangle seen edge-on the two arrive at
        // the same u with the other edge's crossing between them.
        unique_.clear();
        for (const Event& event : events_) {
            const bool repeated = event.node.kind == PathNode::Kind::Vertex &&
                                  std::any_of(unique_.begin(), unique_.end(), [&](const Event& e) { return e.node == event.node; });
            if (!repeated) unique_.push_back(event);
        }
        events_.swap(unique_);
    }

    void noteSnapped(std::uint32_t vertex, const LineHit& hit) {
        auto it = snappedIndex_.find(vertex);
        if (it != snappedIndex_.end()) return;
        snappedIndex_.emplace(vertex, out_.snappedVertices.size());
        out_.snappedVertices.push_back(vertex);
        out_.snappedHits.push_back(hit);
    }

    void addChord(std::uint32_t t, const TriangleFrame& tri, const Event& a, const Event& b) {
        TriangleChord chord;
        chord.triangle = t;
        chord.start = a.node;
        chord.end = b.node;
        chord.interiorBegin = static_cast<std::uint32_t>(out_.interior.size());
        chordInteriorBegin_ = out_.interior.size();
        // Only a plane (a cylinder over a line) meets every triangle in a
        // straight segment that is also straight in (u, v).
        const bool affine = surface_.kind == SurfaceKind::Cylinder && surface_.curve.degree == 1;
        if (!affine && !straightWithinTolerance(tri, a.u, b.u)) refine(tri, t, {a.u, a.v, a.point}, {b.u, b.v, b.point}, 0);
        chord.interiorEnd = static_cast<std::uint32_t>(out_.interior.size());
        out_.chords.push_back(chord);
    }

    // On a cylinder, the cut in a triangle's plane is the directrix C moved
    // along r onto the plane, an affine image P(u) = C(u) - (n.(C - x0) /
    // n.r) r: |P''| <= |C''| (1 + 1 / |n^.r^|), and v(u) has |v'' r| <=
    // |C''| / |n^.r^|. A straight piece over du is then off both by at most
    // du^2 / 8 times that (linear interpolation), so where this bound is
    // well inside the tolerance, refine() would sample, find nothing to
    // split, and add no point: the chord stays straight without a sample.
    [[nodiscard]] bool straightWithinTolerance(const TriangleFrame& tri, double ua, double ub) const {
        if (spanBending_.empty() || !options_.boundStraightChords) return false;  // a cone: no such bound here
        const double low = std::min(ua, ub), high = std::max(ua, ub);
        double bending = 0.0;
        const std::size_t last = spans_.at(high);
        for (std::size_t i = spans_.at(low); i <= last; ++i) bending = std::max(bending, spanBending_[i]);
        const double normalLength = glm::length(tri.normal), directionLength = glm::length(surface_.direction);
        const double facing = std::abs(glm::dot(tri.normal, surface_.direction));
        if (!(facing > 0.0)) return false;
        const double du = high - low;
        const double bound = du * du / 8.0 * bending * (1.0 + normalLength * directionLength / facing);
        return bound <= kStraightBoundMargin * options_.chordTolerance;
    }

    struct ChordEnd {
        double u, v;
        glm::dvec3 point;
    };

    // How far the true cut at parameter u strays from the straight piece
    // between a and b, both in space and in (u, v): the caps triangulate the
    // loops in (u, v), where a grazing cut's straight pieces could cross.
    [[nodiscard]] bool strays(const TriangleFrame& tri, double u, const ChordEnd& a, const ChordEnd& b) const {
        GeneratorHit hit;
        return onPlaneAt(u, tri, hit) && deviates(hit, a, b);
    }

    [[nodiscard]] bool deviates(const GeneratorHit& g, const ChordEnd& a, const ChordEnd& b) const {
        const double f = (g.hit.u - a.u) / (b.u - a.u);
        const glm::dvec3 straightInDomain = g.at(a.v + f * (b.v - a.v));
        return distanceToSegment(g.hit.point, a.point, b.point) > options_.chordTolerance ||
               glm::length(straightInDomain - g.hit.point) > options_.chordTolerance;
    }

    // Inserts points where the triangle's plane meets the surface until the
    // polyline is within the chord tolerance; quarter points are checked at
    // the top level so that an S-shaped stretch is not mistaken for straight.
    void refine(const TriangleFrame& tri, std::uint32_t t, const ChordEnd& a, const ChordEnd& b, int depth) {
        constexpr int kMaxDepth = 12;
        if (depth >= kMaxDepth || out_.interior.size() - chordInteriorBegin_ >= kMaxChordPointsPerTriangle) return;
        if (!(b.u != a.u)) return;
        const double um = 0.5 * (a.u + b.u);
        GeneratorHit mid;
        if (!onPlaneAt(um, tri, mid)) return;
        bool needsSplit = deviates(mid, a, b);
        if (!needsSplit && depth == 0) {
            needsSplit = strays(tri, a.u + 0.25 * (b.u - a.u), a, b) || strays(tri, a.u + 0.75 * (b.u - a.u), a, b);
        }
        if (!needsSplit) return;
        const ChordEnd middle{um, mid.hit.v, mid.hit.point};
        refine(tri, t, a, middle, depth + 1);
        addInterior(tri, t, mid.hit, a.point, b.point);
        refine(tri, t, middle, b, depth + 1);
    }

    void addInterior(const TriangleFrame& tri, std::uint32_t t, const LineHit& hit, const glm::dvec3& pa,
                     const glm::dvec3& pb) {
        const glm::dvec3 bary = barycentricOf(tri, hit.point);
        // Points on or next to the triangle's boundary would make slivers: the
        // chord simply stays straight there.
        const double size = std::sqrt(glm::length(tri.normal));
        const double margin = options_.snapDistance / std::max(size, 1e-300);
        if (bary.x <= margin || bary.y <= margin || bary.z <= margin) return;
        if (glm::length(hit.point - pa) <= options_.snapDistance || glm::length(hit.point - pb) <= options_.snapDistance) return;
        out_.interior.push_back({hit.point, hit.u, hit.v, t, bary});
    }

    const Mesh& mesh_;
    const Welding& welding_;
    const RuledSurface& surface_;
    const CutPathOptions& options_;
    const std::vector<EdgeCrossing>& crossings_;
    TracedRun& out_;
    std::vector<Event> events_;
    std::vector<Event> unique_;  // scratch of collectEvents, kept between triangles
    std::size_t chordInteriorBegin_ = 0;
    std::unordered_map<std::uint32_t, std::size_t> snappedIndex_;  // welded id -> index in out_.snappedVertices
    mutable SpanCursor spans_;
    std::vector<double> spanBending_;  // cylinder only: per span, the largest |C''| (per unit u squared)
};

/// The fewest candidate triangles a part of the tracing gets
/// (detail::guidedPartEnds: long parts first, short ones last, taken by
/// either thread as it is free; a crossed triangle costs far more than one
/// the surface misses, and they cluster).
constexpr std::size_t kMinTracePart = 16;

// Appends a part's finds to what the parts before it found: its chords'
// interior ranges move past the points before, and a vertex snapped in an
// earlier part keeps the hit found there (as one pass over the whole list
// would, taking the triangles in the same order).
void appendRun(const TracedRun& part, CutPaths& paths, std::unordered_map<std::uint32_t, std::size_t>& snappedIndex) {
    const auto offset = static_cast<std::uint32_t>(paths.interior.size());
    for (TriangleChord chord : part.chords) {
        chord.interiorBegin += offset;
        chord.interiorEnd += offset;
        paths.chords.push_back(chord);
    }
    paths.interior.insert(paths.interior.end(), part.interior.begin(), part.interior.end());
    for (std::size_t i = 0; i < part.snappedVertices.size(); ++i) {
        if (!snappedIndex.try_emplace(part.snappedVertices[i], paths.snappedVertices.size()).second) continue;
        paths.snappedVertices.push_back(part.snappedVertices[i]);
        paths.snappedHits.push_back(part.snappedHits[i]);
    }
}

// The chords of every candidate triangle, in candidate order, on both threads
// when the cut is large (the same chords, points and snapped vertices as one
// pass). On an open path paths.status says so and the rest is unspecified.
// Returns welded id -> index in paths.snappedVertices.
std::unordered_map<std::uint32_t, std::size_t> traceTriangles(const Mesh& mesh, const Welding& welding,
                                                              const CandidateResult& candidates,
                                                              const RuledSurface& surface, const CutPathOptions& options,
                                                              const EdgeCrossingTable& table, CutPaths& paths) {
    const std::vector<std::uint32_t>& triangles = candidates.triangles;
    const bool parallel = options.parallel && triangles.size() >= kParallelCandidates;
    const detail::PartRanges ranges(triangles.size(), kMinTracePart, parallel);
    const std::size_t partCount = ranges.size();
    std::vector<detail::CacheLinePadded<TracedRun>> parts(partCount);
    // The first part fills the paths' own (reserved) arrays: it needs no copy.
    parts[0].value.interior = std::move(paths.interior);
    parts[0].value.chords = std::move(paths.chords);
    {
        detail::TaskGroup tasks(parallel);
        for (std::size_t p = 0; p < partCount; ++p) {
            tasks.run([&, p] {
                const std::size_t begin = ranges.begin(p), end = ranges.end(p);
                if (p > 0) parts[p].value.chords.reserve(end - begin);
                PathTracer tracer(mesh, welding, surface, options, paths.crossings, parts[p].value);
                tracer.traceRun(triangles, begin, end, table);
            });
        }
        tasks.wait();
    }
    TracedRun& first = parts[0].value;
    paths.interior = std::move(first.interior);
    paths.chords = std::move(first.chords);
    std::unordered_map<std::uint32_t, std::size_t> snappedIndex;
    for (std::size_t i = 0; i < first.snappedVertices.size(); ++i) snappedIndex.emplace(first.snappedVertices[i], i);
    paths.snappedVertices = std::move(first.snappedVertices);
    paths.snappedHits = std::move(first.snappedHits);
    for (const auto& [part] : parts) {
        if (part.status != CutPathStatus::Ok) {
            paths.status = part.status;
            return snappedIndex;
        }
        if (&part != &first) appendRun(part, paths, snappedIndex);
    }
    return snappedIndex;
}

std::uint64_t nodeKey(const PathNode& node) {
    return (static_cast<std::uint64_t>(node.kind) << 32) | node.id;
}

// The chords a and b run along the mesh edge between their two vertex
// nodes, seen from the edge's two triangles: does the surface only touch
// the mesh there, both triangles' third corners strictly on one side of it?
// `snappedIndex`: welded id -> index in paths.snappedVertices.
bool touchesAlongEdge(const Mesh& mesh, const Welding& welding, const RuledSurface& surface, const CutPaths& paths,
                      const std::unordered_map<std::uint32_t, std::size_t>& snappedIndex, const TriangleChord& a,
                      const TriangleChord& b) {
    const LineHit& from = paths.snappedHits[snappedIndex.at(a.start.id)];
    const LineHit& to = paths.snappedHits[snappedIndex.at(a.end.id)];
    const double u = 0.5 * (from.u + to.u);
    const glm::dvec3 c = surface.curvePoint(u);
    const glm::dvec3 normal = glm::cross(surface.curveDerivative(u), surface.generatorDirection(c));
    const glm::dvec3 middle = 0.5 * (from.point + to.point);
    double side[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
        const std::uint32_t t = (k == 0 ? a : b).triangle;
        for (int j = 0; j < 3; ++j) {
            const std::uint32_t vertex = mesh.indices[3 * t + j];
            const std::uint32_t w = welding.canonical[vertex];
            if (w == a.start.id || w == a.end.id) continue;
            const glm::dvec3 offset = mesh.positions[vertex] - middle;
            const double distance = glm::dot(offset, normal);
            // Within rounding of the surface (a face lying in it) is no side.
            if (std::abs(distance) > kInsideRelative * glm::length(offset) * glm::length(normal)) side[k] = distance;
        }
    }
    return side[0] * side[1] > 0.0;
}

// The chords at each end node, for dropRepeatedChords and chainLoops: an edge crossing (most nodes)
// is met by at most two chords, each from one of its edge's triangles, so
// they are looked up by crossing index; the rest (vertex nodes, and the rare
// crossing a triangle's chords both end at, the cut grazing its edge) in a
// sorted list. Either way a node's chords come in increasing order.
class ChordsAtNodes {
public:
    explicit ChordsAtNodes(const CutPaths& paths) : atCrossing_(paths.crossings.size(), {kNone, kNone}) {
        for (std::uint32_t c = 0; c < paths.chords.size(); ++c) {
            add(paths.chords[c].start, c);
            add(paths.chords[c].end, c);
        }
        // A crossing with a third chord goes to the list whole: its chords stay together, in order.
        for (const std::uint32_t crossing : crowded_) {
            std::array<std::uint32_t, 2>& pair = atCrossing_[crossing];
            const std::uint64_t key = nodeKey({PathNode::Kind::Edge, crossing});
            for (const std::uint32_t c : pair) others_.emplace_back(key, c);
            pair = {kNone, kNone};
        }
        std::sort(others_.begin(), others_.end());
    }

    /// Does every node have an even number of chords?
    [[nodiscard]] bool evenEverywhere() const {
        for (const auto& [first, second] : atCrossing_) {
            if ((first == kNone) != (second == kNone)) return false;
        }
        for (std::size_t i = 0; i < others_.size();) {
            std::size_t end = i + 1;
            while (end < others_.size() && others_[end].first == others_[i].first) ++end;
            if ((end - i) % 2 != 0) return false;
            i = end;
        }
        return true;
    }

    /// The chords at edge crossing x when it has exactly two (lower first), else {kNone, kNone}.
    [[nodiscard]] std::array<std::uint32_t, 2> pairAt(std::uint32_t x) const {
        return atCrossing_[x][1] != kNone ? atCrossing_[x] : std::array<std::uint32_t, 2>{kNone, kNone};
    }
    /// Whether edge crossing x, which some chord ends at, has more than two (its chords are in the sorted list).
    [[nodiscard]] bool crowded(std::uint32_t x) const { return atCrossing_[x][0] == kNone; }

    static constexpr std::uint32_t kNone = ~0u;

    /// The lowest chord at `node` not yet used; `current` when there is none.
    [[nodiscard]] std::uint32_t nextUnused(const PathNode& node, const std::vector<bool>& used, std::uint32_t current) const {
        if (node.kind == PathNode::Kind::Edge && atCrossing_[node.id][0] != kNone) {
            for (const std::uint32_t c : atCrossing_[node.id]) {
                if (!used[c]) return c;
            }
            return current;
        }
        const std::uint64_t key = nodeKey(node);
        for (auto it = std::lower_bound(others_.begin(), others_.end(), std::pair{key, 0u});
             it != others_.end() && it->first == key; ++it) {
            if (!used[it->second]) return it->second;
        }
        return current;
    }

private:

    void add(const PathNode& node, std::uint32_t chord) {
        if (node.kind != PathNode::Kind::Edge) {
            others_.emplace_back(nodeKey(node), chord);
            return;
        }
        std::array<std::uint32_t, 2>& pair = atCrossing_[node.id];
        if (pair[0] == kNone) {
            pair[0] = chord;
        } else if (pair[1] == kNone) {
            pair[1] = chord;
        } else {
            if (crowdedSeen_.insert(node.id).second) crowded_.push_back(node.id);
            others_.emplace_back(nodeKey(node), chord);
        }
    }

    std::vector<std::array<std::uint32_t, 2>> atCrossing_;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> others_;  // (node key, chord), sorted
    std::vector<std::uint32_t> crowded_;                           // crossings with more than two chords
    std::unordered_set<std::uint32_t> crowdedSeen_;
};

// Removes a straight chord that repeats another's end nodes: a cut running
// along a mesh edge is seen by both triangles of that edge, and a triangle
// seen edge-on can pair the same two events both ways (one of the two is
// kept, unless the surface only touches the mesh along that edge: then both
// go, see cut_paths.h). Two straight chords of different triangles joining
// the same two nodes, not both vertices, are both removed: two triangles
// share at most one edge, so both nodes lie on that edge and the chords run
// along it; keeping one would leave an open path, keeping both a two-node
// loop whose cap has no area.
// `snappedIndex`: the tracer's welded id -> index in paths.snappedVertices;
// `chordsAt`: the chords' end nodes. Returns whether any chord was dropped
// (chordsAt is then out of date).
bool dropRepeatedChords(const Mesh& mesh, const Welding& welding, const RuledSurface& surface,
                        const std::unordered_map<std::uint32_t, std::size_t>& snappedIndex, const ChordsAtNodes& chordsAt,
                        CutPaths& paths) {
    std::vector<std::uint8_t> keep;
    // A group of straight chords joining the same two nodes, in chord order:
    // its first is the chord the rule keeps or drops.
    auto ruleOn = [&](const std::uint32_t* group, std::size_t count) {
        if (count < 2) return;
        if (keep.empty()) keep.assign(paths.chords.size(), 1);
        const std::uint32_t first = group[0];
        const TriangleChord& kept = paths.chords[first];
        const bool alongEdge = kept.start.kind == PathNode::Kind::Vertex && kept.end.kind == PathNode::Kind::Vertex;
        for (std::size_t j = 1; j < count; ++j) {
            const std::uint32_t c = group[j];
            const bool sameTriangle = kept.triangle == paths.chords[c].triangle;
            if (alongEdge && !sameTriangle && keep[first] != 0 &&
                touchesAlongEdge(mesh, welding, surface, paths, snappedIndex, kept, paths.chords[c])) {
                keep[first] = keep[c] = 0;
                continue;
            }
            if (alongEdge || sameTriangle) {
                keep[c] = 0;
            } else if (keep[first] != 0) {
                keep[first] = keep[c] = 0;
            }
        }
    };
    // Chords of a group share both end nodes. When one is an edge crossing
    // (an Edge key is below every Vertex key, so it is the lower), the group
    // is among that crossing's chords, which are at most two but where the
    // cut grazes the edge: found by crossing index, at the lower node only.
    // The rest (two vertex nodes, or a crowded crossing) are grouped by
    // sorting their keys, then index: no allocation per chord.
    struct Straight {
        std::uint64_t low, high;
        std::uint32_t chord;
        bool operator<(const Straight& o) const {
            return low != o.low ? low < o.low : high != o.high ? high < o.high : chord < o.chord;
        }
    };
    auto keysOf = [&](const TriangleChord& chord) {
        const std::uint64_t a = nodeKey(chord.start), b = nodeKey(chord.end);
        return std::pair{std::min(a, b), std::max(a, b)};
    };
    auto crossingOf = [&](std::uint64_t low) -> std::int64_t {
        return (low >> 32) == static_cast<std::uint64_t>(PathNode::Kind::Edge) ? static_cast<std::int64_t>(low) : -1;
    };
    auto straightChord = [&](std::uint32_t c) { return paths.chords[c].interiorBegin == paths.chords[c].interiorEnd; };
    for (std::uint32_t x = 0; x < paths.crossings.size(); ++x) {
        const std::array<std::uint32_t, 2> pair = chordsAt.pairAt(x);
        if (pair[1] == ChordsAtNodes::kNone || !straightChord(pair[0]) || !straightChord(pair[1])) continue;
        const auto keys = keysOf(paths.chords[pair[0]]);
        if (crossingOf(keys.first) == std::int64_t{x} && keys == keysOf(paths.chords[pair[1]])) ruleOn(pair.data(), 2);
    }
    std::vector<Straight> sorted;
    for (std::uint32_t c = 0; c < paths.chords.size(); ++c) {
        if (!straightChord(c)) continue;
        const auto [low, high] = keysOf(paths.chords[c]);
        const std::int64_t x = crossingOf(low);
        if (x < 0 || chordsAt.crowded(static_cast<std::uint32_t>(x))) sorted.push_back({low, high, c});
    }
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::uint32_t> group;
    for (std::size_t i = 0; i < sorted.size();) {
        group.clear();
        std::size_t end = i;
        for (; end < sorted.size() && sorted[end].low == sorted[i].low && sorted[end].high == sorted[i].high; ++end)
            group.push_back(sorted[end].chord);
        ruleOn(group.data(), group.size());
        i = end;
    }
    if (keep.empty()) return false;
    std::size_t out = 0;
    for (std::size_t c = 0; c < paths.chords.size(); ++c) {
        if (keep[c] != 0) paths.chords[out++] = paths.chords[c];
    }
    paths.chords.resize(out);
    return true;
}

// Chains chords into closed loops through their shared end nodes. Every end
// node must be shared by an even number of chords, else the path is open.
// `chordsAt`: the chords' end nodes.
void chainLoops(CutPaths& paths, const ChordsAtNodes& chordsAt) {
    if (!chordsAt.evenEverywhere()) {
        paths.status = CutPathStatus::OpenPath;
        return;
    }
    std::vector<bool> used(paths.chords.size(), false);
    // Nodes not yet in a loop: one per chord plus the interior points, a bound for the next loop.
    std::size_t unplaced = paths.chords.size() + paths.interior.size();
    for (std::uint32_t first = 0; first < paths.chords.size(); ++first) {
        if (used[first]) continue;
        CutLoopNodes loop;
        loop.nodes.reserve(unplaced);
        std::uint32_t current = first;
        PathNode at = paths.chords[first].start;
        while (true) {
            used[current] = true;
            const TriangleChord& chord = paths.chords[current];
            const bool forward = chord.start == at;
            loop.nodes.push_back(at);
            if (forward) {
                for (std::uint32_t i = chord.interiorBegin; i < chord.interiorEnd; ++i)
                    loop.nodes.push_back({PathNode::Kind::Interior, i});
            } else {
                for (std::uint32_t i = chord.interiorEnd; i-- > chord.interiorBegin;)
                    loop.nodes.push_back({PathNode::Kind::Interior, i});
            }
            at = forward ? chord.end : chord.start;
            const std::uint32_t next = chordsAt.nextUnused(at, used, current);
            if (next == current) break;
            current = next;
        }
        FREECUT_ASSERT(at == loop.nodes.front(), "an even-degree chord graph chains into closed loops");
        unplaced -= loop.nodes.size();
        paths.loops.push_back(std::move(loop));
    }
}

}  // namespace

std::size_t LoopGeometry::pointCount() const {
    std::size_t count = 0;
    for (const auto& loop : points) count += loop.size();
    return count;
}

std::vector<std::uint32_t> LoopGeometry::offsets() const {
    std::vector<std::uint32_t> result;
    std::uint32_t offset = 0;
    for (const auto& loop : points) {
        result.push_back(offset);
        offset += static_cast<std::uint32_t>(loop.size());
    }
    return result;
}

LoopGeometry loopGeometry(const CutPaths& paths) {
    LoopGeometry geometry;
    geometry.points.reserve(paths.loops.size());
    geometry.parameters.reserve(paths.loops.size());
    std::unordered_map<std::uint32_t, std::size_t> snapped;
    for (std::size_t i = 0; i < paths.snappedVertices.size(); ++i) snapped.emplace(paths.snappedVertices[i], i);
    for (const CutLoopNodes& loop : paths.loops) {
        std::vector<glm::dvec3>& world = geometry.points.emplace_back();
        std::vector<glm::dvec2>& uv = geometry.parameters.emplace_back();
        world.reserve(loop.nodes.size());
        uv.reserve(loop.nodes.size());
        for (const PathNode& node : loop.nodes) {
            if (node.kind == PathNode::Kind::Edge) {
                const LineHit& hit = paths.crossings[node.id].hit;
                world.push_back(hit.point);
                uv.emplace_back(hit.u, hit.v);
            } else if (node.kind == PathNode::Kind::Interior) {
                const InteriorPoint& p = paths.interior[node.id];
                world.push_back(p.position);
                uv.emplace_back(p.u, p.v);
            } else {
                // A snapped hit's point is its vertex's position (no search of the mesh for the vertex).
                const LineHit& hit = paths.snappedHits[snapped.at(node.id)];
                world.push_back(hit.point);
                uv.emplace_back(hit.u, hit.v);
            }
        }
    }
    return geometry;
}

namespace {

/// Unused capacity worth a copy to give back: below it (a small cut) the
/// reallocation would cost more than the memory is worth (crate: 5% of its
/// 4 us intersection stage).
constexpr std::size_t kWastefulBytes = 16 << 10;

template <typename T>
void shrinkIfWasteful(std::vector<T>& items) {
    if ((items.capacity() - items.size()) * sizeof(T) > kWastefulBytes) items.shrink_to_fit();
}

}  // namespace

namespace {

CutPaths tracePaths(const Mesh& mesh, const Welding& welding, const SplitTopology* topology,
                    const CandidateResult& candidates, const RuledSurface& surface, const SurfaceImage& image,
                    const CutPathOptions& options) {
    CutPaths paths;
    // A crossed triangle has about two crossings, each shared with a neighbour, and one chord.
    paths.crossings.reserve(candidates.triangles.size());
    paths.chords.reserve(candidates.triangles.size());
    EdgeCrossingTable table;
    table.build(mesh, welding, topology, candidates, surface, image, options, paths);
    const std::unordered_map<std::uint32_t, std::size_t> snappedIndex =
        traceTriangles(mesh, welding, candidates, surface, options, table, paths);
    if (paths.status != CutPathStatus::Ok) return paths;
    // One table of the chords' end nodes for both: rebuilt only if a chord was dropped.
    ChordsAtNodes chordsAt(paths);
    if (dropRepeatedChords(mesh, welding, surface, snappedIndex, chordsAt, paths)) chordsAt = ChordsAtNodes(paths);
    if (paths.chords.empty()) {
        paths.status = CutPathStatus::NoCrossing;
        return paths;
    }
    chainLoops(paths, chordsAt);
    // The reserve is a bound over every candidate (often 3x what a cut
    // uses) and the paths live through the whole cut: 0.2x the knot's mesh.
    shrinkIfWasteful(paths.crossings);
    shrinkIfWasteful(paths.chords);
    return paths;
}

}  // namespace

CutPaths traceCutPaths(const Mesh& mesh, const Welding& welding, const CandidateResult& candidates,
                       const RuledSurface& surface, const SurfaceImage& image, const CutPathOptions& options) {
    return tracePaths(mesh, welding, nullptr, candidates, surface, image, options);
}

CutPaths traceCutPaths(const Mesh& mesh, const Welding& welding, const SplitTopology& topology,
                       const CandidateResult& candidates, const RuledSurface& surface, const SurfaceImage& image,
                       const CutPathOptions& options) {
    return tracePaths(mesh, welding, &topology, candidates, surface, image, options);
}

}  // namespace freecut
