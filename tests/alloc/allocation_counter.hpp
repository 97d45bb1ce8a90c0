// Counts the heap allocations of the whole process, so that a test or a benchmark can show
// that a steady-state cycle allocates nothing. Two sources are counted: the global operator
// new (replaced, every form, by linking allocation_counter.cpp into the executable) and
// OpenCV's matrix buffers, which OpenCV takes from fastMalloc and never from operator new.
#pragma once

#include <cstdint>

namespace agarre::alloc {

struct AllocationCount {
  std::uint64_t operator_new = 0;  // calls of any global operator new, on any thread
  std::uint64_t mat_buffers = 0;   // cv::Mat buffers allocated through the default MatAllocator
  std::uint64_t total() const { return operator_new + mat_buffers; }
  AllocationCount operator-(const AllocationCount& earlier) const {
    return {operator_new - earlier.operator_new, mat_buffers - earlier.mat_buffers};
  }
};

// Makes OpenCV allocate through a counting wrapper of its standard allocator. Call once,
// before the matrices to be watched are created; later calls do nothing.
void count_mat_allocations();

// Allocations counted since the process started (Mat buffers: since count_mat_allocations()).
AllocationCount allocations_so_far();

}  // namespace agarre::alloc
