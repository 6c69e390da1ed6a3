#pragma once
// Helpers shared by the subcommands: loading a scene with its diagnostics, exit codes.

#include <optional>
#include <string>
#include <vector>

#include "renderer/image/image.h"
#include "renderer/trace/trace_cage.h"
#include "scene/diagnostic.h"
#include "scene/scene.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace morphox::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// Prints every diagnostic to stderr.
void print_diagnostics(const std::vector<Diagnostic>& diagnostics);

/// Loads and validates a scene ("-" = standard input); prints errors and returns nullopt
/// on failure.
std::optional<Scene> load_scene_or_report(const std::string& path);

/// Same, with `--set KEY=VALUE` overrides applied (scene_io.h).
std::optional<Scene> load_scene_or_report(const std::string& path,
                                          const std::vector<std::string>& overrides);

/// Adds the repeatable `--set KEY=VALUE` scene override option (scene_io.h; KEY a dotted path
/// such as coordinates.method) to `sub`, collecting the assignments in `overrides`, which must
/// outlive the parse. Pass them to load_scene_or_report.
CLI::Option* add_set_option(CLI::App& sub, std::vector<std::string>& overrides);

/// The frames a command works on: `spec` (a --frames value) when given, else the scene's
/// timeline.frames. Prints the error and returns nullopt for an invalid spec.
std::optional<std::vector<int>> frames_or_report(const Scene& scene, const std::string& spec);

/// `[[x, y], [x, y], …]` with full precision: a cage as a scene writes it.
std::string cage_points_text(const std::vector<Vec2>& cage);

/// Reads `image` and traces its cage (`morphox cage`, `morphox init`); prints the problem and
/// returns false for an unreadable image, bad options or nothing to trace (exit 2).
bool trace_image_or_report(const std::string& image, const TraceOptions& options, Image& source,
                           TracedCage& cage);

/// Writes `text` to `path` under a temp name renamed into place; prints the problem and
/// returns false on failure.
bool write_text_or_report(const std::string& path, const std::string& text);

/// Prints `morphox: error: message` to stderr.
void print_error(const std::string& message);

}  // namespace morphox::cli
