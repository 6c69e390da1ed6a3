#pragma once
/// Controlling the worker threads morphox uses (oneTBB underneath).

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

}  // namespace morphox
