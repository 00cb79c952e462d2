#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "freecut/engine/components.h"
#include "freecut/engine/registry.h"

namespace freecut::engine {
namespace {

struct Health {
    int points = 0;
};
struct Tag {
    char letter = 'a';
};

TEST(Registry, CreateGivesDistinctAliveEntities) {
    Registry registry;
    const Entity a = registry.create();
    const Entity b = registry.create();
    EXPECT_NE(a, b);
    EXPECT_TRUE(registry.alive(a));
    EXPECT_TRUE(registry.alive(b));
    EXPECT_EQ(registry.aliveCount(), 2u);
    EXPECT_FALSE(registry.valid(kNullEntity));
}

TEST(Registry, DestroyIsDeferredUntilFlush) {
    Registry registry;
    const Entity e = registry.create();
    registry.emplace<Health>(e, 7);
    registry.destroy(e);
    EXPECT_FALSE(registry.alive(e));
    EXPECT_TRUE(registry.valid(e)) << "components stay readable until flush";
    EXPECT_EQ(registry.get<Health>(e).points, 7);
    EXPECT_TRUE(registry.entitiesWith<Health>().empty()) << "a destroyed entity leaves every view at once";
    registry.flush();
    EXPECT_FALSE(registry.valid(e));
    EXPECT_EQ(registry.tryGet<Health>(e), nullptr);
    EXPECT_EQ(registry.aliveCount(), 0u);
}

TEST(Registry, ReusedSlotBumpsGenerationAndRejectsStaleIds) {
    Registry registry;
    const Entity old = registry.create();
    registry.emplace<Health>(old, 1);
    registry.destroy(old);
    registry.flush();
    const Entity reused = registry.create();
    EXPECT_EQ(reused.index, old.index);
    EXPECT_EQ(reused.generation, old.generation + 1);
    EXPECT_FALSE(registry.valid(old));
    EXPECT_FALSE(registry.has<Health>(reused)) << "a reused slot starts empty";
    registry.destroy(old);  // a stale id must not destroy the new entity
    EXPECT_TRUE(registry.alive(reused));
    registry.remove<Health>(old);
    EXPECT_EQ(registry.tryGet<Health>(old), nullptr);
}

TEST(Registry, EmplaceReplacesAndRemoveRemoves) {
    Registry registry;
    const Entity e = registry.create();
    registry.emplace<Health>(e, 3);
    registry.emplace<Health>(e, 9);
    EXPECT_EQ(registry.get<Health>(e).points, 9);
    EXPECT_EQ(registry.entitiesWith<Health>().size(), 1u);
    registry.remove<Health>(e);
    EXPECT_FALSE(registry.has<Health>(e));
    EXPECT_TRUE(registry.alive(e));
}

TEST(Registry, ViewsVisitExactlyTheEntitiesWithEveryComponent) {
    Registry registry;
    std::set<std::uint32_t> both;
    for (int i = 0; i < 100; ++i) {
        const Entity e = registry.create();
        if (i % 2 == 0) registry.emplace<Health>(e, i);
        if (i % 3 == 0) registry.emplace<Tag>(e);
        if (i % 6 == 0) both.insert(e.index);
    }
    std::set<std::uint32_t> visited;
    int sum = 0;
    registry.each<Health, Tag>([&](Entity e, Health& h, Tag&) {
        visited.insert(e.index);
        sum += h.points;
    });
    EXPECT_EQ(visited, both);
    EXPECT_EQ(sum, 0 + 6 + 12 + 18 + 24 + 30 + 36 + 42 + 48 + 54 + 60 + 66 + 72 + 78 + 84 + 90 + 96);
    EXPECT_EQ((registry.entitiesWith<Tag, Health>().size()), both.size()) << "order of the types does not matter";
}

TEST(Registry, DestroyAndCreateDuringIterationAreSafe) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 50; ++i) {
        entities.push_back(registry.create());
        registry.emplace<Health>(entities.back(), i);
    }
    int visits = 0;
    registry.each<Health>([&](Entity e, Health& h) {
        ++visits;
        // Destroy the next entity in creation order and spawn a new one with the same component:
        // neither may be visited, and no reference may dangle.
        const std::size_t position = static_cast<std::size_t>(h.points);
        if (position + 1 < entities.size()) registry.destroy(entities[position + 1]);
        const Entity spawned = registry.create();
        registry.emplace<Health>(spawned, 1000);
        registry.destroy(e);
    });
    EXPECT_EQ(visits, 25) << "every other entity was destroyed before its turn";
    registry.flush();
    EXPECT_EQ(registry.aliveCount(), 25u);
    for (Entity e : registry.entitiesWith<Health>()) EXPECT_EQ(registry.get<Health>(e).points, 1000);
}

TEST(Registry, RemovingComponentsDuringIterationSkipsThem) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 10; ++i) {
        entities.push_back(registry.create());
        registry.emplace<Health>(entities.back(), i);
        registry.emplace<Tag>(entities.back());
    }
    int visits = 0;
    registry.each<Health, Tag>([&](Entity, Health&, Tag&) {
        ++visits;
        for (Entity other : entities) registry.remove<Tag>(other);
    });
    EXPECT_EQ(visits, 1);
}

TEST(Registry, SnapshotRestoresEveryComponentOnANewId) {
    Registry registry;
    const Entity e = registry.create();
    registry.emplace<Health>(e, 42);
    Transform transform;
    transform.position = {1.0f, 2.0f, 3.0f};
    registry.emplace<Transform>(e, transform);
    const EntitySnapshot snapshot = registry.snapshot(e);
    registry.destroy(e);
    registry.flush();
    const Entity restored = registry.restore(snapshot);
    EXPECT_NE(restored, e);
    EXPECT_EQ(registry.get<Health>(restored).points, 42);
    EXPECT_EQ(registry.get<Transform>(restored).position, transform.position);
    EXPECT_FALSE(registry.has<Tag>(restored));
    EXPECT_TRUE(registry.snapshot(e).components.empty()) << "a stale id has nothing to snapshot";
}

}  // namespace
}  // namespace freecut::engine
