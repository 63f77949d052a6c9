// The candidate gathers of the bug step's pass A: which bugs of a run of grid slots are within a
// distance of a point. Neighbours read one 32-byte SlotBody each (position, cosine and sine of the
// heading), and each candidate is written to the output and counted only when in range, without a
// branch, because which candidates are in range is as good as random. With SSE2 two candidates
// are tested at a time with the same IEEE operations as the scalar loop (which stays for other
// targets), so both give the same lists. Private to core/bugs.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace motionlab {

// A bug as its neighbours see it at the start of a step, in its grid slot: one record, half a
// cache line, so that placing it writes one line and a neighbour's test reads one.
struct alignas(32) SlotBody {
    double x, y;
    double cosHeading, sinHeading;
};

#if defined(__SSE2__)
// Bit 0 set if the bug in slot other is within the squared distance limit of (px, py), bit 1
// for the bug in slot other + 1: x - x', y - y', their squares' sum and its comparison, as the
// scalar test makes them, two at a time.
inline unsigned pairWithin(const SlotBody* bodies, std::uint32_t other, __m128d px, __m128d py,
                           __m128d limit) {
    const __m128d a = _mm_load_pd(&bodies[other].x);      // (x0, y0)
    const __m128d b = _mm_load_pd(&bodies[other + 1].x);  // (x1, y1)
    const __m128d dx = _mm_sub_pd(px, _mm_unpacklo_pd(a, b));
    const __m128d dy = _mm_sub_pd(py, _mm_unpackhi_pd(a, b));
    const __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    return static_cast<unsigned>(_mm_movemask_pd(_mm_cmplt_pd(d2, limit)));
}
#endif

// Appends to out, from out[count] on, the slots in [begin, end) whose bugs' centres are within
// radius2 (squared) of (x, y), and returns the new count; out has room for end - begin + 1 more.
// Every slot is written and the count advances only for one in range, without a branch: which
// candidates are in range is as good as random, and a branch on it would be mispredicted often.
// With SSE2, two candidates at a time (the same operations, so the same results), the second of
// an odd last pair masked off: bodies has a record past its last slot for it to read.
inline std::size_t gatherWithin(const SlotBody* bodies, std::uint32_t begin, std::uint32_t end,
                                double x, double y, double radius2, std::uint32_t* out,
                                std::size_t count) {
#if defined(__SSE2__)
    const __m128d px = _mm_set1_pd(x), py = _mm_set1_pd(y), limit = _mm_set1_pd(radius2);
    for (std::uint32_t other = begin; other < end; other += 2) {
        const unsigned valid = 2u * static_cast<unsigned>(other + 1 < end) + 1u;
        const unsigned within = pairWithin(bodies, other, px, py, limit) & valid;
        out[count] = other;
        count += within & 1u;
        out[count] = other + 1;
        count += within >> 1;
    }
#else
    for (std::uint32_t other = begin; other < end; ++other) {
        const double dx = x - bodies[other].x, dy = y - bodies[other].y;
        out[count] = other;
        count += static_cast<std::size_t>(dx * dx + dy * dy < radius2);
    }
#endif
    return count;
}

// gatherWithin into a buffer that grows (doubling) when the span might not fit.
inline std::size_t gatherInto(std::vector<std::uint32_t>& buffer, const SlotBody* bodies,
                              std::uint32_t begin, std::uint32_t end, double x, double y,
                              double radius2, std::size_t count) {
    const std::size_t room = count + (end - begin) + 1;
    if (buffer.size() < room) buffer.resize(std::max(2 * buffer.size(), room));
    return gatherWithin(bodies, begin, end, x, y, radius2, buffer.data(), count);
}

// gatherWithin for the repellers of the bug in slot me, which it leaves out: appends the key
// id << 32 | slot of each (ids[slot] is its id), so that sorting the keys sorts them by id.
inline std::size_t gatherRepellers(const SlotBody* bodies, const std::uint32_t* ids,
                                   std::uint32_t begin, std::uint32_t end, std::uint32_t me,
                                   double x, double y, double radius2, std::uint64_t* out,
                                   std::size_t count) {
    const auto key = [&](std::uint32_t slot) { return (std::uint64_t{ids[slot]} << 32) | slot; };
#if defined(__SSE2__)
    const __m128d px = _mm_set1_pd(x), py = _mm_set1_pd(y), limit = _mm_set1_pd(radius2);
    for (std::uint32_t other = begin; other < end; other += 2) {
        const bool second = other + 1 < end;
        const unsigned valid = (static_cast<unsigned>(second & (other + 1 != me)) << 1) |
                               static_cast<unsigned>(other != me);
        const unsigned within = pairWithin(bodies, other, px, py, limit) & valid;
        out[count] = key(other);
        count += within & 1u;
        out[count] = key(second ? other + 1 : other);  // never counted when not second
        count += within >> 1;
    }
#else
    for (std::uint32_t other = begin; other < end; ++other) {
        const double dx = x - bodies[other].x, dy = y - bodies[other].y;
        out[count] = key(other);
        count += static_cast<std::size_t>((dx * dx + dy * dy < radius2) & (other != me));
    }
#endif
    return count;
}

}  // namespace motionlab
