#pragma once
// Disjoint sets with path halving and union by size; used for connected
// components (validators, split) and vertex fans.

#include <cstdint>
#include <numeric>
#include <vector>

#include "freecut/cut/assert.h"

namespace freecut::detail {

class UnionFind {
public:
    explicit UnionFind(std::size_t count = 0) { reset(count); }

    /// `count` singletons again, reusing the storage.
    void reset(std::size_t count) {
        parent_.resize(count);
        std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
        size_.assign(count, 1);
    }

    std::uint32_t find(std::uint32_t x) {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }

    /// Puts singleton x in root's set (root a set's root): a union known to
    /// join two sets, without the finds.
    void attach(std::uint32_t x, std::uint32_t root) {
        FREECUT_ASSERT(parent_[x] == x && size_[x] == 1 && parent_[root] == root, "attach takes a singleton and a root");
        parent_[x] = root;
        ++size_[root];
    }

    /// Returns true when a and b were in different sets.
    bool unite(std::uint32_t a, std::uint32_t b) {
        // Most unions over a mesh join elements already in one set, and after
        // path halving they usually share a parent: skip the two finds.
        if (parent_[a] == parent_[b]) return false;
        a = find(a);
        b = find(b);
        if (a == b) return false;
        if (size_[a] < size_[b]) std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
        return true;
    }

private:
    std::vector<std::uint32_t> parent_;
    std::vector<std::uint32_t> size_;
};

}  // namespace freecut::detail
