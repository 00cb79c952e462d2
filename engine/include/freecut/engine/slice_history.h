#pragma once
// Undo for the slice system: what each slice replaced and what it spawned.

#include <cstddef>
#include <vector>

#include "freecut/engine/registry.h"

namespace freecut::engine {

/// An entity a slice step destroyed: its id then and every component it had.
struct ReplacedEntity {
    Entity id;
    EntitySnapshot components;
};

/// One slice step that cut at least one entity.
struct SliceRecord {
    std::vector<ReplacedEntity> replaced;  ///< the entities the step destroyed
    std::vector<Entity> spawned;           ///< the pieces it made
};

struct SliceHistory {
    std::vector<SliceRecord> records;  ///< oldest first
    std::size_t maxRecords = 64;       ///< older records are dropped beyond this many
};

/// Appends a record, dropping the oldest beyond maxRecords.
void pushSliceRecord(SliceHistory& history, SliceRecord record);

/// Undoes the most recent record: destroys its pieces that still exist
/// (deferred) and recreates the entities it replaced with the same component
/// values under new ids (the old ids stay stale). Render and physics handles
/// (MeshRenderer::gpuMesh / uploadedVersion, RigidBody::bodyId) are reset so
/// the systems make fresh ones. Returns the recreated entities, in the order
/// they were cut; empty when the history is empty. Older records that list a
/// recreated entity among their pieces are updated to its new id, so undoing
/// step after step walks back to the originals.
std::vector<Entity> undoLastSlice(Registry& registry, SliceHistory& history);

}  // namespace freecut::engine
