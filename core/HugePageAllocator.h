#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <sys/mman.h>

namespace twh {

/// Allocator for big flat arrays (a take's channel values are hundreds of MB): blocks of
/// 2 MB or more are 2 MB-aligned and advised as transparent huge pages, which turns the
/// ~50,000 page faults of first touch into ~100. Smaller blocks come from operator new.
template <class T> struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = 2u << 20;

  HugePageAllocator() = default;
  template <class U> HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    bytes = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* block = std::aligned_alloc(kHugePage, bytes);
    if (!block) throw std::bad_alloc();
    ::madvise(block, bytes, MADV_HUGEPAGE);
    return static_cast<T*>(block);
  }

  void deallocate(T* block, std::size_t n) {
    if (n * sizeof(T) < kHugePage)
      ::operator delete(block);
    else
      std::free(block);
  }

  template <class U> bool operator==(const HugePageAllocator<U>&) const { return true; }
};

} // namespace twh
