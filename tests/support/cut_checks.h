#pragma once
// Invariants every cut must keep, asserted with GoogleTest after each stage.

#include <gtest/gtest.h>

#include <string>

#include "cut_invariants.h"
#include "freecut/cut/cut.h"

namespace freecut::test {

/// Pieces of a cut *before caps*: each piece is manifold and oriented, its
/// boundary edges are exactly its cut-loop sides, every loop bounds exactly
/// two piece sides, the pieces' areas sum to the input's (1e-9 relative), and
/// every cut point lies on the ruled surface.
void expectValidOpenCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                        const std::string& label);

/// A world line stroke from `from` to `to`, swept along `direction` (a plane).
Stroke worldLine(glm::dvec3 from, glm::dvec3 to, glm::dvec3 direction = {0.0, 0.0, -1.0});
/// The plane x = `x` seen from above (a world line along y at z = 5, swept along -z).
Stroke planeAtX(double x);
/// The stroke's ruled surface; a failing status is a test failure.
RuledSurface surfaceOf(const Stroke& stroke);

/// Options for a cut that stops after the split (open pieces, for stage tests).
CutOptions openCut();

/// The cut paths of `surface` over the mesh, as a cut with default options
/// traces them (its snap distance and chord tolerance), on one thread.
CutPaths defaultCutPaths(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface);

/// Pieces of a full cut: every piece closed, 2-manifold, oriented, positive
/// volume, no degenerate triangle; volumes sum to the input's (1e-9
/// relative); the non-cap area equals the input's (1e-9 relative; with the
/// area of cancelled zero-thickness pairs, see merge.h); every cap
/// vertex lies on R(u, v) and every Interior vertex of a piece is a cap vertex.
void expectValidSolidCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                         const std::string& label);

}  // namespace freecut::test
