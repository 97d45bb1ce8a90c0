#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>
#include <opencv2/core.hpp>

namespace agarre::alloc {
namespace {

std::atomic<std::uint64_t> operator_new_calls{0};
std::atomic<std::uint64_t> mat_buffer_allocations{0};

// Wraps OpenCV's standard allocator: every buffer is still made and freed by it (the
// UMatData it returns names the standard allocator, so deallocation bypasses this class).
class CountingMatAllocator final : public cv::MatAllocator {
 public:
  explicit CountingMatAllocator(cv::MatAllocator* inner) : inner_(inner) {}
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data, size_t* step, cv::AccessFlag flags,
                         cv::UMatUsageFlags usage) const override {
    mat_buffer_allocations.fetch_add(1, std::memory_order_relaxed);
    return inner_->allocate(dims, sizes, type, data, step, flags, usage);
  }
  bool allocate(cv::UMatData* data, cv::AccessFlag flags, cv::UMatUsageFlags usage) const override {
    return inner_->allocate(data, flags, usage);
  }
  void deallocate(cv::UMatData* data) const override { inner_->deallocate(data); }

 private:
  cv::MatAllocator* inner_;
};

void* counted_malloc(std::size_t size) {
  operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}

void* counted_aligned(std::size_t size, std::align_val_t align) {
  operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(align);
  return std::aligned_alloc(a, (size + a - 1) / a * a);  // size must be a multiple of the alignment
}

}  // namespace

void count_mat_allocations() {
  // Never destroyed: matrices freed at exit may still name it.
  static CountingMatAllocator* const counting = [] {
    auto* a = new CountingMatAllocator(cv::Mat::getStdAllocator());
    cv::Mat::setDefaultAllocator(a);
    return a;
  }();
  (void)counting;
}

AllocationCount allocations_so_far() {
  return {operator_new_calls.load(std::memory_order_relaxed), mat_buffer_allocations.load(std::memory_order_relaxed)};
}

}  // namespace agarre::alloc

// ---- replaced global allocation functions (they apply to every library in the process) ----

void* operator new(std::size_t size) {
  if (void* p = agarre::alloc::counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = agarre::alloc::counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return agarre::alloc::counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return agarre::alloc::counted_malloc(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (void* p = agarre::alloc::counted_aligned(size, align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) {
  if (void* p = agarre::alloc::counted_aligned(size, align)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return agarre::alloc::counted_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return agarre::alloc::counted_aligned(size, align);
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
