#pragma once
/// Process-wide allocator tuning for rendering sequences.

namespace morphox {

/// Keeps large freed blocks (a 1080p float frame is 33 MB) in the heap for reuse. glibc
/// otherwise maps and unmaps every block above its 32 MB threshold, so each frame paid for
/// ~8,000 fresh page faults — measured at a third of a 1080p forward frame's time.
/// Call once at program start, before threads are started.
void keep_large_allocations_for_reuse();

}  // namespace morphox
