// Sorting the short key lists of the bug step (a bug's repellers, the trees in its reach) without
// allocating and, for the usual case of at most 8, without a branch: Batcher's odd-even merge
// network of 19 compare-exchanges, each a pair of min and max, so the order of the keys costs no
// mispredicted jumps. Longer lists (rare) fall back to insertion. The network is checked in the
// tests on every 0-1 input, which by the 0-1 principle proves it sorts every input. Private to
// core/bugs.
#pragma once

#include <cstddef>
#include <cstdint>

namespace motionlab {

// Sorts a short list of keys, allocating nothing: up to 8 through a sorting network of 19
// compare-exchanges without a branch (the list has room for 8, and what is past count is set to
// the largest key), more (rare) by insertion.
inline void sortKeys(std::uint64_t* list, std::size_t count) {
    if (count <= 8) {
        for (std::size_t i = 0; i < 8; ++i)
            if (i >= count) list[i] = ~std::uint64_t{0};
        const auto exchange = [list](int a, int b) {
            const std::uint64_t x = list[a], y = list[b];
            list[a] = x < y ? x : y;
            list[b] = x < y ? y : x;
        };
        // Batcher's odd-even merge sort of 8 (Knuth, TAOCP 5.3.4).
        exchange(0, 1), exchange(2, 3), exchange(4, 5), exchange(6, 7);
        exchange(0, 2), exchange(1, 3), exchange(4, 6), exchange(5, 7);
        exchange(1, 2), exchange(5, 6);
        exchange(0, 4), exchange(1, 5), exchange(2, 6), exchange(3, 7);
        exchange(2, 4), exchange(3, 5);
        exchange(1, 2), exchange(3, 4), exchange(5, 6);
        return;
    }
    for (std::size_t i = 1; i < count; ++i) {
        const std::uint64_t key = list[i];
        std::size_t j = i;
        for (; j > 0 && list[j - 1] > key; --j)
            list[j] = list[j - 1];
        list[j] = key;
    }
}

}  // namespace motionlab
