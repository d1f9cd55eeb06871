#include "grabcut3d/algorithm/large_page_allocator.h"

#include <cstdint>

#include <sys/mman.h>

namespace grabcut3d::detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t mappedBytes(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* mapLargeArray(std::size_t bytes) {
  const std::size_t size = mappedBytes(bytes);
  if (size < bytes || size + kHugePage < size) throw std::bad_alloc();
  // Map one huge page more than needed and cut the mapping down to an aligned span: a huge
  // page can only back a 2 MiB-aligned range.
  void* raw = ::mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(std::uintptr_t(kHugePage) - 1);
  if (aligned > begin) ::munmap(raw, aligned - begin);
  const std::uintptr_t end = begin + size + kHugePage;
  if (end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
  void* data = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  ::madvise(data, size, MADV_HUGEPAGE);  // a refusal leaves ordinary pages: nothing to handle
#endif
  return data;
}

void unmapLargeArray(void* data, std::size_t bytes) {
  if (data) ::munmap(data, mappedBytes(bytes));
}

}  // namespace grabcut3d::detail
