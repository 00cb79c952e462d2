#pragma once
// The entity registry: generational ids and one dense pool (a sparse set)
// per component type. Components are plain copyable structs.
//
//   Registry registry;
//   Entity e = registry.create();
//   registry.emplace<Transform>(e);
//   registry.each<Transform, MeshData>([](Entity, Transform& t, MeshData& m) { ... });
//   registry.destroy(e);   // leaves every view now, freed at the next flush()
//   registry.flush();      // the defined point where destroyed entities go away
//
// Iteration is over a copy of the smallest pool's entity list, so a callback
// may create and destroy entities and add or remove components: entities made
// during a walk are not visited, destroyed ones are skipped from then on.
// References to components stay valid until a component of the same type is
// added (the pool may grow) or removed, or until flush().

#include <algorithm>
#include <cstddef>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "freecut/cut/assert.h"
#include "freecut/engine/entity.h"

namespace freecut::engine {

class Registry;

namespace detail {

inline std::size_t nextComponentTypeId() {
    static std::size_t next = 0;
    return next++;
}

/// A small dense id per component type (the index of its pool).
template <typename Component>
std::size_t componentTypeId() {
    static const std::size_t id = nextComponentTypeId();
    return id;
}

}  // namespace detail

/// One component value of a snapshotted entity, able to put itself back.
class ComponentCopy {
public:
    virtual ~ComponentCopy() = default;
    virtual void emplaceInto(Registry& registry, Entity entity) const = 0;
};

/// Every (copyable) component an entity had, by value (see Registry::snapshot).
struct EntitySnapshot {
    std::vector<std::shared_ptr<const ComponentCopy>> components;
};

/// Type-erased face of a component pool.
class PoolBase {
public:
    virtual ~PoolBase() = default;
    [[nodiscard]] virtual bool contains(std::uint32_t index) const = 0;
    virtual void erase(std::uint32_t index) = 0;
    [[nodiscard]] virtual std::size_t size() const = 0;
    [[nodiscard]] virtual const std::vector<Entity>& entities() const = 0;
    /// Null when the component type is not copyable (it is then left out of snapshots).
    [[nodiscard]] virtual std::shared_ptr<const ComponentCopy> copy(std::uint32_t index) const = 0;
};

/// Sparse set: sparse[index] -> position in the dense arrays.
template <typename Component>
class Pool final : public PoolBase {
public:
    static constexpr std::uint32_t kAbsent = Entity::kInvalidIndex;

    [[nodiscard]] bool contains(std::uint32_t index) const override {
        return index < sparse_.size() && sparse_[index] != kAbsent;
    }
    [[nodiscard]] std::size_t size() const override { return dense_.size(); }
    [[nodiscard]] const std::vector<Entity>& entities() const override { return dense_; }

    template <typename... Args>
    Component& emplace(Entity entity, Args&&... args) {
        if (contains(entity.index)) {
            Component& slot = components_[sparse_[entity.index]];
            slot = Component{std::forward<Args>(args)...};
            return slot;
        }
        if (entity.index >= sparse_.size()) sparse_.resize(entity.index + 1, kAbsent);
        sparse_[entity.index] = static_cast<std::uint32_t>(dense_.size());
        dense_.push_back(entity);
        components_.push_back(Component{std::forward<Args>(args)...});
        return components_.back();
    }

    [[nodiscard]] Component* find(std::uint32_t index) {
        return contains(index) ? &components_[sparse_[index]] : nullptr;
    }
    [[nodiscard]] const Component* find(std::uint32_t index) const {
        return contains(index) ? &components_[sparse_[index]] : nullptr;
    }

    void erase(std::uint32_t index) override {
        if (!contains(index)) return;
        const std::uint32_t position = sparse_[index];
        const std::uint32_t last = static_cast<std::uint32_t>(dense_.size() - 1);
        if (position != last) {
            dense_[position] = dense_[last];
            components_[position] = std::move(components_[last]);
            sparse_[dense_[position].index] = position;
        }
        dense_.pop_back();
        components_.pop_back();
        sparse_[index] = kAbsent;
    }

    [[nodiscard]] std::shared_ptr<const ComponentCopy> copy(std::uint32_t index) const override;

private:
    std::vector<std::uint32_t> sparse_;
    std::vector<Entity> dense_;
    std::vector<Component> components_;
};

class Registry {
public:
    Registry() = default;
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;
    Registry(Registry&&) = default;
    Registry& operator=(Registry&&) = default;

    /// A new entity with no components (reuses a freed slot with its bumped generation).
    Entity create();
    /// Marks `entity` for destruction: it leaves every view and alive() at once;
    /// its components stay readable until flush(). Stale or null ids are ignored.
    void destroy(Entity entity);
    /// Destroys the marked entities: their components go, their slots are freed
    /// (generation + 1). Call it once per frame, outside any iteration.
    void flush();

    /// The id names a live slot (destroyed-but-not-flushed entities included).
    [[nodiscard]] bool valid(Entity entity) const {
        return entity.index < slots_.size() && slots_[entity.index].generation == entity.generation &&
               slots_[entity.index].inUse;
    }
    /// Valid and not marked for destruction.
    [[nodiscard]] bool alive(Entity entity) const { return valid(entity) && !slots_[entity.index].pendingDestroy; }
    /// Live entities (not marked for destruction).
    [[nodiscard]] std::size_t aliveCount() const { return aliveCount_; }

