#pragma once
/// The one place morphox schedules parallel work (oneTBB underneath). Everything run through
/// it must give results independent of the thread count and of the order tasks run in.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>

#include "morphox/threads.h"

namespace morphox {

/// A pool of at most `threads` threads (0 = all cores) of its own: work run through it, and
/// every parallel loop inside that work, uses no more. run may be called from several threads
/// at once.
class TaskArena {
 public:
  explicit TaskArena(int threads);
  ~TaskArena();
  TaskArena(const TaskArena&) = delete;
  TaskArena& operator=(const TaskArena&) = delete;
  void run(const std::function<void()>& work) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Calls body(i) for every i in [begin, end), possibly concurrently, one task per index. With
/// `cancel` (core/cancel.h), an index not yet started once it is set is not run and Cancelled
/// is thrown, after the bodies already running have returned. An exception from a body stops
/// the loop the same way and is rethrown.
void parallel_for(std::size_t begin, std::size_t end, const std::function<void(std::size_t)>& body,
                  const std::atomic<bool>* cancel = nullptr);

/// Like parallel_for, with indices handed out in contiguous blocks of about `grain` (`cancel`
/// is checked before each block: a block should be milliseconds of work for a prompt stop).
void parallel_for_blocks(std::size_t begin, std::size_t end, std::size_t grain,
                         const std::function<void(std::size_t, std::size_t)>& body,
                         const std::atomic<bool>* cancel = nullptr);

/// The number of threads work will use under the current limit.
int current_concurrency();

}  // namespace morphox
