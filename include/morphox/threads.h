#pragma once
/// The process's resources morphox uses: its worker threads (oneTBB underneath) and the heap.

#include <memory>

#include "morphox/export.h"

namespace morphox {

/// Limits the threads everything morphox runs in this process may use, for its lifetime:
/// 0 = all cores, 1 = serial. Results do not depend on it.
class MORPHOX_API ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Joins the worker threads when it goes out of scope: a program holds one while it uses morphox
/// (the morphox command, around each command), so that by the time the process exits no worker is
/// still winding down while exit handlers run (such as LeakSanitizer's leak check, which stops
/// every thread of the process to scan it).
class MORPHOX_API WorkerThreadsJoin {
 public:
  WorkerThreadsJoin();
  ~WorkerThreadsJoin();
  WorkerThreadsJoin(const WorkerThreadsJoin&) = delete;
  WorkerThreadsJoin& operator=(const WorkerThreadsJoin&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The threads morphox's parallel work may use here and now (within ThreadLimit and the
/// calling arena).
MORPHOX_API int worker_threads();

/// Keeps large freed blocks (a 1080p float frame is 33 MB) in the heap for reuse: glibc
/// otherwise maps and unmaps every block above its mmap threshold, so each frame would pay for
/// thousands of fresh page faults on its output buffers. Process-wide and for good; results
/// are the same without it. Call once at program start, before any thread is started (the
/// morphox command does).
MORPHOX_API void keep_large_allocations_for_reuse();

}  // namespace morphox
