#include "tools/morphox/signals.h"

#include <semaphore.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "morphox/files.h"

namespace morphox::cli {
namespace {

// Signal handlers can only reach process-wide state: the flag, the signal, and the semaphore
// that wakes the watchdog (sem_post is async-signal-safe).
std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};
sem_t g_wake;

// The step being run, for the watchdog's message: plain characters, which stay readable while
// the program's static objects are destroyed at exit.
std::mutex g_step_mutex;
char g_step[128] = "starting";

extern "C" void on_signal(int signal) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal);  // the first signal decides the exit code
  g_cancel.store(true);
  sem_post(&g_wake);
}

[[noreturn]] void watchdog() {
  while (sem_wait(&g_wake) != 0) {
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(kWatchdogSeconds));
  // Still running: a call that polls nothing has kept the program past its second.
  const std::size_t removed = abandon_temp_files();
  char step[sizeof g_step];
  {
    const std::lock_guard lock(g_step_mutex);
    std::memcpy(step, g_step, sizeof step);
  }
  const int signal = g_signal.load();
  char message[512];
  const int length = std::snprintf(
      message, sizeof message,
      "morphox: %s: still in '%s' %.1f s after the signal; stopped (%zu temp file(s) removed)\n",
      signal == SIGINT ? "interrupted" : "terminated", step, kWatchdogSeconds, removed);
  if (length > 0) {
    [[maybe_unused]] const ssize_t written =
        ::write(STDERR_FILENO, message, std::min<std::size_t>(std::size_t(length), sizeof message));
  }
  ::_exit(128 + signal);
}

}  // namespace

const std::atomic<bool>& install_cancel_handlers() {
  static const bool installed = [] {
    sem_init(&g_wake, 0, 0);
    std::thread(watchdog).detach();
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  return g_cancel;
}

int exit_code_for_signal() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

void set_current_step(std::string_view step) {
  const std::lock_guard lock(g_step_mutex);
  const std::size_t length = std::min(step.size(), sizeof g_step - 1);
  std::memcpy(g_step, step.data(), length);
  g_step[length] = '\0';
}

}  // namespace morphox::cli
