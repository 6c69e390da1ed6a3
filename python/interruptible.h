#pragma once
// Long library calls (prepare, render, render_sequence) without the GIL, stoppable by Ctrl-C.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace morphox::python {

namespace py = pybind11;

/// Events a worker reports (a phase started, a frame finished) for the calling thread to hand
/// to a Python callback: the worker never takes the GIL.
template <typename Event>
class EventQueue {
 public:
  void push(Event event) {
    std::lock_guard lock(mutex_);
    events_.push_back(std::move(event));
  }
  std::deque<Event> take() {
    std::lock_guard lock(mutex_);
    return std::exchange(events_, {});
  }

 private:
  std::mutex mutex_;
  std::deque<Event> events_;
};

/// Runs `work()` on a thread of its own while the calling thread, which holds the GIL, waits
/// without it and every `kPoll` takes it back briefly to run `poll()` (handing reported events
/// to Python) and PyErr_CheckSignals(). A Python exception there — KeyboardInterrupt from
/// SIGINT, or one raised by a callback — sets `cancel`, which `work` checks; once `work` has
/// returned, the exception is raised. Otherwise `work`'s result is returned or its exception
/// rethrown. (Signals are only seen on the main thread, as in Python itself.)
template <typename Work>
auto run_interruptible(Work&& work, std::atomic<bool>& cancel, const std::function<void()>& poll)
    -> decltype(work()) {
  using Result = decltype(work());
  constexpr auto kPoll = std::chrono::milliseconds(50);
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::optional<Result> result;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      result.emplace(work());
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    done = true;
    finished.notify_all();
  });
  std::exception_ptr interrupted;  // the Python exception that stopped it, as a C++ one
  for (bool stopped = false; !stopped;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      stopped = finished.wait_for(lock, kPoll, [&] { return done; });
    }
    if (interrupted) continue;
    try {
      if (poll) poll();
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (...) {
      interrupted = std::current_exception();
      cancel = true;
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (interrupted) std::rethrow_exception(interrupted);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace morphox::python
