#pragma once
// SIGINT/SIGTERM turn into a cancellation flag that the library polls (PrepareOptions::cancel
// and the others), and start a watchdog: the library stops within milliseconds everywhere but
// in two calls it cannot interrupt (CGAL's insertion of a mesh's seeds, Eigen's numeric
// factorization); if the program is still running a second after the signal, the watchdog
// removes the temp files the library is writing (abandon_temp_files) and ends it with
// _exit(128 + signal), saying so on standard error.

#include <atomic>
#include <string_view>

namespace morphox::cli {

/// Installs the handlers and the watchdog (once) and returns the flag they set.
const std::atomic<bool>& install_cancel_handlers();

/// 130 after SIGINT, 143 after SIGTERM, 0 if no signal arrived.
int exit_code_for_signal();

/// Records the step the program is in ("mesh: triangulation"): the watchdog's message names it.
void set_current_step(std::string_view step);

/// How long after the signal the watchdog ends the program.
inline constexpr double kWatchdogSeconds = 1.0;

}  // namespace morphox::cli
