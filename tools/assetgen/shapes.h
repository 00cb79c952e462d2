#pragma once
// Procedural closed solids for the game's assets. Every builder returns a
// mesh with normals and UVs whose welded positions form a closed, 2-manifold,
// outward-oriented surface: wherever vertices are split (UV seams, sharp
// edges, poles) the copies have bit-identical positions, computed once or
// from the same integer grid, so weldByPosition() closes them.

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/mesh.h"

namespace freecut::assetgen {

// ---------------------------------------------------------------- boxes

/// Where a box vertex lies on its face, for UV mapping.
struct FacePoint {
    int face = 0;           ///< 0..5: +x, -x, +y, -y, +z, -z
    double s = 0.0;         ///< 0..1 along the face's "right" direction
    double t = 0.0;         ///< 0..1 along the face's "up" direction (+y on the side faces)
    glm::dvec2 extent{1.0}; ///< the face's size along right and up
};
using FaceUvMap = std::function<glm::dvec2(const FacePoint&)>;

/// Each face its own [0,1]^2, image upright on the side faces (v runs down, as in glTF).
[[nodiscard]] glm::dvec2 unitFaceUv(const FacePoint& point);

struct BoxSpec {
    glm::dvec3 size{1.0};           ///< centred on the origin
    glm::ivec3 cells{1, 1, 1};      ///< grid cells along x, y, z (each face is a grid of its two axes)
    FaceUvMap uv = unitFaceUv;
};

/// A box with sharp edges: flat normals, vertices split along the edges.
[[nodiscard]] Mesh makeBox(const BoxSpec& spec);

// ---------------------------------------------------------------- surfaces of revolution

/// One row of a surface of revolution about +y, listed from the top pole down.
struct ProfilePoint {
    double radius = 0.0;        ///< 0 exactly at the two poles
    double height = 0.0;
    glm::dvec2 normal{1.0, 0.0};  ///< (radial, y) outward
    double v = 0.0;             ///< texture coordinate down the profile
};

/// Revolves `profile` (first and last point on the axis) in `segments` slices.
/// Poles are fans of real triangles (one pole vertex per slice, for its UV),
/// never quads collapsed to zero area.
[[nodiscard]] Mesh makeLathe(const std::vector<ProfilePoint>& profile, int segments);

/// UV sphere: `rings` latitude bands (even, so that there is an equator row).
[[nodiscard]] Mesh makeUvSphere(double radius, int rings, int segments);

/// Cylinder of `cylinderLength` along y capped by hemispheres of `radius`.
[[nodiscard]] Mesh makeCapsule(double radius, double cylinderLength, int capRings, int bodyRings, int segments);

// ---------------------------------------------------------------- tubes

/// A tube around the (p, q) torus knot on the torus (majorRadius, minorRadius).
struct TorusKnotSpec {
    int p = 3;                  ///< turns around the y axis
    int q = 2;                  ///< turns around the torus' core
    double majorRadius = 1.0;
    double minorRadius = 0.5;
    double tubeRadius = 0.3;    ///< below half the strands' closest approach and the curvature radius
    int lengthSegments = 400;
    int tubeSegments = 24;
    double uvRepeatsAlong = 16.0;
};

/// The tube is swept with a rotation-minimising frame whose closing twist is
/// spread along the knot, so the last ring meets the first without a kink.
[[nodiscard]] Mesh makeTorusKnot(const TorusKnotSpec& spec);

// ---------------------------------------------------------------- rocks

struct RockSpec {
    double radius = 0.5;
    int subdivisions = 2;       ///< icosphere level: 20 * 4^level faces
    double roughness = 0.12;    ///< radial jitter, fraction of the radius (small keeps it star-shaped)
    glm::dvec3 stretch{1.2, 0.8, 1.0};
    std::uint64_t seed = 1;
};

/// A low-poly rock: a jittered, stretched icosphere, flat shaded, UVs by box projection.
[[nodiscard]] Mesh makeRock(const RockSpec& spec);

}  // namespace freecut::assetgen
