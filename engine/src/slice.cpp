#include "freecut/engine/slice.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <thread>

#include "freecut/engine/components.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/scene.h"
#include "freecut/engine/transform.h"

namespace freecut::engine {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Control points of the directrix closer to the cone's apex than this (along its axis, relative to their
/// mean distance) make the central projection meaningless; the bounds test then gives up (says "may touch").
constexpr double kMinProjectionDepthRelative = 1e-9;
/// Box and curve rectangles are compared with this relative slack: projections round differently.
constexpr double kOverlapSlackRelative = 1e-9;
/// Pieces with more triangles than this in all get their physical meshes on
/// two threads: a piece's hulls and mass properties cost about 0.1 ms per
/// 1,000 triangles, starting a thread about 0.05 ms.
constexpr std::size_t kParallelPieceTriangles = 10000;

std::array<glm::dvec3, 8> boxCorners(const glm::dvec3& low, const glm::dvec3& high) {
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 8; ++i) corners[i] = {i & 1 ? high.x : low.x, i & 2 ? high.y : low.y, i & 4 ? high.z : low.z};
    return corners;
}

/// Two unit vectors orthogonal to the unit `axis` and to each other.
std::pair<glm::dvec3, glm::dvec3> orthogonalBasis(const glm::dvec3& axis) {
    const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 a = glm::normalize(glm::cross(axis, helper));
    return {a, glm::cross(axis, a)};
}

struct Rectangle {
    glm::dvec2 low{std::numeric_limits<double>::infinity()};
    glm::dvec2 high{-std::numeric_limits<double>::infinity()};
    void add(const glm::dvec2& p) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
};

bool overlap(const Rectangle& a, const Rectangle& b) {
    const double magnitude =
        std::max({1.0, glm::length(a.low), glm::length(a.high), glm::length(b.low), glm::length(b.high)});
    const double slack = kOverlapSlackRelative * magnitude;
    return a.low.x <= b.high.x + slack && b.low.x <= a.high.x + slack && a.low.y <= b.high.y + slack &&
           b.low.y <= a.high.y + slack;
}

/// Projection along the cylinder's rulings, or centrally from the cone's apex onto a plane in front of it;
/// false when a point is not in front of the apex (the projection would not keep convexity).
struct SurfaceProjection {
    const RuledSurface& surface;
    glm::dvec3 axis{0.0};
    glm::dvec3 a{0.0}, b{0.0};

    explicit SurfaceProjection(const RuledSurface& s) : surface(s) {
        if (s.kind == SurfaceKind::Cylinder) {
            axis = glm::normalize(s.direction);
        } else {
            glm::dvec3 mean(0.0);
            for (const glm::dvec3& c : s.curve.control) mean += c;
            axis = mean / static_cast<double>(s.curve.control.size()) - s.apex;
            const double length = glm::length(axis);
            axis = length > 0.0 ? axis / length : glm::dvec3(0.0);
        }
        if (axis != glm::dvec3(0.0)) std::tie(a, b) = orthogonalBasis(axis);
    }

    bool project(const glm::dvec3& p, double minDepth, glm::dvec2& out) const {
        glm::dvec3 q = p;
        if (surface.kind == SurfaceKind::Cone) {
            const double depth = glm::dot(p - surface.apex, axis);
            if (!(depth > minDepth)) return false;
            q = (p - surface.apex) / depth;
        }
        out = {glm::dot(q, a), glm::dot(q, b)};
        return true;
    }
};

}  // namespace

bool surfaceMayTouchBox(const RuledSurface& surface, const glm::dvec3& boxMin, const glm::dvec3& boxMax) {
    const SurfaceProjection projection(surface);
    if (projection.axis == glm::dvec3(0.0) || surface.curve.control.empty()) return true;
    double meanDepth = 0.0;
    if (surface.kind == SurfaceKind::Cone) {
        for (const glm::dvec3& c : surface.curve.control) meanDepth += glm::dot(c - surface.apex, projection.axis);
        meanDepth /= static_cast<double>(surface.curve.control.size());
    }
    const double minDepth = kMinProjectionDepthRelative * meanDepth;
    Rectangle curve, box;
    glm::dvec2 p;
    for (const glm::dvec3& c : surface.curve.control) {
        if (!projection.project(c, minDepth, p)) return true;
        curve.add(p);
    }
    for (const glm::dvec3& corner : boxCorners(boxMin, boxMax)) {
        if (!projection.project(corner, minDepth, p)) return true;
        box.add(p);
    }
    return overlap(curve, box);
}

