#include "tools/morphox/signals.h"

#include <csignal>

namespace morphox::cli {
namespace {

// Signal handlers can only reach process-wide state; these two are the only globals.
std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};

extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  g_cancel.store(true);
}

}  // namespace

const std::atomic<bool>& install_cancel_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return g_cancel;
}

int exit_code_for_signal() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

}  // namespace morphox::cli
