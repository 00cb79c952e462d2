#pragma once
// The invariants of a full cut as a plain check (no GoogleTest), shared by the
// property tests and tools/soak: an empty string when they hold, else what broke.

#include <filesystem>
#include <string>

#include "freecut/cut/cut.h"

namespace freecut::test {

/// What a solid cut is checked against; computed once per input mesh.
struct CutInput {
    const Mesh* mesh = nullptr;
    PreparedMesh prepared;
    double volume = 0.0;    ///< the input's signed volume
    double diagonal = 0.0;  ///< its bounding-box diagonal
};
[[nodiscard]] CutInput cutInput(const Mesh& mesh);

/// Every piece closed, 2-manifold, oriented, positive volume and without
/// degenerate triangles; volumes summing to the input's (1e-9 relative) and
/// each piece's carried volume and centroid its mesh's (carriedMomentsFailure);
/// crossings on R(u, v) (1e-9 of the diagonal) and snapped vertices and cap
/// vertices within the snap tolerance of it. Empty when all hold; otherwise
/// the first that fails. A status other than Cut is a failure here.
[[nodiscard]] std::string solidCutFailure(const CutInput& input, const RuledSurface& surface, const CutResult& result);

/// Piece::volume and Piece::centroid (carried as moments through the split
/// and the merge, never summed over the piece) against volumeProperties of
/// the piece's mesh: 1e-9 of the input's volume (x its diagonal for the
/// centroid). Empty when they match. solidCutFailure includes it.
[[nodiscard]] std::string carriedMomentsFailure(const CutInput& input, const Piece& piece);

/// Largest distance between a loop point and R(u, v) at its parameters, over
/// the crossings (snapped = false) or over the vertices they snapped to.
[[nodiscard]] double maxLoopDistanceToSurface(const RuledSurface& surface, const CutResult& result, bool snapped);

/// Writes `stroke` as a stroke file (io::strokeToJson, bit-exact) at
/// dir/name.json, creating dir; returns the path, or "" when it cannot write.
std::filesystem::path saveStrokeFile(const Stroke& stroke, const std::filesystem::path& dir, const std::string& name);

}  // namespace freecut::test
