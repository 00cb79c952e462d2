#pragma once
// A small hash table for the cut's per-cut edge lists (cut_paths.cpp's
// candidate edges, split.cpp's fan edges), keyed by pairs of vertex ids.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace freecut::detail {

// Edge key -> value by open addressing (linear probing) in one array sized
// once per cut: no allocation per edge, as a node-based map makes. A key is
// never 0 (the empty slot): a pair of vertex ids packed in 64 bits, of two
// different vertices or offset by one.
template <typename Value>
class EdgeKeyTable {
public:
    /// Empty, without slots (a table a cut may not use costs no allocation): the first insertion makes them.
    EdgeKeyTable() = default;
    /// Room for `capacity` keys without growing.
    explicit EdgeKeyTable(std::size_t capacity) {
        std::size_t slots = 16;
        while (slots < 2 * capacity) slots *= 2;
        slots_.assign(slots, Slot{});
        mask_ = slots - 1;
    }
    /// The value of `key` and whether it was inserted just now (then value-initialised).
    std::pair<Value*, bool> tryEmplace(std::uint64_t key) {
        if (2 * (size_ + 1) > slots_.size()) grow();
        std::size_t i = slotOf(key);
        for (; slots_[i].key != 0; i = (i + 1) & mask_) {
            if (slots_[i].key == key) return {&slots_[i].value, false};
        }
        slots_[i] = {key, Value{}};
        ++size_;
        return {&slots_[i].value, true};
    }
    [[nodiscard]] const Value* find(std::uint64_t key) const {
        if (slots_.empty()) return nullptr;
        for (std::size_t i = slotOf(key); slots_[i].key != 0; i = (i + 1) & mask_) {
            if (slots_[i].key == key) return &slots_[i].value;
        }
        return nullptr;
    }
    [[nodiscard]] std::size_t size() const { return size_; }
    /// Changes only when the table grows (which moves every value).
    [[nodiscard]] std::size_t slotCount() const { return slots_.size(); }

private:
    [[nodiscard]] std::size_t slotOf(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
    }
    void grow() {
        EdgeKeyTable bigger(slots_.size());
        for (const Slot& slot : slots_) {
            if (slot.key != 0) *bigger.tryEmplace(slot.key).first = slot.value;
        }
        *this = std::move(bigger);
    }
    // A key beside its value: a lookup reads one cache line, not two.
    struct Slot {
        std::uint64_t key = 0;
        Value value{};
    };
    std::vector<Slot> slots_;
    std::size_t mask_ = 0, size_ = 0;
};

}  // namespace freecut::detail
