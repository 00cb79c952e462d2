// The cut's edge-key hash table (modules/cut/src/edge_key_table.h): open
// addressing sized once per cut, empty until used when default-made.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/edge_key_table.h"

namespace {

using freecut::detail::EdgeKeyTable;

std::uint64_t keyOf(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{a} << 32) | (std::uint64_t{b} + 1);  // never 0, as the cut's keys
}

TEST(EdgeKeyTable, DefaultMadeTableHasNoSlotsAndFindsNothing) {
    const EdgeKeyTable<int> table;
    EXPECT_EQ(table.slotCount(), 0u) << "an unused table costs no allocation";
    EXPECT_EQ(table.size(), 0u);
    EXPECT_EQ(table.find(keyOf(1, 2)), nullptr);
}

TEST(EdgeKeyTable, DefaultMadeTableGrowsOnItsFirstInsertionAndKeepsEveryValue) {
    EdgeKeyTable<int> table;
    for (std::uint32_t i = 0; i < 100; ++i) {
        auto [value, inserted] = table.tryEmplace(keyOf(i, i + 7));
        ASSERT_TRUE(inserted);
        EXPECT_EQ(*value, 0) << "a new value is value-initialised";
        *value = static_cast<int>(i);
    }
    EXPECT_EQ(table.size(), 100u);
    EXPECT_GE(table.slotCount(), 200u) << "at most half full";
    for (std::uint32_t i = 0; i < 100; ++i) {
        const int* value = table.find(keyOf(i, i + 7));
        ASSERT_NE(value, nullptr);
        EXPECT_EQ(*value, static_cast<int>(i));
        EXPECT_EQ(table.find(keyOf(i + 7, i)), nullptr) << "the key is ordered";
    }
    auto [again, inserted] = table.tryEmplace(keyOf(5, 12));
    EXPECT_FALSE(inserted);
    EXPECT_EQ(*again, 5);
}

TEST(EdgeKeyTable, TableSizedForItsKeysNeverGrows) {
    EdgeKeyTable<int> table(64);
    const std::size_t slots = table.slotCount();
    for (std::uint32_t i = 0; i < 64; ++i) table.tryEmplace(keyOf(i, 2 * i + 1));
    EXPECT_EQ(table.slotCount(), slots) << "the values' addresses stay valid while it fills";
}

}  // namespace
