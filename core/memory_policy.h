#pragma once
/// Process-wide allocator tuning for rendering sequences.

namespace morphox {

/// Keeps large freed blocks (a 1080p float frame is 33 MB) in the heap for reuse. glibc
/// otherwise maps and unmaps every block above its 32 MB threshold, so each frame paid for
/// ~8,000 fresh page faults — measured at a third of a 1080p forward frame's time.
/// Call once at program start, before threads are started.
void keep_large_allocations_for_reuse();

}  // namespace morphox

#include <cstddef>
#include <vector>

namespace morphox {

/// Asks the kernel to back the whole 2 MB pages inside [data, data + bytes) with transparent
/// huge pages (Linux madvise(MADV_HUGEPAGE); a no-op elsewhere or below 4 MB). Only pages not
/// yet touched benefit: call it on freshly reserved, untouched memory. One fault then maps
/// 2 MB instead of 4 KB; on the benchmark VM a 4 KB fault costs ~10 µs, so a 50 MB table paid
/// ~0.15 s in faults alone.
void advise_huge_pages(void* data, std::size_t bytes);

/// A vector of `count` copies of `value` whose storage was advised (advise_huge_pages) before
/// it was first written.
template <typename T>
std::vector<T> huge_page_vector(std::size_t count, const T& value = T()) {
  std::vector<T> v;
  v.reserve(count);
  advise_huge_pages(v.data(), count * sizeof(T));
  v.resize(count, value);
  return v;
}

}  // namespace morphox
