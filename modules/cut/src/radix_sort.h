#pragma once
// A stable sort by a 64-bit unsigned key, a byte at a time from the lowest
// (LSD radix), for the split's per-cut lists keyed by pairs of vertex ids:
// their keys agree in most upper bytes, which are skipped, so a list costs a
// few linear passes instead of a comparison sort's n log n.

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace freecut::detail {

/// Sorts `items` by key(item), stably; `scratch` is working memory (its
/// contents are replaced; keeping it from call to call saves allocations).
template <typename T, typename KeyOf>
void radixSort(std::vector<T>& items, std::vector<T>& scratch, KeyOf keyOf) {
    // Below this, an insertion sort's few moves are cheaper than the byte histograms.
    constexpr std::size_t kInsertionSortBelow = 64;
    if (items.size() < kInsertionSortBelow) {
        for (std::size_t i = 1; i < items.size(); ++i) {
            T item = items[i];
            std::size_t j = i;
            for (; j > 0 && keyOf(items[j - 1]) > keyOf(item); --j) items[j] = items[j - 1];
            items[j] = item;
        }
        return;
    }
    // The bytes in which some keys differ, found first: only those are
    // counted and passed over (the split's keys vary in two to four of eight).
    std::uint64_t any = 0, all = ~std::uint64_t{0};
    for (const T& item : items) {
        const std::uint64_t key = keyOf(item);
        any |= key;
        all &= key;
    }
    const std::uint64_t varying = any ^ all;
    std::array<int, 8> shifts{};
    int passes = 0;
    for (int byte = 0; byte < 8; ++byte) {
        if (((varying >> (8 * byte)) & 0xffu) != 0) shifts[passes++] = 8 * byte;
    }
    std::array<std::array<std::uint32_t, 256>, 8> counts;
    for (int pass = 0; pass < passes; ++pass) counts[pass].fill(0);
    for (const T& item : items) {
        const std::uint64_t key = keyOf(item);
        for (int pass = 0; pass < passes; ++pass) ++counts[pass][(key >> shifts[pass]) & 0xffu];
    }
    scratch.resize(items.size());
    for (int pass = 0; pass < passes; ++pass) {
        std::uint32_t offset = 0;
        for (std::uint32_t& count : counts[pass]) offset += std::exchange(count, offset);
        const int shift = shifts[pass];
        for (const T& item : items) scratch[counts[pass][(keyOf(item) >> shift) & 0xffu]++] = item;
        items.swap(scratch);
    }
}

/// The same for plain keys.
inline void radixSort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& scratch) {
    radixSort(keys, scratch, [](std::uint64_t key) { return key; });
}

}  // namespace freecut::detail
