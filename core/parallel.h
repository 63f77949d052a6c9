// Loops shared between threads by OpenMP, or plain loops on one thread: OpenMP's machinery
// costs microseconds per loop even when it runs the loop on one thread, which small worlds
// would feel. Private to core/.
#pragma once

#include <cstddef>

namespace motionlab {

// Calls body(i) for every i in [0, count), on up to threads threads (static schedule). Each i
// must touch its own data only: the result does not depend on the number of threads.
template <class Body>
void parallelFor(std::size_t count, int threads, Body&& body) {
    if (threads <= 1 || count <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            body(i);
        return;
    }
    const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        body(static_cast<std::size_t>(i));
}

// [begin, end) of chunk c of count items split into chunks contiguous ranges.
inline std::size_t chunkBegin(std::size_t count, std::size_t chunks, std::size_t c) {
    return count * c / chunks;
}

}  // namespace motionlab
