#pragma once
// Procedural meshes shared by the glTF tests.

#include <utility>

#include "freecut/cut/mesh.h"

namespace freecut::test {

/// A box centred at the origin with one vertex set per face (24 vertices, 12
/// triangles, closed after welding) and every attribute. The last face is in
/// the interior slot and uses only the last vertices, so a write -> read round
/// trip reproduces the mesh in the same order.
inline Mesh attributedBox(const glm::dvec3& half = {0.1, 0.35, 1.7}) {
    Mesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (const double side : {-1.0, 1.0}) {
            glm::dvec3 normal(0.0);
            normal[axis] = side;
            glm::dvec3 right(0.0), up(0.0);
            right[(axis + 1) % 3] = side;  // right x up = normal: counter-clockwise from outside
            up[(axis + 2) % 3] = 1.0;
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            for (const auto& [s, t] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
                mesh.positions.push_back((normal + s * right + t * up) * half);
                mesh.normals.emplace_back(normal);
                mesh.uvs.emplace_back(0.5 * (s + 1.0), 0.5 * (1.0 - t));
                mesh.tangents.emplace_back(glm::vec3(right), side);
                mesh.colors.emplace_back(0.25f * static_cast<float>(axis), 0.5f, 1.0f, 0.75f);
            }
            mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    }
    mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    mesh.materials[10] = mesh.materials[11] = MaterialSlot::Interior;
    return mesh;
}

}  // namespace freecut::test
