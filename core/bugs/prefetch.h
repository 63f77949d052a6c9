// Asking for a cache line before a write to it: the bug step writes some records where an id or a
// grid slot puts them, as good as at random, and a write that waits for its line stalls the loop.
// Asking kPrefetchAhead items ahead hides that wait while other tenants contend for memory, and
// costs nothing otherwise (docs/benchmarks.md). A no-op on compilers without the builtin.
// Private to core/bugs.
#pragma once

#include <cstddef>

namespace motionlab {

// How many items (slots in pass A, bugs in the slot scatter) ahead a random write asks for its
// line.
inline constexpr std::size_t kPrefetchAhead = 8;

// Asks for the cache line of p, to be written soon. Never faults, whatever p is.
inline void prefetchForWrite(const void* p) {
#if defined(__GNUC__)
    __builtin_prefetch(p, 1);
#else
    (void)p;
#endif
}

}  // namespace motionlab
