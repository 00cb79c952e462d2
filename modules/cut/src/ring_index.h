#pragma once
// The neighbours of index i in a ring of n indices (i < n), without the
// division a `%` by a run-time n costs (tens of cycles; the subdivision and
// the ear clipping take several per crossed triangle).

#include <cstddef>

namespace freecut::detail {

template <typename Index>
constexpr Index nextInRing(Index i, Index n) {
    return i + 1 == n ? Index{0} : i + 1;
}

template <typename Index>
constexpr Index previousInRing(Index i, Index n) {
    return i == 0 ? n - 1 : i - 1;
}

}  // namespace freecut::detail
