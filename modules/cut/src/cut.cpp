#include "freecut/cut/cut.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>

#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/candidates.h"
#include "freecut/cut/merge.h"
#include "freecut/cut/repair.h"
#include "freecut/cut/split.h"

#include "background.h"

namespace freecut {

const char* toString(CutStatus status) {
    switch (status) {
        case CutStatus::Cut: return "cut";
        case CutStatus::InvalidStroke: return "invalid_stroke";
        case CutStatus::InvalidMesh: return "invalid_mesh";
        case CutStatus::EmptyMesh: return "empty_mesh";
        case CutStatus::NotClosed: return "not_closed";
        case CutStatus::InsideOut: return "inside_out";
        case CutStatus::MissesMesh: return "misses_mesh";
        case CutStatus::EndsInsideMesh: return "ends_inside_mesh";
        case CutStatus::SelfIntersectingStroke: return "self_intersecting_stroke";
        case CutStatus::GeometryFailure: return "geometry_failure";
        case CutStatus::CapFailure: return "cap_failure";
    }
    return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

CutResult failure(CutResult result, CutStatus status, std::string message) {
    result.status = status;
    result.pieces.clear();
    result.message = std::move(message);
    return result;
}

/// The crossed triangles' count and total area, read off the paths: the
/// cap grid's spacing needs them before the split has run.
struct CrossedTriangles {
    std::size_t count = 0;
    double area = 0.0;
};
CrossedTriangles crossedTriangles(const Mesh& mesh, const CutPaths& paths) {
    CrossedTriangles crossed;
    for (std::size_t c = 0; c < paths.chords.size(); ++c) {
        if (c > 0 && paths.chords[c].triangle == paths.chords[c - 1].triangle) continue;
        ++crossed.count;
        crossed.area += triangleArea(mesh, paths.chords[c].triangle);
    }
    return crossed;
}

// The side of an equilateral triangle with the mean area of the crossed
// triangles: cap triangles come out about as large as the mesh's at the cut.
double typicalEdgeLength(const CrossedTriangles& crossed) {
    if (crossed.count == 0) return 0.0;
    const double meanArea = crossed.area / double(crossed.count);
    return std::sqrt(4.0 * meanArea / std::sqrt(3.0));
}

/// How often the caps' thread, waiting for the split's boundary with no
/// task of the split's to run, looks again for one once it has stopped
/// spinning (detail::kSpinBeforeSleep): the split queues its work for the
/// other thread tens of microseconds apart.
constexpr std::chrono::microseconds kHandoffPoll{20};

/// The split's boundary handed to the first caps, which are built beside
/// the split and wait for it only after their first triangulation: given by
/// the split, or cancelled when the split ends without one (a failed
/// subdivision), so that the caps' task never waits for nothing. While it
/// waits, the caps' thread runs the tasks the split queues (its labels).
class BoundaryHandoff {
public:
    void give(const SplitBoundary& boundary) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            boundary_ = boundary;  // a copy: the split's result moves on
            state_.store(State::Given, std::memory_order_release);
        }
        changed_.notify_all();
    }
    void cancel() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (state_.load(std::memory_order_relaxed) == State::Waiting) {
                state_.store(State::Cancelled, std::memory_order_release);
            }
        }
        changed_.notify_all();
    }
    /// Blocks until given or cancelled, running the split's queued tasks
    /// while it waits, and those queued when it is given: the split's queued
    /// work (its clean patches' flood) is on the cut's path, the rest of the
    /// caps is not (the merge needs them only after the split; bunny-8k's
    /// cutting thread, which ran the flood itself while the caps went on,
    /// reached its pieces ~25 us later than the caps' end). It spins for
    /// detail::kSpinBeforeSleep after its last task before it sleeps between
    /// looks (a sleeping thread wakes 8-100 us after the boundary is given).
    /// The milliseconds it took (those tasks included) are added to `waitedMs`.
    CapMeshSide wait(double& waitedMs) {
        const Clock::time_point start = Clock::now();
        const auto waiting = [this] { return state_.load(std::memory_order_acquire) == State::Waiting; };
        while (waiting()) {
            if (detail::runQueuedTask()) continue;
            // The spin starts again after each task: the split queues its next soon after.
            if (detail::spinUntil([&] { return !waiting() || detail::hasQueuedTask(); }, detail::kSpinBeforeSleep)) continue;
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait_for(lock, kHandoffPoll, [this] { return state_.load(std::memory_order_relaxed) != State::Waiting; });
        }
        const State state = state_.load(std::memory_order_acquire);
        if (state == State::Given) {
            while (detail::runQueuedTask()) {
            }
        }
        waitedMs += millisecondsSince(start);
        if (state != State::Given) return {};
        return {&boundary_.loopSegmentNormals, &boundary_.loopPointEdges};
    }

