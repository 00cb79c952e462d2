// makeRock: a jittered icosphere. Positions are jittered once per welded
// vertex and then copied into each face's own (flat-shaded) corners, so the
// split corners weld back into a closed surface.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "assetgen/mesh_builder.h"
#include "assetgen/noise.h"
#include "assetgen/shapes.h"

namespace freecut::assetgen {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

struct Polyhedron {
    std::vector<glm::dvec3> vertices;  ///< on the unit sphere
    std::vector<Triangle> faces;       ///< counter-clockwise seen from outside
};

Polyhedron icosahedron() {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    Polyhedron ico;
    for (const glm::dvec3& v : {glm::dvec3(-1, t, 0), glm::dvec3(1, t, 0), glm::dvec3(-1, -t, 0), glm::dvec3(1, -t, 0),
                                glm::dvec3(0, -1, t), glm::dvec3(0, 1, t), glm::dvec3(0, -1, -t), glm::dvec3(0, 1, -t),
                                glm::dvec3(t, 0, -1), glm::dvec3(t, 0, 1), glm::dvec3(-t, 0, -1), glm::dvec3(-t, 0, 1)}) {
        ico.vertices.push_back(glm::normalize(v));
    }
    ico.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    return ico;
}

/// Splits every face in four; edge midpoints are shared (one vertex per edge).
Polyhedron subdivide(const Polyhedron& in) {
    Polyhedron out{in.vertices, {}};
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(out.vertices.size()));
        if (inserted) out.vertices.push_back(glm::normalize(in.vertices[a] + in.vertices[b]));
        return it->second;
    };
    for (const Triangle& f : in.faces) {
        const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
        out.faces.insert(out.faces.end(), {{f[0], ab, ca}, {ab, f[1], bc}, {ca, bc, f[2]}, {ab, bc, ca}});
    }
    return out;
}

/// Box projection: the two axes the face is most parallel to.
glm::dvec2 projectedUv(const glm::dvec3& p, const glm::dvec3& faceNormal, double scale) {
    const glm::dvec3 a = glm::abs(faceNormal);
    const glm::dvec2 planar = a.x >= a.y && a.x >= a.z ? glm::dvec2(p.z, p.y)
                              : a.y >= a.z             ? glm::dvec2(p.x, p.z)
                                                       : glm::dvec2(p.x, p.y);
    return planar / scale + 0.5;
}

}  // namespace

Mesh makeRock(const RockSpec& spec) {
    Polyhedron shape = icosahedron();
    for (int level = 0; level < spec.subdivisions; ++level) shape = subdivide(shape);
    for (std::size_t v = 0; v < shape.vertices.size(); ++v) {
        const double jitter = 1.0 + spec.roughness * (2.0 * unitHash(spec.seed, static_cast<std::int64_t>(v)) - 1.0);
        shape.vertices[v] *= spec.radius * jitter * spec.stretch;
    }
    MeshBuilder builder;
    const double uvScale = 2.0 * spec.radius;
    for (const Triangle& f : shape.faces) {
        const glm::dvec3 &a = shape.vertices[f[0]], &b = shape.vertices[f[1]], &c = shape.vertices[f[2]];
        const glm::dvec3 normal = glm::normalize(glm::cross(b - a, c - a));
        const std::uint32_t first = builder.vertexCount();
        for (const glm::dvec3& p : {a, b, c}) builder.addVertex(p, normal, projectedUv(p, normal, uvScale));
        builder.addTriangle(first, first + 1, first + 2);
    }
    return builder.take();
}

}  // namespace freecut::assetgen
