#pragma once
// An allocator for image-sized buffers. On the VMs this runs on, faulting in a fresh 4 KiB page
// costs about 10 µs (16 MiB: ~40 ms, more than the conversion it serves); the same buffer in
// transparent huge pages faults 512× less often. Buffers of 256 KiB and more are therefore
// mapped directly, 2 MiB-aligned and marked MADV_HUGEPAGE; smaller ones come from malloc.
// Mapped, not aligned_alloc'd: glibc serves a 2 MiB-aligned request from a larger unaligned
// mapping, and six 1 MiB cube faces allocated that way took 1.5–12 ms to fault in where the
// direct mappings take 0.9–1.1 ms (measured in one run, fresh processes alternating).
// (Rerun: tests/bench/resample_bench.cpp, BM_FreshCubeFaces.)
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace probebake {

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t(2) << 20;
  static constexpr size_t kThreshold = size_t(256) << 10;

  static size_t Rounded(size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) {
      void* p = std::malloc(bytes ? bytes : 1);
      if (!p) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
    // Map one huge page more than needed and unmap the unaligned ends.
    const size_t rounded = Rounded(bytes);
    void* mapped = mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) throw std::bad_alloc();
    char* begin = static_cast<char*>(mapped);
    // Rounded up by pointer arithmetic on `begin` (an integer cast back to a pointer would hide
    // where the pointer came from from the optimiser).
    char* aligned = begin + (kHugePage - reinterpret_cast<uintptr_t>(begin) % kHugePage) % kHugePage;
    if (aligned > begin) munmap(begin, size_t(aligned - begin));
    munmap(aligned + rounded, size_t(begin + rounded + kHugePage - (aligned + rounded)));
    madvise(aligned, rounded, MADV_HUGEPAGE);  // advice only: failure leaves normal pages
    return reinterpret_cast<T*>(aligned);
  }
  void deallocate(T* p, size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) std::free(p);
    else munmap(p, Rounded(bytes));
  }

  template <class U>
  bool operator==(const LargeBufferAllocator<U>&) const {
    return true;
  }
};

}  // namespace probebake
