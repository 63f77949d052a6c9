// Loops shared between threads by OpenMP, or plain loops on one thread: OpenMP's machinery
// costs microseconds per loop even when it runs the loop on one thread, which small worlds
// would feel. The only place in core/ that speaks OpenMP.
#pragma once

#include <omp.h>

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

// Calls body(i, thread) for every i in [0, count), on up to threads threads, handing out runs
// of grain indices to whichever thread is free: for loops whose items cost unequal amounts.
// thread (below threads) names the caller's scratch; each i must touch its own data only.
template <class Body>
void parallelForDynamic(std::size_t count, int threads, std::size_t grain, Body&& body) {
    if (threads <= 1 || count <= grain) {
        for (std::size_t i = 0; i < count; ++i)
            body(i, 0);
        return;
    }
    const auto n = static_cast<std::ptrdiff_t>(count);
    const auto chunk = static_cast<int>(grain);
#pragma omp parallel num_threads(threads)
    {
        const int thread = omp_get_thread_num();
#pragma omp for schedule(dynamic, chunk)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            body(static_cast<std::size_t>(i), thread);
    }
}

// The threads a parallel loop uses when the caller does not say: OpenMP's default (every core,
// or OMP_NUM_THREADS).
inline int defaultThreadCount() {
    return omp_get_max_threads();
}

// The threads of a parallelRegion, sharing loops between them.
class ParallelTeam {
  public:
    // Calls body(i) for every i in [0, count), the indices split between the team's threads
    // (static schedule), and returns once every thread is done (a barrier), so a later loop may
    // read what this one wrote. Every thread of the team must call it, with the same count.
    template <class Body>
    void forEach(std::size_t count, Body&& body) const {
        const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            body(static_cast<std::size_t>(i));
    }
};

// Runs body(team) on up to threads threads at once (on the caller alone when threads <= 1): for
// several loops in a row, which then wake the threads once rather than once a loop.
template <class Body>
void parallelRegion(int threads, Body&& body) {
    const ParallelTeam team;
    if (threads <= 1) {
        body(team);  // a loop of the team outside a parallel region runs on this thread
        return;
    }
#pragma omp parallel num_threads(threads)
    body(team);
}

// [begin, end) of chunk c of count items split into chunks contiguous ranges.
inline std::size_t chunkBegin(std::size_t count, std::size_t chunks, std::size_t c) {
    return count * c / chunks;
}

}  // namespace motionlab
