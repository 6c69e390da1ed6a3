#include "renderer/render/memory_policy.h"

#include <malloc.h>

namespace morphox {

void keep_large_allocations_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace morphox
