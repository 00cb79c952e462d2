#pragma once
// What ../shared/meshes/README.md says of each test mesh, as freecut's
// validators count it (on welded positions). Shared by the loader tests
// (tests/io) and the meshinfo tests (tests/tools).

#include <array>
#include <cstddef>
#include <ostream>
#include <string_view>

namespace freecut::test {

/// Marks a count the README does not state.
inline constexpr long kUnknown = -1;

struct SharedMeshExpectation {
    std::string_view file;
    std::size_t triangles;
    std::size_t weldedVertices;    ///< referenced, after welding by position
    long storedVertices;           ///< as the loader stores them (OBJ: one per distinct v/vt/vn), or kUnknown
    bool closed;                   ///< after welding; closed meshes are also valid solids (README)
    long genus;                    ///< kUnknown when not stated or not closed
    std::size_t boundaryEdges;
    std::size_t nonManifoldEdges;
    std::size_t unreferencedVertices;
};

// STL and glTF are closed only after welding; the validators always weld.
inline constexpr std::array<SharedMeshExpectation, 15> kSharedMeshes{{
    {"fandisk.off", 12946, 6475, 6475, true, 0, 0, 0, 0},
    {"xyz-calibration-cube-20mm.stl", 260, 132, 132, true, kUnknown, 0, 0, 0},  // welded while loading
    {"knot.ply", 25600, 12800, 12800, true, 1, 0, 0, 0},
    {"bunny-8k.ply", 17336, 8670, 8670, true, 0, 0, 0, 0},
    {"bunny-35k.off", 69666, 34835, 34835, true, 0, 0, 0, 0},
    {"stanford-bunny-original.obj", 69451, 35947 - 1113, 35947, false, kUnknown, 223, 0, 1113},
    {"camel.off", 19536, 9770, 9770, true, 0, 0, 0, 0},
    {"armadillo.obj", 86482, 43243, 43243, true, 0, 0, 0, 0},
    {"spot.obj", 5856, 2930, 3225, true, 0, 0, 0, 0},  // 3225 distinct v/vt pairs: UV seams split vertices
    {"bob-small.ply", 500, 250, 250, true, 1, 0, 0, 0},
    {"fertility.off", 9000, 4494, 4494, true, 4, 0, 0, 0},
    {"kitten.off", 5000, 2500, 2500, true, 1, 0, 0, 0},
    {"dragon-100k.ply", 100000, 50002, 50002, false, kUnknown, 0, 1, 0},
    {"Duck.glb", 4212, 2108, 2399, true, 0, 0, 0, 0},
    {"BoxTextured.glb", 12, 8, 24, true, 0, 0, 0, 0},
}};

/// Test names print the file, not the struct's bytes.
inline void PrintTo(const SharedMeshExpectation& expectation, std::ostream* out) { *out << expectation.file; }

}  // namespace freecut::test
