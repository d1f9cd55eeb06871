#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace grabcut3d::detail {

/// Bytes from which an array gets pages of its own mapping on transparent huge pages.
constexpr std::size_t kLargeArrayBytes = std::size_t(512) << 10;

/// Maps `bytes` (>= kLargeArrayBytes) aligned to 2 MiB and asks for transparent huge pages
/// (madvise MADV_HUGEPAGE, which Debian's kernels honour in their default "madvise" and
/// "always" modes). Throws std::bad_alloc when the mapping fails. Where the kernel gives no huge
/// page the memory is ordinary and the array works the same.
void* mapLargeArray(std::size_t bytes);
void unmapLargeArray(void* data, std::size_t bytes);

/// std::allocator for the solver's working arrays, except that arrays of kLargeArrayBytes or
/// more live in their own huge-page mapping. Why: every 4 KiB page a process touches for the
/// first time costs a trap, and the working arrays of one segmentation are all fresh; on the
/// virtual machines measured (docs/benchmarks.md) a trap took 12-15 us, so a 362k-face scene's
/// segmentation spent most of its time in them. One 2 MiB page replaces 512 traps.
template <typename T>
struct LargePageAllocator {
  using value_type = T;

  LargePageAllocator() = default;
  template <typename U>
  LargePageAllocator(const LargePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeArrayBytes) return std::allocator<T>().allocate(n);
    return static_cast<T*>(mapLargeArray(bytes));
  }
  void deallocate(T* data, std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeArrayBytes) return std::allocator<T>().deallocate(data, n);
    unmapLargeArray(data, bytes);
  }

  template <typename U>
  bool operator==(const LargePageAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const LargePageAllocator<U>&) const {
    return false;
  }
};

template <typename T>
using LargeArray = std::vector<T, LargePageAllocator<T>>;

}  // namespace grabcut3d::detail