    /// Adds (or replaces) a component. Precondition: valid(entity).
    template <typename Component, typename... Args>
    Component& emplace(Entity entity, Args&&... args) {
        FREECUT_ASSERT(valid(entity), "emplace on a stale or null entity");
        return pool<Component>().emplace(entity, std::forward<Args>(args)...);
    }
    /// Removes a component if present (stale ids are ignored).
    template <typename Component>
    void remove(Entity entity) {
        if (valid(entity)) pool<Component>().erase(entity.index);
    }
    /// The component, or null when absent or the id is stale.
    template <typename Component>
    [[nodiscard]] Component* tryGet(Entity entity) {
        return valid(entity) ? pool<Component>().find(entity.index) : nullptr;
    }
    template <typename Component>
    [[nodiscard]] const Component* tryGet(Entity entity) const {
        const Pool<Component>* existing = findPool<Component>();
        return valid(entity) && existing ? existing->find(entity.index) : nullptr;
    }
    /// The component. Precondition: has<Component>(entity).
    template <typename Component>
    [[nodiscard]] Component& get(Entity entity) {
        Component* component = tryGet<Component>(entity);
        FREECUT_ASSERT(component != nullptr, "get of a component the entity does not have");
        return *component;
    }
    template <typename Component>
    [[nodiscard]] const Component& get(Entity entity) const {
        const Component* component = tryGet<Component>(entity);
        FREECUT_ASSERT(component != nullptr, "get of a component the entity does not have");
        return *component;
    }
    template <typename Component>
    [[nodiscard]] bool has(Entity entity) const {
        return tryGet<Component>(entity) != nullptr;
    }

    /// Calls f(Entity, Components&...) for every alive entity that has all of
    /// them, walking the smallest of their pools (see the file comment for
    /// what f may do).
    template <typename... Components, typename Function>
    void each(Function&& f) {
        static_assert(sizeof...(Components) > 0, "each needs at least one component type");
        for (Entity entity : entitiesWith<Components...>()) {
            if (!alive(entity)) continue;  // destroyed by an earlier call of f
            auto components = std::make_tuple(pool<Components>().find(entity.index)...);
            const bool all = std::apply([](auto*... c) { return ((c != nullptr) && ...); }, components);
            if (!all) continue;  // a component removed by an earlier call of f
            std::apply([&](auto*... c) { f(entity, *c...); }, components);
        }
    }

    /// The alive entities that have every listed component, in the smallest
    /// pool's order (a copy: safe to change the registry while using it).
    template <typename... Components>
    [[nodiscard]] std::vector<Entity> entitiesWith() {
        const PoolBase* pools[] = {&pool<Components>()...};
        const PoolBase* smallest =
            *std::min_element(std::begin(pools), std::end(pools),
                              [](const PoolBase* a, const PoolBase* b) { return a->size() < b->size(); });
        std::vector<Entity> result;
        result.reserve(smallest->size());
        for (Entity entity : smallest->entities()) {
            const bool all = std::all_of(std::begin(pools), std::end(pools),
                                         [&](const PoolBase* p) { return p->contains(entity.index); });
            if (all && alive(entity)) result.push_back(entity);
        }
        return result;
    }

    /// Copies of every copyable component of `entity` (empty for a stale id).
    [[nodiscard]] EntitySnapshot snapshot(Entity entity) const;
    /// A new entity with the snapshot's components (a new id: the old one stays stale).
    Entity restore(const EntitySnapshot& snapshot);

private:
    struct Slot {
        std::uint32_t generation = 0;
        bool inUse = false;
        bool pendingDestroy = false;
    };

    template <typename Component>
    Pool<Component>& pool() {
        const std::size_t id = detail::componentTypeId<Component>();
        if (id >= pools_.size()) pools_.resize(id + 1);
        if (!pools_[id]) pools_[id] = std::make_unique<Pool<Component>>();
        return static_cast<Pool<Component>&>(*pools_[id]);
    }
    template <typename Component>
    const Pool<Component>* findPool() const {
        const std::size_t id = detail::componentTypeId<Component>();
        return id < pools_.size() ? static_cast<const Pool<Component>*>(pools_[id].get()) : nullptr;
    }

    std::vector<Slot> slots_;
    std::vector<std::uint32_t> freeSlots_;
    std::vector<Entity> pendingDestroy_;
    std::vector<std::unique_ptr<PoolBase>> pools_;
    std::size_t aliveCount_ = 0;
};

template <typename Component>
class TypedComponentCopy final : public ComponentCopy {
public:
    explicit TypedComponentCopy(Component value) : value_(std::move(value)) {}
    void emplaceInto(Registry& registry, Entity entity) const override { registry.emplace<Component>(entity, value_); }

private:
    Component value_;
};

template <typename Component>
std::shared_ptr<const ComponentCopy> Pool<Component>::copy(std::uint32_t index) const {
    if constexpr (std::is_copy_constructible_v<Component>) {
        const Component* component = find(index);
        return component ? std::make_shared<TypedComponentCopy<Component>>(*component) : nullptr;
    } else {
        return nullptr;
    }
}

}  // namespace freecut::engine
