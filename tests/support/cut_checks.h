#pragma once
// Invariants every cut must keep, asserted with GoogleTest after each stage.

#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"

namespace freecut::test {

/// Pieces of a cut *before caps*: each piece is manifold and oriented, its
/// boundary edges are exactly its cut-loop sides, every loop bounds exactly
/// two piece sides, the pieces' areas sum to the input's (1e-9 relative), and
/// every cut point lies on the ruled surface.
void expectValidOpenCut(const Mesh& input, const RuledSurface& surface, const CutResult& result,
                        const std::string& label);

/// Largest distance between a loop point and R(u, v) at its parameters, over
/// the crossings (snapped = false) or over the vertices they snapped to.
double maxLoopDistanceToSurface(const RuledSurface& surface, const CutResult& result, bool snapped);

}  // namespace freecut::test
