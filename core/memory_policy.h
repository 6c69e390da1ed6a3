#pragma once
/// Process-wide allocator tuning and page advice for the large buffers of a render.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cancel.h"
#include "morphox/threads.h"

namespace morphox {

// keep_large_allocations_for_reuse is declared in morphox/threads.h.

/// The whole 2 MB pages inside [data, data + bytes), as addresses [begin, end); begin == end
/// when the range is below 4 MB or holds no whole page (advice would not pay there).
struct HugePageRange {
  std::uintptr_t begin = 0;
  std::uintptr_t end = 0;
};
HugePageRange huge_page_range(const void* data, std::size_t bytes);

/// Asks the kernel to back huge_page_range(data, bytes) with transparent huge pages (Linux
/// madvise(MADV_HUGEPAGE); a no-op elsewhere). Only pages not yet touched benefit: call it on
/// freshly reserved, untouched memory, so that one fault maps 2 MB instead of 4 KB.
void advise_huge_pages(void* data, std::size_t bytes);

/// A vector of `count` copies of `value` whose storage was advised (advise_huge_pages) before
/// it was first written; with `cancel`, filled a piece at a time polling it (fill_polled).
template <typename T>
std::vector<T> huge_page_vector(std::size_t count, const T& value = T(),
                                const std::atomic<bool>* cancel = nullptr) {
  std::vector<T> v;
  v.reserve(count);
  advise_huge_pages(v.data(), count * sizeof(T));
  if (cancel) {
    fill_polled(v, count, value, cancel);
  } else {
    v.resize(count, value);
  }
  return v;
}

}  // namespace morphox
