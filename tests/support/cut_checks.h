#pragma once
// Invariants every cut must keep, asserted with GoogleTest after each stage.

#include <string>

#include <gtest/gtest.h>

#include "cut_invariants.h"
#include "freecut/cut/cut.h"

namespace freecut::test {

/// Pieces of a cut *before caps*: each piece is manifold and oriented, its
/// boundary edges are exactly its cut-loop sides, every loop bounds exactly
/// two piece sides, the pieces' areas sum to the input's (1e-9 relative), and
/// every cut point lies on the ruled surface.
void expectValidOpenCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                        const std::string& label);

/// Options for a cut that stops after the split (open pieces, for stage tests).
CutOptions openCut();

/// Pieces of a full cut: every piece closed, 2-manifold, oriented, positive
/// volume, no degenerate triangle; volumes sum to the input's (1e-9
/// relative); the non-cap area equals the input's (1e-9 relative; with the
/// area of cancelled zero-thickness pairs, see merge.h); every cap
/// vertex lies on R(u, v) and every Interior vertex of a piece is a cap vertex.
void expectValidSolidCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                         const std::string& label);

}  // namespace freecut::test
