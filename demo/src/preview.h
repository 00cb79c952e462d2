#pragma once
// What a stroke would do, without doing it: the cut polylines it would make
// on each object and the candidate faces, for the live preview and the
// debug views.

#include <glm/vec3.hpp>
#include <vector>

#include "freecut/cut/ruled_surface.h"
#include "freecut/engine/registry.h"

namespace freecut::demo {

struct CutPreview {
    std::vector<std::vector<glm::vec3>> loops;  ///< world polylines (closed loops) of the cut
    std::vector<glm::vec3> candidateTriangles;  ///< world triangles (triples) the surface may touch
    std::size_t objectsTouched = 0;             ///< objects whose cut would make at least one loop
};

/// Cuts (without caps, nothing changes) every Sliceable entity the world
/// surface may touch and collects its loops; with `candidates` also the
/// candidate triangles. Precondition: a valid surface (buildRuledSurface Ok).
[[nodiscard]] CutPreview previewCut(engine::Registry& registry, const RuledSurface& worldSurface, bool candidates);

/// The ruled surface as translucent-ready world triangles: a strip over the
/// curve (u in [0,1], `segments` steps) between eye distances `near` and
/// `far` along the generators (a cone's v; a cylinder's offset).
[[nodiscard]] std::vector<glm::vec3> surfaceStrip(const RuledSurface& surface, int segments, double nearV, double farV);

}  // namespace freecut::demo
