// The bug step's key sorting (bugs/sort_keys.h): the network of 19 compare-exchanges sorts every
// 0-1 input of up to 8 keys, which by Knuth's 0-1 principle proves it sorts every input; longer
// lists go by insertion. Both are compared with std::sort.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "bugs/sort_keys.h"

namespace motionlab {
namespace {

TEST(SortKeys, TheNetworkSortsEveryZeroOneInputOfUpToEightKeys) {
    for (std::size_t count = 0; count <= 8; ++count) {
        for (std::uint32_t bits = 0; bits < (1u << count); ++bits) {
            std::vector<std::uint64_t> list(8, 12345);  // the room past count is overwritten
            for (std::size_t i = 0; i < count; ++i)
                list[i] = (bits >> i) & 1u;
            std::vector<std::uint64_t> expected(list.begin(), list.begin() + count);
            std::sort(expected.begin(), expected.end());
            sortKeys(list.data(), count);
            ASSERT_EQ(std::vector<std::uint64_t>(list.begin(), list.begin() + count), expected)
                << "count " << count << ", bits " << bits;
        }
    }
}

TEST(SortKeys, ShortAndLongListsOfRandomKeysComeOutAsStdSortHasThem) {
    std::mt19937_64 engine(7);
    for (int trial = 0; trial < 2000; ++trial) {
        const std::size_t count = static_cast<std::size_t>(trial % 40);
        std::vector<std::uint64_t> list(std::max<std::size_t>(count, 8));
        for (std::size_t i = 0; i < count; ++i)
            list[i] = trial % 3 == 0 ? engine() % 4 : engine();  // many ties, or almost none
        std::vector<std::uint64_t> expected(list.begin(), list.begin() + count);
        std::sort(expected.begin(), expected.end());
        sortKeys(list.data(), count);
        ASSERT_EQ(std::vector<std::uint64_t>(list.begin(), list.begin() + count), expected)
            << "count " << count;
    }
}

}  // namespace
}  // namespace motionlab