private:
    enum class State { Waiting, Given, Cancelled };
    std::mutex mutex_;
    std::condition_variable changed_;
    std::atomic<State> state_{State::Waiting};  // set under mutex_, read without it while spinning
    SplitBoundary boundary_;
};

/// Cancels a handoff when it goes out of scope, before the caps' task
/// group it is declared after is waited for (an exception in the split).
struct CancelOnExit {
    explicit CancelOnExit(BoundaryHandoff& h) : handoff(h) {}
    BoundaryHandoff& handoff;
    CancelOnExit(const CancelOnExit&) = delete;
    CancelOnExit& operator=(const CancelOnExit&) = delete;
    ~CancelOnExit() { handoff.cancel(); }
};

// Every cap triangle is created twice, once for the piece on each side.
std::size_t countDegenerateCapTriangles(const Cap& cap, double threshold) {
    std::size_t count = 0;
    for (const auto& tri : cap.triangles) {
        const glm::dvec3& a = cap.positions[tri[0]];
        if (0.5 * glm::length(glm::cross(cap.positions[tri[1]] - a, cap.positions[tri[2]] - a)) < threshold) count += 2;
    }
    return count;
}

}  // namespace

namespace {

// hasClosedOrientedEdges read off the split topology: every edge has exactly
// one other triangle (a neighbour; none on a boundary, a collapsed or a
// non-manifold edge) and that triangle runs along it the other way.
bool closedAndOriented(const Mesh& mesh, const Welding& welding, const SplitTopology& topology) {
    if (mesh.empty()) return false;
    auto corner = [&](std::size_t t, int k) { return welding.canonical[mesh.indices[3 * t + k]]; };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = topology.neighbours[3 * t + k];
            if (n == ~0u) return false;
            const std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
            bool reversed = false;
            for (int j = 0; j < 3; ++j) reversed = reversed || (corner(n, j) == b && corner(n, (j + 1) % 3) == a);
            if (!reversed) return false;
        }
    }
    return true;
}

}  // namespace

PreparedMesh prepareMesh(const Mesh& mesh) {
    PreparedMesh prepared;
    prepared.dataError = checkMeshData(mesh);
    if (prepared.dataError != MeshDataError::None) return prepared;
    prepared.welding = weldByPosition(mesh.positions);
    prepared.bbox = boundingBox(mesh);
    prepared.topology = splitTopology(mesh, prepared.welding, prepared.bbox);
    prepared.closed = closedAndOriented(mesh, prepared.welding, prepared.topology);
    // The patches' moments cover every triangle once: their sum is the mesh's (no second pass).
    VolumeMoments moments{0.0, glm::dvec3(0.0), prepared.topology.momentReference};
    for (const VolumeMoments& patch : prepared.topology.patchMoments) moments += patch;
    prepared.volume = moments.volume;
    prepared.tree = buildTriangleTree(mesh, prepared.topology.patchBegin, prepared.topology.patchTriangles);
    return prepared;
}

