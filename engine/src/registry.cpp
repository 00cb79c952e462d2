#include "freecut/engine/registry.h"

namespace freecut::engine {

Entity Registry::create() {
    std::uint32_t index;
    if (!freeSlots_.empty()) {
        index = freeSlots_.back();
        freeSlots_.pop_back();
    } else {
        index = static_cast<std::uint32_t>(slots_.size());
        FREECUT_ASSERT(index != Entity::kInvalidIndex, "entity slots exhausted");
        slots_.emplace_back();
    }
    Slot& slot = slots_[index];
    slot.inUse = true;
    slot.pendingDestroy = false;
    ++aliveCount_;
    return Entity{index, slot.generation};
}

void Registry::destroy(Entity entity) {
    if (!alive(entity)) return;
    slots_[entity.index].pendingDestroy = true;
    pendingDestroy_.push_back(entity);
    --aliveCount_;
}

void Registry::flush() {
    // Swap first: nothing here can destroy more, but keep the loop independent of it.
    std::vector<Entity> pending;
    pending.swap(pendingDestroy_);
    for (Entity entity : pending) {
        for (const std::unique_ptr<PoolBase>& pool : pools_) {
            if (pool) pool->erase(entity.index);
        }
        Slot& slot = slots_[entity.index];
        slot.inUse = false;
        slot.pendingDestroy = false;
        ++slot.generation;
        freeSlots_.push_back(entity.index);
    }
}

EntitySnapshot Registry::snapshot(Entity entity) const {
    EntitySnapshot result;
    if (!valid(entity)) return result;
    for (const std::unique_ptr<PoolBase>& pool : pools_) {
        if (!pool) continue;
        if (std::shared_ptr<const ComponentCopy> copy = pool->copy(entity.index)) {
            result.components.push_back(std::move(copy));
        }
    }
    return result;
}

Entity Registry::restore(const EntitySnapshot& snapshot) {
    const Entity entity = create();
    for (const std::shared_ptr<const ComponentCopy>& component : snapshot.components) {
        component->emplaceInto(*this, entity);
    }
    return entity;
}

}  // namespace freecut::engine
