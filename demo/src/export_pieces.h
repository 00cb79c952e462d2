#pragma once
// Every piece entity into one .glb, in world placement (one node per piece,
// translated to its centre of mass, geometry turned to its world orientation).

#include <string>

#include "freecut/engine/registry.h"
#include "freecut/gltf/gltf.h"

namespace freecut::demo {

struct ExportOutcome {
    bool ok = false;
    std::size_t pieces = 0;  ///< nodes written
    std::size_t bytes = 0;   ///< file size
    double ms = 0.0;         ///< building the nodes and writing the file
    std::string error;       ///< why nothing was written, when !ok
};

/// Writes the alive entities with Piece + Transform + MeshData to `path`.
/// No pieces: ok = false with a message, nothing written.
[[nodiscard]] ExportOutcome exportPieces(engine::Registry& registry, const std::string& path,
                                         const gltf::WriteOptions& options = {});

/// Writes one entity (a piece or an uncut object with Transform + MeshData),
/// e.g. the one a click selected. A dead or meshless entity: ok = false, nothing written.
[[nodiscard]] ExportOutcome exportEntity(engine::Registry& registry, engine::Entity entity, const std::string& path,
                                         const gltf::WriteOptions& options = {});

}  // namespace freecut::demo