namespace {

/// Tries of the caps stage, each with a cap grid twice as fine as the last.
constexpr int kCapAttempts = 3;
/// Per grid, first a plain merge, then one that subtracts the cap triangles
/// lying in a face's plane from the face (merge.h): that subtraction is only
/// needed where the cut runs along a face, and it can pinch a piece where
/// the plain merge leaves a valid one.
constexpr int kMergeTries = 2;
/// A closed piece whose volume is below this fraction of the diagonal cubed
/// may be a zero-thickness double layer (rounding leaves ~1e-16 relative)...
constexpr double kMinPieceVolumeRelative = 1e-14;
/// ...which it is when its volume is also below this fraction of diagonal x
/// its area: rounding leaves ~1e-16 of that, while a real chip of size s
/// (volume ~ s * area) passes for s down to ~1e-12 of the diagonal (soak
/// seed 67511 on the UV sphere cuts off a chip 2e-5 of the diagonal across).
constexpr double kMinPieceThicknessRelative = 1e-12;

/// Room the split leaves in each piece for its caps, per re-triangulated
/// triangle of the piece (the merge appends the caps, so they move no
/// array). On the bench meshes a piece's caps need 0.77-1.31 vertices and
/// 0.9-1.94 triangles per re-triangulated triangle (caps of n loop points
/// and g grid points: n + g vertices, about n + 2g triangles). A larger cap
/// costs the one copy of the piece's arrays every cap cost before; more room
/// would raise every cut's peak memory (knot: 2.45x the mesh before, 2.81x
/// with 2 and 3).
constexpr double kCapVerticesPerCutTriangle = 1.5;
constexpr double kCapTrianglesPerCutTriangle = 2.0;

enum class SeamOutcome { Closed, Open, Failed };

/// Meshes below this many triangles are cut on the calling thread alone: a
/// cut of them takes tens of microseconds, about what handing work to the
/// helper costs (crate, 12 triangles: 0.09 ms serial, 0.11 ms shared).
constexpr std::size_t kParallelMinTriangles = 1024;

/// The caps with what the merge and the statistics read of them, made on
/// the caps' thread (beside the split, for the first grid).
struct TimedCaps {
    CapResult caps;
    CapRegionMeshes regions;              ///< capRegionMeshes(caps.cap), when Ok
    std::size_t degenerateTriangles = 0;  ///< countDegenerateCapTriangles, when Ok
    double ms = 0.0;
};

/// The caps at grid level `level` (each level's grid twice as fine as the
/// last), with the milliseconds they took (not counting any wait for the
/// mesh's side); the merge tries of one level share them. Reads its
/// arguments only, so it runs beside the split.
TimedCaps capsAtLevel(const RuledSurface& surface, const LoopGeometry& loops, const CrossedTriangles& crossed,
                      const std::function<CapMeshSide(double& waitedMs)>& meshSide, const BoundingBox& box,
                      const CutOptions& options, int level) {
    const Clock::time_point stage = Clock::now();
    CapOptions capOptions;
    const double finer = std::ldexp(1.0, -level);
    capOptions.resolution = options.capResolution > 0 ? (options.capResolution << level) : 0;
    capOptions.uvScale = options.capUvScale;
    capOptions.automaticSpacing = typicalEdgeLength(crossed) * finer;
    // The bending spacing grows as the square root of the tolerance: a
    // quarter of it halves the spacing on a retry, as for automaticSpacing.
    capOptions.chordTolerance = options.chordTolerance * box.diagonal() * finer * finer;
    capOptions.degenerateArea = degenerateAreaThreshold(box);
    // Only on the retries: every cut the first grid closes keeps its caps.
    if (level > 0) capOptions.flatTolerance = capOptions.chordTolerance;
    double waitedMs = 0.0;
    TimedCaps timed;
    timed.caps = buildCaps(surface, loops, [&] { return meshSide(waitedMs); }, capOptions);
    if (timed.caps.status == CapStatus::Ok) {
        timed.regions = capRegionMeshes(timed.caps.cap);
        timed.degenerateTriangles = countDegenerateCapTriangles(timed.caps.cap, capOptions.degenerateArea);
    }
    timed.ms = millisecondsSince(stage) - waitedMs;
    return timed;
}

/// The caps of a retry, from a split that is done.
TimedCaps capsAtLevel(const RuledSurface& surface, const LoopGeometry& loops, const CrossedTriangles& crossed,
                      const SplitBoundary& boundary, const BoundingBox& box, const CutOptions& options, int level) {
    return capsAtLevel(surface, loops, crossed,
                       [&](double&) { return CapMeshSide{&boundary.loopSegmentNormals, &boundary.loopPointEdges}; }, box,
                       options, level);
}

/// The caps' statistics in the result (the split's are there already).
void recordCaps(const TimedCaps& timed, const SplitResult& split, CutResult& result) {
    result.stats.ms.caps += timed.ms;
    if (timed.caps.status != CapStatus::Ok) return;
    result.stats.capVertices = timed.caps.cap.gridVertices;
    result.stats.degenerateFaces = split.degenerateTriangles + timed.degenerateTriangles;
}

/// The cap's vertices in the result (CutResult::capPositions): moved once
/// the merge is done with them (a cut), copied when it returns a failure.
/// After the merge rather than before it: the copy read the caps' arrays,
/// which the other thread wrote, on the cutting thread alone (~2 us).
void keepCapVertices(Cap& cap, bool mergedForGood, CutResult& result) {
    if (mergedForGood) {
        result.capPositions = std::move(cap.positions);
        result.capParameters = std::move(cap.parameters);
    } else {
        result.capPositions = cap.positions;
        result.capParameters = cap.parameters;
    }
}

/// The merge of one try; fills result.pieces (with volumes). Open: a piece
/// has an over-used seam edge or no volume (try again: subtracting coplanar
/// caps, or a finer grid). Failed: result holds the failure status already.
SeamOutcome mergeAndCheck(const TimedCaps& caps, SplitResult& split, std::size_t loopCount, const BoundingBox& box,
                          bool subtractCoplanar, bool parallel, CutResult& result) {
    MergeOptions mergeOptions;
    if (subtractCoplanar) mergeOptions.planeTolerance = kCoplanarRelative * box.diagonal();
    mergeOptions.degenerateArea = degenerateAreaThreshold(box);
    mergeOptions.parallel = parallel;
    // Each piece's seam checked in its merge task, on both threads.
    mergeOptions.checkSeams = true;
    const Clock::time_point stage = Clock::now();
    MergeResult merged = mergeCaps(std::move(split.pieces), caps.caps.cap, caps.regions, loopCount, mergeOptions);
    result.stats.ms.merge += millisecondsSince(stage);
    if (merged.status == MergeStatus::SamePieceOnBothSides) {
        result = failure(std::move(result), CutStatus::GeometryFailure,
                         "the cut does not separate the mesh (it crosses one arm of a ring): the piece would touch "
                         "itself along the cut; nothing was cut");
        return SeamOutcome::Failed;
    }
    if (merged.status != MergeStatus::Ok) {
        result = failure(std::move(result), CutStatus::CapFailure, "a cap region has no piece on one side");
        return SeamOutcome::Failed;
    }
    const double diagonal = box.diagonal();
    const double minVolume = kMinPieceVolumeRelative * diagonal * diagonal * diagonal;
    bool closed = true;
    for (std::size_t p = 0; p < merged.pieces.size(); ++p) {
        MergedPiece& mergedPiece = merged.pieces[p];
        Piece piece;
        piece.mesh = std::move(mergedPiece.mesh);
        piece.capTriangles = mergedPiece.capTriangles;
        piece.cancelledArea = mergedPiece.cancelledArea;
        // Carried through the split and the merge: no pass over the piece.
        const VolumeProperties properties = volumeProperties(mergedPiece.moments);
        piece.volume = properties.volume;
        piece.centroid = properties.centroid;
        const bool solid = piece.volume > minVolume ||
                           piece.volume > kMinPieceThicknessRelative * diagonal * surfaceArea(piece.mesh);
        closed = closed && solid && mergedPiece.seam.clean();
        result.pieces.push_back(std::move(piece));
    }
    return closed ? SeamOutcome::Closed : SeamOutcome::Open;
}

}  // namespace

CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface,
                  const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    CutResult result;
    if (prepared.dataError != MeshDataError::None) {
        return failure(std::move(result), CutStatus::InvalidMesh, toString(prepared.dataError));
    }
    FREECUT_ASSERT(prepared.welding.canonical.size() == mesh.positions.size(), "prepared for another mesh");
    if (mesh.empty()) return failure(std::move(result), CutStatus::EmptyMesh, "the mesh has no triangles");
    if (options.requireClosed && !prepared.closed) {
        if (options.repairDoubledFaces) {
            RepairResult repaired = removeDoubledFaces(mesh, prepared.welding);
            const PreparedMesh again = prepareMesh(repaired.mesh);
            if (repaired.removedTriangles > 0 && again.closed) {
                CutResult cut = cutMesh(repaired.mesh, again, surface, options);
                cut.stats.repairedTriangles = repaired.removedTriangles;
                return cut;
            }
        }
        return failure(std::move(result), CutStatus::NotClosed,
                       "the mesh is not closed and consistently oriented (an edge is not used once in each direction)");
    }
    if (prepared.closed && prepared.volume < 0.0) {
        return failure(std::move(result), CutStatus::InsideOut,
                       "the mesh is inside out (negative volume): its triangles are wound clockwise seen from outside");
    }
    const BoundingBox& box = prepared.bbox;
    const double diagonal = box.diagonal();
    const Welding& welding = prepared.welding;
    const SurfaceImage image(surface);

    Clock::time_point stage = Clock::now();
    const bool parallel = options.parallel && mesh.triangleCount() >= kParallelMinTriangles;
    const CandidateResult candidates = findCandidates(mesh, image, prepared.tree, parallel);
    result.stats.ms.candidates = millisecondsSince(stage);
    result.stats.candidateFaces = candidates.triangles.size();

    stage = Clock::now();
    CutPathOptions pathOptions;
    pathOptions.snapDistance = options.snapTolerance * diagonal;
    pathOptions.chordTolerance = options.chordTolerance * diagonal;
    pathOptions.newtonReference = options.newtonIntersection;
    pathOptions.parallel = parallel;
    const CutPaths paths = traceCutPaths(mesh, welding, prepared.topology, candidates, surface, image, pathOptions);
    result.stats.ms.intersection = millisecondsSince(stage);
    result.stats.candidateEdges = paths.candidateEdges;
    switch (paths.status) {
        case CutPathStatus::Ok: break;
        case CutPathStatus::NoCrossing:
            return failure(std::move(result), CutStatus::MissesMesh, "the stroke's surface does not cross the mesh");
        case CutPathStatus::OpenPath:
            return failure(std::move(result), CutStatus::EndsInsideMesh,
                           "the stroke ends inside the mesh's silhouette, so its cut is not closed");
    }
    result.stats.loops = paths.loops.size();

    stage = Clock::now();
    PieceRoom room;
    if (options.caps) room = {kCapVerticesPerCutTriangle, kCapTrianglesPerCutTriangle};
    // The first grid's caps are built beside the split, queued behind its
    // subdivision of the crossed triangles (which the helper takes first):
    // their vertices and first triangulation need only the loops, the rest
    // waits for the split's boundary (BoundaryHandoff). What they start from
    // (the loops' points, the crossed triangles' area) is made in their task
    // too: the split needs neither.
    LoopGeometry loops;
    bool loopsMade = false;
    CrossedTriangles crossed;
    TimedCaps caps;
    BoundaryHandoff handoff;
    detail::TaskGroup capsTask(parallel);
    const CancelOnExit cancelOnExit{handoff};
    SplitBoundaryCallback giveBoundary;
    std::function<void()> startCaps;
    if (options.caps) {
        startCaps = [&] {
            capsTask.run([&] {
                loops = loopGeometry(paths);
                loopsMade = true;
                crossed = crossedTriangles(mesh, paths);
                caps = capsAtLevel(surface, loops, crossed, [&](double& waitedMs) { return handoff.wait(waitedMs); },
                                   box, options, 0);
            });
        };
        giveBoundary = [&](const SplitBoundary& boundary) { handoff.give(boundary); };
    }
    const double degenerateArea = degenerateAreaThreshold(box);
    SplitResult split =
        splitMesh(mesh, welding, prepared.topology, paths, degenerateArea, room, giveBoundary, parallel, startCaps);
    result.stats.ms.split = millisecondsSince(stage);
    handoff.cancel();  // a failed split gave none
    capsTask.wait();
    if (!loopsMade) loops = loopGeometry(paths);  // no caps, or the split stopped before it queued them
    result.stats.intersectionPoints = loops.pointCount();
    result.loops = paths.loops;
    if (split.status == SplitStatus::SelfIntersecting) {
        return failure(std::move(result), CutStatus::SelfIntersectingStroke,
                       "the stroke crosses itself over the mesh; draw it without a loop");
    }
    if (split.status != SplitStatus::Ok) {
        return failure(std::move(result), CutStatus::GeometryFailure, "a crossed triangle could not be subdivided");
    }
    result.stats.degenerateFaces = split.degenerateTriangles;
    result.stats.splitTriangles = split.boundary.splitTriangles;
    if (options.caps) {
        // A cap grid can fold onto a face where the loop runs along it; a
        // finer grid separates them. The split is redone for each try (the
        // merge consumes its pieces), the caps once per grid (both merge
        // tries use them); only a failed try costs anything.
        for (int attempt = 0;; ++attempt) {
            if (attempt > 0) split = splitMesh(mesh, welding, prepared.topology, paths, degenerateArea, room, {}, parallel);
            if (attempt % kMergeTries == 0) {
                if (attempt > 0) caps = capsAtLevel(surface, loops, crossed, split.boundary, box, options, attempt / kMergeTries);
                recordCaps(caps, split, result);
                if (caps.caps.status != CapStatus::Ok) {
                    return failure(std::move(result), CutStatus::CapFailure, caps.caps.message);
                }
            }
            const SeamOutcome outcome =
                mergeAndCheck(caps, split, paths.loops.size(), box, attempt % kMergeTries == 1, parallel, result);
            if (outcome == SeamOutcome::Closed) {
                keepCapVertices(caps.caps.cap, true, result);
                break;
            }
            keepCapVertices(caps.caps.cap, false, result);
            if (outcome == SeamOutcome::Failed) return result;
            if (attempt + 1 == kCapAttempts * kMergeTries) {
                return failure(std::move(result), CutStatus::GeometryFailure,
                               "the caps would leave a piece that is not a closed 2-manifold (a cap folds onto the "
                               "mesh where the cut runs along a face); nothing was cut");
            }
            result.pieces.clear();
        }
    } else {
        for (SplitPiece& splitPiece : split.pieces) {
            Piece piece;
            piece.mesh = std::move(splitPiece.mesh);
            piece.loops = std::move(splitPiece.loops);
            result.pieces.push_back(std::move(piece));
        }
        for (Piece& piece : result.pieces) {
            const VolumeProperties properties = volumeProperties(piece.mesh);  // an open piece: its own box's reference
            piece.volume = properties.volume;
            piece.centroid = properties.centroid;
        }
    }
    result.loopPoints = std::move(loops.points);
    result.loopParameters = std::move(loops.parameters);
    result.status = CutStatus::Cut;
    result.stats.ms.total = millisecondsSince(start);
    return result;
}

