#pragma once
// The morphox subcommands. Each fills its options from CLI11 and returns an exit code:
// 0 success, 1 render or I/O failure, 2 usage or scene error, 130/143 after SIGINT/SIGTERM.

#include <CLI/CLI.hpp>

#include <functional>

namespace morphox::cli {

using Command = std::function<int()>;

Command add_render_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_coords_command(CLI::App& app);
Command add_fields_command(CLI::App& app);
Command add_poses_command(CLI::App& app);
Command add_verify_command(CLI::App& app);
Command add_cage_command(CLI::App& app);
Command add_init_command(CLI::App& app);
Command add_preview_command(CLI::App& app);

}  // namespace morphox::cli
