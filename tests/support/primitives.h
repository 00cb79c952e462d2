#pragma once
// Procedural closed meshes for tests with known geometry.

#include "freecut/cut/mesh.h"

namespace freecut::test {

/// Axis-aligned box [min, max] with each face an n x n grid (2*6*n*n triangles).
Mesh makeBox(const glm::dvec3& min, const glm::dvec3& max, int n = 1);
/// UV sphere: `rings` latitude bands, `segments` longitude slices (poles are fans).
Mesh makeUVSphere(double radius, int rings, int segments, const glm::dvec3& centre = glm::dvec3(0.0));
/// Icosphere with `level` subdivisions (20 * 4^level triangles), vertices on the sphere.
Mesh makeIcosphere(double radius, int level);
/// Torus around the z axis: major radius R, minor r, nu segments around z, nv around the tube.
Mesh makeTorus(double majorRadius, double minorRadius, int nu, int nv);

}  // namespace freecut::test
