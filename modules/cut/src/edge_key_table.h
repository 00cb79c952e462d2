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
    explicit EdgeKeyTable(std::size_t capacity = 0) {
        std::size_t slots = 16;
        while (slots < 2 * capacity) slots *= 2;
        keys_.assign(slots, 0);
        values_.resize(slots);
        mask_ = slots - 1;
    }
    /// The value of `key` and whether it was inserted just now (then value-initialised).
    std::pair<Value*, bool> tryEmplace(std::uint64_t key) {
        if (2 * (size_ + 1) > keys_.size()) grow();
        std::size_t i = slotOf(key);
        for (; keys_[i] != 0; i = (i + 1) & mask_) {
            if (keys_[i] == key) return {&values_[i], false};
        }
        keys_[i] = key;
        values_[i] = Value{};
        ++size_;
        return {&values_[i], true};
    }
    [[nodiscard]] const Value* find(std::uint64_t key) const {
        for (std::size_t i = slotOf(key); keys_[i] != 0; i = (i + 1) & mask_) {
            if (keys_[i] == key) return &values_[i];
        }
        return nullptr;
    }
    [[nodiscard]] std::size_t size() const { return size_; }
    /// Changes only when the table grows (which moves every value).
    [[nodiscard]] std::size_t slotCount() const { return keys_.size(); }

private:
    [[nodiscard]] std::size_t slotOf(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
    }
    void grow() {
        EdgeKeyTable bigger(keys_.size());
        for (std::size_t i = 0; i < keys_.size(); ++i) {
            if (keys_[i] != 0) *bigger.tryEmplace(keys_[i]).first = values_[i];
        }
        *this = std::move(bigger);
    }
    std::vector<std::uint64_t> keys_;
    std::vector<Value> values_;
    std::size_t mask_ = 0, size_ = 0;
};

}  // namespace freecut::detail
