#pragma once
// Repairs of input defects that are safe: they change no volume and no
// visible surface. Everything else is reported, never guessed at.

#include <cstddef>

#include "freecut/cut/mesh.h"

namespace freecut {

struct RepairResult {
    Mesh mesh;                        ///< the input without the removed triangles
    std::size_t removedTriangles = 0;
};

/// Removes every pair of triangles on the same three welded vertices with
/// opposite orientation: a zero-volume flap (as dragon-100k.ply's one doubled
/// face), which makes an edge non-manifold without adding any surface.
/// Vertices left unreferenced are kept. Nothing to remove: the mesh is copied
/// unchanged. Precondition: checkMeshData(mesh) == None.
[[nodiscard]] RepairResult removeDoubledFaces(const Mesh& mesh, const Welding& welding);

/// The repair a game does once, where it loads a mesh, so that cutMesh's
/// repairDoubledFaces does not redo it on a copy at every cut: when the mesh
/// is not closed and consistently oriented and removing its doubled faces
/// makes it so, `mesh` becomes the repaired one. Returns the triangles
/// removed (0: left as it was). Precondition: checkMeshData(mesh) == None.
std::size_t repairAtLoad(Mesh& mesh);

}  // namespace freecut
