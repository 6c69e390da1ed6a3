#pragma once
// SIGINT/SIGTERM turn into a cancellation flag that the renderer polls.

#include <atomic>

namespace morphox::cli {

/// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_cancel_handlers();

/// 130 after SIGINT, 143 after SIGTERM, 0 if no signal arrived.
int exit_code_for_signal();

}  // namespace morphox::cli
