// morphox: renders animations of an image deformed by a keyframed polygon cage.

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "morphox/morphox.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/signals.h"

int main(int argc, char** argv) {
  morphox::keep_large_allocations_for_reuse();
  CLI::App app{"morphox: animate an image with a keyframed polygon cage", "morphox"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("morphox ") + morphox::version());
  std::vector<std::pair<CLI::App*, morphox::cli::Command>> commands;
  using namespace morphox::cli;
  for (auto add : {add_render_command, add_check_command, add_coords_command, add_poses_command,
                   add_fields_command, add_verify_command, add_cage_command, add_init_command,
                   add_preview_command}) {
    const std::size_t before = app.get_subcommands({}).size();
    Command run = add(app);
    commands.emplace_back(app.get_subcommands({}).at(before), std::move(run));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes are 100+; morphox promises 2 for every usage error.
    app.exit(e);
    return kExitUsage;
  }
  for (auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    // Every command stops on SIGINT / SIGTERM with 130 / 143: the library polls the flag, and
    // the watchdog ends what does not within a second, its temp files removed (signals.h).
    install_cancel_handlers();
    const morphox::WorkerThreadsJoin join_workers_before_exit;  // after the command, not --help
    int code = kExitFailure;
    try {
      code = run();
    } catch (const morphox::Cancelled&) {
      // Thrown where a command did not expect it (a traced cage's load): the signal's code.
    }
    // A command interrupted by a signal exits with its code, whatever it found to report.
    if (const int signalled = exit_code_for_signal(); signalled != 0) return signalled;
    return code;
  }
  return kExitUsage;
}
