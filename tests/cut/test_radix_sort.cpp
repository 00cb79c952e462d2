// detail::radixSort: a stable sort by a 64-bit key that passes only over the
// key bytes in which some keys differ. Checked against std::stable_sort on
// keys that vary in no byte, one byte, scattered bytes and all eight, on
// both sides of the insertion-sort threshold.

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/radix_sort.h"

namespace freecut {
namespace {

struct Item {
    std::uint64_t key;
    std::uint32_t order;  // position before sorting: shows stability
    bool operator==(const Item&) const = default;
};

// `count` items whose keys are random in the bits of `mask` and equal to `base` elsewhere.
std::vector<Item> randomItems(std::size_t count, std::uint64_t mask, std::uint64_t base, std::uint32_t seed) {
    std::mt19937_64 random(seed);
    std::vector<Item> items(count);
    for (std::size_t i = 0; i < count; ++i) items[i] = {(random() & mask) | (base & ~mask), static_cast<std::uint32_t>(i)};
    return items;
}

void expectSortedLikeStableSort(std::vector<Item> items) {
    std::vector<Item> expected = items;
    std::stable_sort(expected.begin(), expected.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
    std::vector<Item> scratch;
    detail::radixSort(items, scratch, [](const Item& item) { return item.key; });
    EXPECT_EQ(items, expected);
}

TEST(RadixSort, SortsStablyWhateverBytesOfTheKeysVary) {
    const std::uint64_t masks[] = {
        0,                       // every key equal
        0xffu,                   // one low byte
        0xff0000ff00ull,         // two scattered bytes, few distinct keys: many ties
        0xffff'0000'ffffull,     // a pair key's shape: low bytes of both halves
        0xff00'0000'0000'0000ull,  // the top byte only
        ~std::uint64_t{0},       // all eight
    };
    std::uint32_t seed = 1;
    for (const std::uint64_t mask : masks) {
        for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{64},
                                        std::size_t{65}, std::size_t{1000}, std::size_t{20000}}) {
            SCOPED_TRACE(testing::Message() << "mask " << std::hex << mask << std::dec << ", " << count << " items");
            expectSortedLikeStableSort(randomItems(count, mask, 0x0123'4567'89ab'cdefull, seed++));
        }
    }
}

TEST(RadixSort, PlainKeysAndAReusedScratch) {
    std::vector<std::uint64_t> scratch;
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        std::vector<std::uint64_t> keys;
        for (const Item& item : randomItems(5000, 0xffff'0000'ffffull, 0, seed)) keys.push_back(item.key);
        std::vector<std::uint64_t> expected = keys;
        std::sort(expected.begin(), expected.end());
        detail::radixSort(keys, scratch);
        EXPECT_EQ(keys, expected);
    }
}

}  // namespace
}  // namespace freecut
