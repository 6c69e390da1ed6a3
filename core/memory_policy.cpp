#include "core/memory_policy.h"

#include <malloc.h>

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace morphox {

void keep_large_allocations_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

HugePageRange huge_page_range(const void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (data == nullptr || bytes < 2 * kHuge) return {};
  const std::uintptr_t begin = (std::uintptr_t(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (std::uintptr_t(data) + bytes) & ~(kHuge - 1);
  if (end <= begin) return {};
  return {begin, end};
}

void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const HugePageRange range = huge_page_range(data, bytes);
  // Advice only: failure (no THP support, or not page-backed memory) changes nothing.
  if (range.end > range.begin) {
    madvise(reinterpret_cast<void*>(range.begin), range.end - range.begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace morphox