std::size_t SliceReport::cutCount() const {
    return static_cast<std::size_t>(std::count_if(cuts.begin(), cuts.end(), [](const SliceCut& c) { return c.cut; }));
}

namespace {

bool worldBoundsMayTouch(const RuledSurface& surface, const Transform& transform, const MeshData& data) {
    glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
    const glm::dmat4 world(transform.world);
    for (const glm::dvec3& corner : boxCorners(data.boundsMin, data.boundsMax)) {
        const glm::dvec3 p = transformPoint(world, corner);
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    return surfaceMayTouchBox(surface, low, high);
}

/// The surface's unit normal at the loop point nearest to `localPoint`, turned towards it (world).
glm::dvec3 separationDirection(const RuledSurface& worldSurface, const glm::dmat4& world, const CutResult& result,
                               const glm::dvec3& localPoint) {
    double best = std::numeric_limits<double>::infinity();
    glm::dvec2 parameters(0.0);
    for (std::size_t loop = 0; loop < result.loopPoints.size(); ++loop) {
        for (std::size_t i = 0; i < result.loopPoints[loop].size(); ++i) {
            const double d = glm::distance(result.loopPoints[loop][i], localPoint);
            if (d < best) {
                best = d;
                parameters = result.loopParameters[loop][i];
            }
        }
    }
    const glm::dvec3 normal = worldSurface.normal(parameters.x, parameters.y);
    const double length = glm::length(normal);
    if (!(length > 0.0) || !std::isfinite(best)) return glm::dvec3(0.0);
    const glm::dvec3 side = transformPoint(world, localPoint) - worldSurface.point(parameters.x, parameters.y);
    return (glm::dot(side, normal) >= 0.0 ? 1.0 : -1.0) * normal / length;
}

/// The parent's components the pieces are made from (copied: spawning may grow the pools).
struct ParentState {
    Transform transform;
    MeshRenderer renderer;
    Sliceable sliceable;
    bool hasBody = false;
    RigidBody body;
    std::uint32_t generation = 0;
};

ParentState readParent(Registry& registry, Entity entity) {
    ParentState parent;
    parent.transform = registry.get<Transform>(entity);
    parent.sliceable = registry.get<Sliceable>(entity);
    if (const MeshRenderer* renderer = registry.tryGet<MeshRenderer>(entity)) parent.renderer = *renderer;
    if (const RigidBody* body = registry.tryGet<RigidBody>(entity)) {
        parent.hasBody = true;
        parent.body = *body;
    }
    if (const Piece* piece = registry.tryGet<Piece>(entity)) parent.generation = piece->generation;
    return parent;
}

SpawnDesc pieceDesc(const ParentState& parent, bool tiny) {
    SpawnDesc desc;
    desc.transform = parent.transform;
    desc.renderer = parent.renderer;
    desc.renderer.interior = parent.sliceable.interior;
    desc.sliceable = parent.sliceable;
    desc.withBody = parent.hasBody;
    desc.body = parent.body;
    desc.dynamic = parent.body.mass > 0.0;
    desc.sliceableByStroke = !tiny;
    return desc;
}

struct EntityCut {
    SliceCut report;
    std::vector<PhysicalMesh> pieces;
    CutResult result;
};

/// Every piece's physical mesh (its mesh moved in), in order. Large cuts
/// share the pieces between this thread and one more, each taking the
/// largest piece left to the one with less work: the pieces are independent
/// and makePhysicalMesh touches no shared state.
std::vector<PhysicalMesh> makePiecePhysicalMeshes(std::vector<freecut::Piece>& pieces, const glm::vec3& scale, double density) {
    std::vector<PhysicalMesh> physical(pieces.size());
    auto make = [&](std::size_t i) {
        physical[i] = makePhysicalMesh(std::move(pieces[i].mesh), scale, density, Preparation::OnFirstCut);
    };
    std::size_t triangles = 0;
    for (const freecut::Piece& piece : pieces) triangles += piece.mesh.triangleCount();
    if (pieces.size() < 2 || triangles <= kParallelPieceTriangles) {
        for (std::size_t i = 0; i < pieces.size(); ++i) make(i);
        return physical;
    }
    std::vector<std::size_t> order(pieces.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return pieces[a].mesh.triangleCount() > pieces[b].mesh.triangleCount();
    });
    std::array<std::vector<std::size_t>, 2> share;
    std::array<std::size_t, 2> load{0, 0};
    for (std::size_t i : order) {
        const int lighter = load[1] < load[0] ? 1 : 0;
        share[lighter].push_back(i);
        load[lighter] += pieces[i].mesh.triangleCount();
    }
    std::thread worker([&] {
        for (std::size_t i : share[1]) make(i);
    });
    for (std::size_t i : share[0]) make(i);
    worker.join();
    return physical;
}

/// Cuts one entity's mesh and makes every piece's physical mesh; touches nothing in the registry.
EntityCut cutEntity(const RuledSurface& worldSurface, const Transform& transform, const MeshData& data,
                    const Sliceable& sliceable) {
    const Clock::time_point start = Clock::now();
    EntityCut cut;
    const RuledSurface local = transformRuledSurface(worldSurface, worldToLocal(transform));
    cut.result = cutMesh(*data.mesh, *data.prepared, local, sliceable.cut);
    cut.report.cutStatus = cut.result.status;
    cut.report.stats = cut.result.stats;
    cut.report.message = cut.result.message;
    cut.report.cutMs = millisecondsSince(start);
    if (cut.result.status != CutStatus::Cut) return cut;
    cut.pieces = makePiecePhysicalMeshes(cut.result.pieces, transform.scale, sliceable.density);
    for (std::size_t i = 0; i < cut.pieces.size(); ++i) {
        if (cut.pieces[i].status == PhysicalMeshStatus::Ok) continue;
        cut.report.pieceStatus = cut.pieces[i].status;
        cut.report.message = "piece " + std::to_string(i) + ": " + cut.pieces[i].message;
        cut.pieces.clear();
        return cut;
    }
    return cut;
}

/// Destroys the parent and spawns its pieces with inherited motion.
void spawnPieces(Registry& registry, Entity entity, const RuledSurface& worldSurface, const SliceOptions& options,
                 EntityCut& cut) {
    const ParentState parent = readParent(registry, entity);
    const glm::dmat4 world(parent.transform.world);
    const double scaleDeterminant =
        std::abs(double(parent.transform.scale.x) * parent.transform.scale.y * parent.transform.scale.z);
    // The parent's centre of mass is the mass-weighted mean of the pieces' (exact to the cut's rounding).
    glm::dvec3 parentCentroid(0.0);
    double totalMass = 0.0;
    for (const PhysicalMesh& piece : cut.pieces) {
        parentCentroid += piece.body.mass * transformPoint(world, piece.localCentroid);
        totalMass += piece.body.mass;
    }
    parentCentroid /= totalMass;
    registry.destroy(entity);
    for (PhysicalMesh& piece : cut.pieces) {
        const glm::dvec3 localCentroid = piece.localCentroid;
        const glm::dvec3 centroid = transformPoint(world, localCentroid);
        const bool tiny = piece.meshData.volume * scaleDeterminant < parent.sliceable.minPieceVolume;
        cut.report.hullPoints.push_back(piece.collider.pointCount());
        cut.report.hulls.push_back(piece.collider.hulls.size());
        const Entity spawned = spawnPhysicalMesh(registry, std::move(piece), pieceDesc(parent, tiny));
        registry.emplace<Piece>(spawned, Piece{entity, parent.generation + 1});
        if (tiny) registry.emplace<FadeOut>(spawned, FadeOut{parent.sliceable.fadeSeconds, 0.0f});
        if (RigidBody* body = registry.tryGet<RigidBody>(spawned)) {
            const glm::dvec3 w(parent.body.angularVelocity);
            const glm::dvec3 inherited =
                glm::dvec3(parent.body.linearVelocity) + glm::cross(w, centroid - parentCentroid);
            const glm::dvec3 push =
                options.separationSpeed * separationDirection(worldSurface, world, cut.result, localCentroid);
            body->linearVelocity = glm::vec3(inherited + push);
            body->angularVelocity = parent.body.angularVelocity;
        }
        cut.report.pieces.push_back(spawned);
    }
    cut.report.cut = true;
}

}  // namespace