CutResult cutMesh(const Mesh& mesh, const PreparedMesh& prepared, const Stroke& stroke, const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    const StrokeSurfaceResult surface = buildRuledSurface(stroke, options.fit);
    const double surfaceMs = millisecondsSince(start);
    if (surface.status != StrokeStatus::Ok) {
        CutResult result;
        result.strokeStatus = surface.status;
        result.stats.ms.ruledSurface = surfaceMs;
        return failure(std::move(result), CutStatus::InvalidStroke, toString(surface.status));
    }
    CutResult result = cutMesh(mesh, prepared, surface.surface, options);
    result.stats.ms.ruledSurface = surfaceMs;
    result.stats.ms.total += surfaceMs;
    return result;
}

namespace {

template <typename Surface>
CutResult prepareAndCut(const Mesh& mesh, const Surface& surface, const CutOptions& options) {
    const Clock::time_point start = Clock::now();
    const PreparedMesh prepared = prepareMesh(mesh);
    const double prepareMs = millisecondsSince(start);
    CutResult result = cutMesh(mesh, prepared, surface, options);
    result.stats.ms.prepare = prepareMs;
    result.stats.ms.total += prepareMs;
    return result;
}

}  // namespace

CutResult cutMesh(const Mesh& mesh, const RuledSurface& surface, const CutOptions& options) {
    return prepareAndCut(mesh, surface, options);
}

CutResult cutMesh(const Mesh& mesh, const Stroke& stroke, const CutOptions& options) {
    return prepareAndCut(mesh, stroke, options);
}

}  // namespace freecut
