#pragma once
// Helpers shared by the subcommands: loading a scene with its diagnostics, exit codes.

#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/image.h"
#include "morphox/load.h"
#include "morphox/scene.h"
#include "morphox/trace.h"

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

/// What a command does with the library's steps (PrepareOptions::on_step, LoadOptions::on_step):
/// records each for the signal watchdog (signals.h) and, with `verbose`, prints
/// `morphox: at 1.234 s: STEP` (seconds since the program started) on standard error.
std::function<void(std::string_view)> step_reporter(bool verbose);

/// Loads and validates a scene ("-" = standard input); prints errors and returns nullopt
/// on failure. A traced cage's steps go to step_reporter(false), and its tracing stops when
/// SIGINT or SIGTERM arrives (Cancelled, which main turns into the signal's exit code).
std::optional<Scene> load_scene_or_report(const std::string& path);

/// Same, with `--set KEY=VALUE` overrides applied (LoadOptions::overrides).
std::optional<Scene> load_scene_or_report(const std::string& path,
                                          const std::vector<std::string>& overrides);

/// Same, for a command that reads a single-image scene's cage (`coords`, `fields`): a
/// scene with layers is reported at `layers` (they do not read one yet) and nullopt returned.
std::optional<Scene> load_single_image_scene_or_report(const std::string& path,
                                                       const std::vector<std::string>& overrides,
                                                       const std::string& command);

/// Why `--layer NAME` cannot pick a layer of `scene` ("" when it can): the scene has no layers,
/// or none of that name (the names it has are listed).
std::string layer_flag_problem(const Scene& scene, const std::string& name);

/// Adds the repeatable `--set KEY=VALUE` scene override option (morphox/load.h; KEY a dotted path
/// such as coordinates.method) to `sub`, collecting the assignments in `overrides`, which must
/// outlive the parse. Pass them to load_scene_or_report.
CLI::Option* add_set_option(CLI::App& sub, std::vector<std::string>& overrides);

/// The frames a command works on: `spec` (a --frames value) when given, else the scene's
/// timeline.frames. Prints the error and returns nullopt for an invalid spec.
std::optional<std::vector<int>> frames_or_report(const Scene& scene, const std::string& spec);

/// `v` as text that reads back as the same double (`%.17g`): cage files, scenes, JSON.
std::string exact_number(double v);

/// `[[x, y], [x, y], …]` with full precision: a cage as a scene writes it.
std::string cage_points_text(const std::vector<Vec2>& cage);

/// Reads `image`'s alpha and traces its cage (`morphox cage`, `morphox init`), `source` its size
/// only (Image::size_only); prints the problem and returns false for an unreadable image, bad
/// options or nothing to trace (exit 2).
/// `options.cancel` stops it (Cancelled); `on_step` is told "reading image alpha" and "tracing".
bool trace_image_or_report(const std::string& image, const TraceOptions& options, Image& source,
                           TracedCage& cage,
                           const std::function<void(std::string_view)>& on_step = {});

/// Writes `text` to `path` ("-" = standard output) as write_file_atomically does (a temp
/// name renamed onto a regular file or a link's target, a FIFO or device written in place);
/// prints the problem and returns false on failure (a directory, a socket, a block device).
bool write_text_or_report(const std::string& path, const std::string& text);

/// Prints `morphox: error: message` to stderr.
void print_error(const std::string& message);

/// Prints `morphox: error: DOING: REASON` for a failure while DOING (which names the file it
/// was about); REASON is "out of memory" for std::bad_alloc, else e.what().
void print_failure(const std::string& doing, const std::exception& e);

/// Where a render's output pattern came from, for messages that name it.
struct OutputPattern {
  std::string pattern;
  bool from_flag = false;  ///< -o/--output rather than the scene's output.path
};

/// Prints an output problem (morphox::output_problem's text): `scene.yaml:line:col: error:
/// output.path: …` for the scene's pattern, `morphox: error: --output 'PATTERN': …` for the flag's.
void report_output_problem(const Scene& scene, const OutputPattern& output,
                           const std::string& problem);

/// JSON text for a string: quotes, backslashes and control characters escaped.
std::string json_string(std::string_view s);

}  // namespace morphox::cli
