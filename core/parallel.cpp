#include "core/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <new>
#include <optional>

#include "core/cancel.h"

namespace morphox {

struct ThreadLimit::Impl {
  std::optional<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0) {
    impl_->control.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  }
}

ThreadLimit::~ThreadLimit() = default;

struct WorkerThreadsJoin::Impl {
  tbb::task_scheduler_handle handle{tbb::attach{}};
};

WorkerThreadsJoin::WorkerThreadsJoin() : impl_(std::make_unique<Impl>()) {}

WorkerThreadsJoin::~WorkerThreadsJoin() {
  // Returns false (no throw) if a worker cannot be joined, e.g. while another thread still runs
  // parallel work; the process then exits as it would without the join.
  tbb::finalize(impl_->handle, std::nothrow);
}

struct TaskArena::Impl {
  mutable tbb::task_arena arena;
};

TaskArena::TaskArena(int threads)
    : impl_(std::make_unique<Impl>(
          Impl{threads > 0 ? tbb::task_arena(threads) : tbb::task_arena()})) {}

TaskArena::~TaskArena() = default;

void TaskArena::run(const std::function<void()>& work) const {
  impl_->arena.execute(work);
}

void parallel_for(std::size_t begin, std::size_t end, const std::function<void(std::size_t)>& body,
                  const std::atomic<bool>* cancel) {
  if (begin >= end) return;
  // TBB cancels the loop's other tasks on the first exception and rethrows it here.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        throw_if_cancelled(cancel);
                        body(i);
                      }
                    });
}

void parallel_for_blocks(std::size_t begin, std::size_t end, std::size_t grain,
                         const std::function<void(std::size_t, std::size_t)>& body,
                         const std::atomic<bool>* cancel) {
  if (begin >= end) return;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain == 0 ? 1 : grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      throw_if_cancelled(cancel);
                      body(r.begin(), r.end());
                    });
}

int worker_threads() {
  return current_concurrency();
}

int current_concurrency() {
  // The process-wide limit (ThreadLimit) and the arena the caller runs in (TaskArena).
  const int global =
      int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return std::min(global, tbb::this_task_arena::max_concurrency());
}

}  // namespace morphox
