#pragma once
// Mass properties of a closed triangle mesh from exact volume integrals
// (Mirtich's method in Eberly's form, "Polyhedral Mass Properties
// (Revisited)"): the divergence theorem turns the volume integrals of 1, x,
// x^2, xy, ... into sums over the triangles, exact for the polyhedron.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/mesh.h"

namespace freecut::engine {

struct MassProperties {
    double volume = 0.0;       ///< signed: positive for outward (counter-clockwise) winding
    double mass = 0.0;         ///< density * volume
    glm::dvec3 centroid{0.0};  ///< volume centroid (0 when the volume is 0)
    glm::dmat3 inertia{0.0};   ///< inertia tensor about the centroid, kg m^2 (symmetric)
};

/// Precondition: `mesh` is closed and consistently oriented for the values to
/// mean anything (any mesh gives finite numbers). Integrates relative to the
/// first vertex, so that far-from-origin meshes keep their precision.
/// Empty mesh or zero volume: all zero.
[[nodiscard]] MassProperties computeMassProperties(const Mesh& mesh, double density = 1.0);

/// Principal axes of a symmetric tensor: inertia = axes * diag(moments) * axes^T,
/// axes a rotation (orthonormal columns, determinant +1).
struct PrincipalAxes {
    glm::dvec3 moments{0.0};
    glm::dmat3 axes{1.0};
};

/// Jacobi eigen-decomposition (converges to rounding for 3 x 3). Precondition: symmetric.
[[nodiscard]] PrincipalAxes principalAxes(const glm::dmat3& symmetric);

}  // namespace freecut::engine
