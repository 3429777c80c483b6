#pragma once
// An allocator for image-sized buffers. On the VMs this runs on, faulting in a fresh 4 KiB page
// costs about 10 µs (16 MiB: ~40 ms, more than the conversion it serves); the same buffer in
// transparent huge pages faults 512× less often. Buffers of 1 MiB and more are therefore
// 2 MiB-aligned and marked MADV_HUGEPAGE; smaller ones come from malloc as usual.
// (Measured: tests/bench/resample_bench.cpp, BM_TouchFreshBuffer.)
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace probebake {

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t(2) << 20;
  static constexpr size_t kThreshold = size_t(256) << 10;

  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= kThreshold) {
      const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      p = std::aligned_alloc(kHugePage, rounded);
      if (p) madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves normal pages
    } else {
      p = std::malloc(bytes ? bytes : 1);
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }

  template <class U>
  bool operator==(const LargeBufferAllocator<U>&) const { return true; }
};

}  // namespace probebake
