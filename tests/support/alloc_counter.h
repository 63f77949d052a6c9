// Counts heap allocations made by the current thread, for tests that promise "allocates nothing".
// The counting operator new is defined in alloc_counter.cpp, linked into the test binary only.
#pragma once

#include <cstddef>

namespace motionlab::test {

// Allocations made by this thread since it started.
std::size_t allocationCount();

// Counts the allocations made during its lifetime.
class AllocationScope {
  public:
    AllocationScope() : start_(allocationCount()) {}
    std::size_t count() const { return allocationCount() - start_; }

  private:
    std::size_t start_;
};

}  // namespace motionlab::test
