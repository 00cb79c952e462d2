#include "freecut/engine/slice_history.h"

#include <algorithm>

#include "freecut/engine/components.h"

namespace freecut::engine {

void pushSliceRecord(SliceHistory& history, SliceRecord record) {
    history.records.push_back(std::move(record));
    if (history.records.size() > history.maxRecords) {
        history.records.erase(
            history.records.begin(),
            history.records.begin() + static_cast<std::ptrdiff_t>(history.records.size() - history.maxRecords));
    }
}

std::vector<Entity> undoLastSlice(Registry& registry, SliceHistory& history) {
    std::vector<Entity> restored;
    if (history.records.empty()) return restored;
    const SliceRecord record = std::move(history.records.back());
    history.records.pop_back();
    for (Entity piece : record.spawned) registry.destroy(piece);
    for (const ReplacedEntity& replaced : record.replaced) {
        const Entity entity = registry.restore(replaced.components);
        for (SliceRecord& older : history.records) {
            std::replace(older.spawned.begin(), older.spawned.end(), replaced.id, entity);
        }
        if (MeshRenderer* renderer = registry.tryGet<MeshRenderer>(entity)) {
            renderer->gpuMesh = 0;
            renderer->uploadedVersion = 0;
        }
        if (RigidBody* body = registry.tryGet<RigidBody>(entity)) body->bodyId = 0;
        restored.push_back(entity);
    }
    return restored;
}

}  // namespace freecut::engine
