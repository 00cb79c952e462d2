#include "freecut/engine/physical_mesh.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "freecut/cut/validate.h"
#include "freecut/engine/collider.h"

namespace freecut::engine {

namespace {

/// Bullet's default collision margin (m); Bullet adds it around a hull, so the points are pulled in by it.
constexpr double kMaxCollisionMargin = 0.04;
/// The margin is at most this fraction of the body's smallest half-extent, so small pieces keep their shape.
constexpr double kMarginPerHalfExtent = 0.1;
/// Principal moments are kept above this fraction of mass * size^2: a sliver's near-zero moment would make
/// Bullet's solver spin it without bound.
constexpr double kMinMomentFraction = 1e-4;

PhysicalMesh failure(PhysicalMeshStatus status, std::string message) {
    PhysicalMesh result;
    result.status = status;
    result.message = std::move(message);
    return result;
}

bool validScale(const glm::vec3& scale) {
    return std::isfinite(scale.x) && std::isfinite(scale.y) && std::isfinite(scale.z) && scale.x != 0.0f &&
           scale.y != 0.0f && scale.z != 0.0f;
}

/// Axis-aligned bounds. Precondition: points not empty.
void bounds(const std::vector<glm::dvec3>& points, glm::dvec3& low, glm::dvec3& high) {
    low = high = points.front();
    for (const glm::dvec3& p : points) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
}

/// Hulls in the body frame, each pulled towards its own centre by the margin Bullet adds back around it.
Collider makeCollider(const std::vector<glm::dvec3>& bodyPoints, const std::vector<std::uint32_t>& indices,
                      double volume) {
    Collider collider;
    const std::vector<std::vector<glm::dvec3>> hulls = colliderHulls(bodyPoints, indices, volume);
    glm::dvec3 low, high;
    bounds(bodyPoints, low, high);
    const glm::dvec3 extent = high - low;
    const double margin =
        std::min(kMaxCollisionMargin, kMarginPerHalfExtent * 0.5 * std::min({extent.x, extent.y, extent.z}));
    collider.margin = static_cast<float>(margin);
    for (const std::vector<glm::dvec3>& hull : hulls) {
        glm::dvec3 centre(0.0);
        for (const glm::dvec3& p : hull) centre += p;
        centre /= static_cast<double>(hull.size());
        std::vector<glm::vec3>& points = collider.hulls.emplace_back();
        for (const glm::dvec3& p : hull) {
            const double length = glm::distance(p, centre);
            points.emplace_back(length > margin ? centre + (p - centre) * (1.0 - margin / length) : centre);
        }
    }
    return collider;
}

}  // namespace

const char* toString(PhysicalMeshStatus status) {
    switch (status) {
        case PhysicalMeshStatus::Ok:
            return "ok";
        case PhysicalMeshStatus::InvalidMesh:
            return "the mesh data is broken or empty";
        case PhysicalMeshStatus::NotClosed:
            return "the mesh is not closed (boundary or non-manifold edges)";
        case PhysicalMeshStatus::NonPositiveVolume:
            return "the mesh encloses no positive volume";
        case PhysicalMeshStatus::InvalidScale:
            return "zero or non-finite scale, or non-positive density";
    }
    return "unknown";
}

PhysicalMesh makePhysicalMesh(Mesh mesh, const glm::vec3& scale, double density, Preparation preparation) {
    if (!validScale(scale) || !(density > 0.0) || !std::isfinite(density)) {
        return failure(PhysicalMeshStatus::InvalidScale, toString(PhysicalMeshStatus::InvalidScale));
    }
    if (mesh.empty() || checkMeshData(mesh) != MeshDataError::None) {
        return failure(PhysicalMeshStatus::InvalidMesh, toString(PhysicalMeshStatus::InvalidMesh));
    }
    const glm::dvec3 s(scale);
    Mesh scaled = mesh;
    for (glm::dvec3& p : scaled.positions) p *= s;
    const MassProperties mass = computeMassProperties(scaled, density);
    PhysicalMesh result;
    result.localCentroid = mass.centroid / s;
    for (glm::dvec3& p : mesh.positions) p -= result.localCentroid;
    // Topology after recentring (a translation, so the same as before unless rounding merged two positions).
    std::shared_ptr<const PreparedMesh> prepared;
    if (preparation == Preparation::Now) {
        prepared = std::make_shared<const PreparedMesh>(prepareMesh(mesh));
        if (!prepared->closed) return failure(PhysicalMeshStatus::NotClosed, toString(PhysicalMeshStatus::NotClosed));
    } else if (!hasClosedOrientedEdges(mesh, weldByPosition(mesh.positions))) {
        return failure(PhysicalMeshStatus::NotClosed, toString(PhysicalMeshStatus::NotClosed));
    }
    if (!(mass.volume > 0.0) || !std::isfinite(mass.volume)) {
        return failure(PhysicalMeshStatus::NonPositiveVolume, toString(PhysicalMeshStatus::NonPositiveVolume));
    }
    const PrincipalAxes axes = principalAxes(mass.inertia);
    result.status = PhysicalMeshStatus::Ok;

    std::vector<glm::dvec3> bodyPoints;
    bodyPoints.reserve(mesh.positions.size());
    const glm::dmat3 toBody = glm::transpose(axes.axes);
    for (const glm::dvec3& p : mesh.positions) bodyPoints.push_back(toBody * (p * s));
    result.collider = makeCollider(bodyPoints, mesh.indices, mass.volume);

    glm::dvec3 low, high;
    bounds(mesh.positions, low, high);
    const double size = glm::length((high - low) * glm::abs(s));
    const double minMoment = kMinMomentFraction * mass.mass * size * size;
    result.body.mass = mass.mass;
    result.body.principalInertia = glm::max(axes.moments, glm::dvec3(minMoment));
    result.body.principalRotation = glm::normalize(glm::quat_cast(axes.axes));

    result.meshData.boundsMin = low;
    result.meshData.boundsMax = high;
    result.meshData.volume = mass.volume / std::abs(s.x * s.y * s.z);
    result.meshData.version = nextMeshVersion();
    result.meshData.mesh = std::make_shared<const Mesh>(std::move(mesh));
    result.meshData.prepared = std::move(prepared);
    return result;
}

}  // namespace freecut::engine