SliceReport sliceSystem(Registry& registry, const Stroke& stroke, const SliceOptions& options, SliceHistory* history,
                        PhysicsWorld* physics) {
    const Clock::time_point start = Clock::now();
    const StrokeSurfaceResult surface = buildRuledSurface(stroke, options.fit);
    const double surfaceMs = millisecondsSince(start);
    if (surface.status != StrokeStatus::Ok) {
        SliceReport report;
        report.strokeStatus = surface.status;
        report.message = std::string("the stroke makes no surface: ") + toString(surface.status);
        report.surfaceMs = report.totalMs = surfaceMs;
        return report;
    }
    SliceReport report = sliceSurface(registry, surface.surface, options, history, physics);
    report.surfaceMs = surfaceMs;
    report.totalMs += surfaceMs;
    return report;
}

SliceReport sliceSurface(Registry& registry, const RuledSurface& worldSurface, const SliceOptions& options,
                         SliceHistory* history, PhysicsWorld* physics) {
    const Clock::time_point start = Clock::now();
    SliceReport report;
    transformSystem(registry);
    SliceRecord record;
    for (Entity entity : registry.entitiesWith<Sliceable, Transform, MeshData>()) {
        ++report.sliceables;
        MeshData& data = registry.get<MeshData>(entity);
        if (!data.mesh) continue;
        if (!worldBoundsMayTouch(worldSurface, registry.get<Transform>(entity), data)) {
            ++report.outsideBounds;
            continue;
        }
        const Clock::time_point entityStart = Clock::now();
        // A piece is prepared when a stroke first reaches it (Preparation::OnFirstCut).
        double prepareMs = 0.0;
        if (!data.prepared) {
            data.prepared = std::make_shared<const PreparedMesh>(prepareMesh(*data.mesh));
            prepareMs = millisecondsSince(entityStart);
        }
        EntityCut cut = cutEntity(worldSurface, registry.get<Transform>(entity), data, registry.get<Sliceable>(entity));
        cut.report.prepareMs = prepareMs;
        cut.report.original = entity;
        if (cut.report.cutStatus == CutStatus::MissesMesh) {
            ++report.missed;
            continue;
        }
        if (!cut.pieces.empty()) {
            if (history) record.replaced.push_back({entity, registry.snapshot(entity)});
            spawnPieces(registry, entity, worldSurface, options, cut);
            record.spawned.insert(record.spawned.end(), cut.report.pieces.begin(), cut.report.pieces.end());
            cut.report.spawnMs = millisecondsSince(entityStart) - prepareMs - cut.report.cutMs;
            if (physics) {
                const Clock::time_point bodiesStart = Clock::now();
                syncBodies(registry, *physics);
                cut.report.bodyMs = millisecondsSince(bodiesStart);
            }
        }
        cut.report.totalMs = millisecondsSince(entityStart);
        report.cuts.push_back(std::move(cut.report));
    }
    if (history && !record.replaced.empty()) pushSliceRecord(*history, std::move(record));
    transformSystem(registry);
    report.totalMs = millisecondsSince(start);
    return report;
}

}  // namespace freecut::engine
