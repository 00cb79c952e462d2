#include "picking.h"

#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>

#include "freecut/engine/components.h"
#include "freecut/engine/transform.h"

namespace freecut::demo {
namespace {

/// Möller–Trumbore: the ray parameter of the hit with triangle (a, b, c), if
/// in front of the origin. Both faces count (a click on a cap from inside).
std::optional<double> hitTriangle(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& a,
                                  const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a;
    const glm::dvec3 ac = c - a;
    const glm::dvec3 p = glm::cross(direction, ac);
    const double determinant = glm::dot(ab, p);
    if (determinant == 0.0 || !std::isfinite(determinant)) return std::nullopt;  // parallel to the plane
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / determinant;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, ab);
    const double v = glm::dot(direction, q) / determinant;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    const double t = glm::dot(ac, q) / determinant;
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

/// The nearest hit of the world ray with `mesh` placed by `transform`: the
/// ray goes into the mesh's local frame, where an affine map keeps its parameter.
std::optional<double> hitMesh(const Mesh& mesh, const engine::Transform& transform, const engine::Ray& ray) {
    const glm::dmat4 toLocal = engine::worldToLocal(transform);
    const glm::dvec3 origin(toLocal * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 direction(toLocal * glm::dvec4(ray.direction, 0.0));
    std::optional<double> nearest;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::optional<double> hit =
            hitTriangle(origin, direction, mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                        mesh.positions[mesh.indices[3 * t + 2]]);
        if (hit && (!nearest || *hit < *nearest)) nearest = hit;
    }
    return nearest;
}

}  // namespace

engine::Entity pickEntity(engine::Registry& registry, const engine::CameraView& camera, const glm::dvec2& pixel) {
    const engine::Ray ray = engine::pixelRay(camera, pixel);
    engine::Entity picked = engine::kNullEntity;
    double nearest = std::numeric_limits<double>::infinity();
    registry.each<engine::Transform, engine::MeshData>(
        [&](engine::Entity entity, const engine::Transform& transform, const engine::MeshData& data) {
            if (!data.mesh) return;
            const std::optional<double> hit = hitMesh(*data.mesh, transform, ray);
            if (hit && *hit < nearest) {
                nearest = *hit;
                picked = entity;
            }
        });
    return picked;
}

}  // namespace freecut::demo
