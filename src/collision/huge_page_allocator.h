#pragma once
// Internal: a std::allocator replacement for the large build-once arrays of the fast path. On
// this platform (Linux, transparent huge pages in "madvise" mode) first-touch page faults of
// 4 kB pages dominate the build of a tens-of-MB grid; asking for 2 MB pages cuts their number
// by 512. Small requests, and other platforms, fall back to plain malloc.

#include <cstddef>
#include <cstdlib>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace ompl_kino_ro::collision::detail {

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    void* p = nullptr;
    if (bytes >= 2 * kHuge) {
      const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
      if (posix_memalign(&p, kHuge, rounded) != 0) throw std::bad_alloc();
#ifdef __linux__
      madvise(p, rounded, MADV_HUGEPAGE);  // a hint: ignored where unsupported
#endif
    } else {
      p = std::malloc(bytes > 0 ? bytes : 1);
      if (!p) throw std::bad_alloc();
    }
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

}  // namespace ompl_kino_ro::collision::detail
