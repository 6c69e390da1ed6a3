#pragma once
/// The one place morphox schedules parallel work (oneTBB underneath). Everything run through
/// it must give results independent of the thread count and of the order tasks run in.

#include <cstddef>
#include <functional>
#include <memory>

namespace morphox {

/// Limits parallelism for its lifetime: 0 = all cores, 1 = serial (for debugging).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Joins the worker threads when it goes out of scope: main holds one while a command runs, so
/// that by the time the process exits no worker is still winding down while exit handlers run
/// (such as LeakSanitizer's leak check, which stops every thread of the process to scan it).
class WorkerThreadsJoin {
 public:
  WorkerThreadsJoin();
  ~WorkerThreadsJoin();
  WorkerThreadsJoin(const WorkerThreadsJoin&) = delete;
  WorkerThreadsJoin& operator=(const WorkerThreadsJoin&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Calls body(i) for every i in [begin, end), possibly concurrently, one task per index.
void parallel_for(std::size_t begin, std::size_t end, const std::function<void(std::size_t)>& body);

/// Like parallel_for, with indices handed out in contiguous blocks of about `grain`.
void parallel_for_blocks(std::size_t begin, std::size_t end, std::size_t grain,
                         const std::function<void(std::size_t, std::size_t)>& body);

/// The number of threads work will use under the current limit.
int current_concurrency();

}  // namespace morphox
