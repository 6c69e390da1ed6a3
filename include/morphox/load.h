#pragma once
/// Loading scenes (docs/scene-format.md).

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/export.h"
#include "morphox/scene.h"

namespace morphox {

/// What load_scene applies to the file before it checks it.
struct LoadOptions {
  /// `KEY=VALUE` overrides, in order (a later one wins): KEY a dotted path into the scene
  /// (`coordinates.method`, `timeline.keys[1].frame`, `cage[0]`), VALUE YAML text (`green`,
  /// `[512, 512]`, `{spacing: 4}`), checked exactly like the file's own values. A problem with
  /// one is reported at `--set KEY=VALUE` (Diagnostic::file), its field KEY.
  std::vector<std::string> overrides;
  /// When not empty, replaces `output.path` (relative to the current folder, unlike the file's
  /// own output.path, which is relative to the scene's folder), before validation: the output
  /// format's rules (depth, passes, compression) are checked against it.
  std::string output_pattern;
  /// Where a traced cage (`cage: {trace: …}`) is cached, so that loading the scene again does
  /// not trace it again (docs/tracing.md, "The traced-cage cache"): unset = the user's cache,
  /// `$XDG_CACHE_HOME/morphox` (when set and absolute) or else `$HOME/.cache/morphox`; a
  /// folder = that folder (the CLI's `render --cache DIR`, beside the coordinate cache); an
  /// empty path = no cache. A cache that cannot be read or written only costs the trace.
  std::optional<std::filesystem::path> cache_dir;
  /// Set from any thread to stop a traced cage's reading and tracing (TraceOptions::cancel):
  /// load_scene then throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// Called as a traced cage's steps start ("reading image alpha", "tracing"), for progress
  /// display.
  std::function<void(std::string_view step)> on_step;
};

/// Loads, overrides, validates and completes the scene at `path` ("-" reads standard input):
/// defaults filled, relative paths resolved against the scene's folder, and a traced cage
/// (`cage: {trace: …}`) traced from the image's alpha, or read from options.cache_dir's
/// entry for the same alpha and trace options (bit for bit the same cage). Throws SceneError
/// listing every problem (file, line, column, field, message), Cancelled (options.cancel).
MORPHOX_API Scene load_scene(const std::filesystem::path& path, const LoadOptions& options = {});

/// Same, for scene text. `origin` names the text in diagnostics; relative paths in it resolve
/// against origin's folder (the current folder when origin has none).
MORPHOX_API Scene load_scene_string(std::string_view text, std::string_view origin = "<string>",
                                    const LoadOptions& options = {});

/// Where the field `path` ("coordinates.method", "timeline.keys[1].frame") was written in the
/// scene's file (Scene::locations), or its nearest recorded parent ("a.b[2].c" → "a.b[2]" →
/// "a.b" → "a" → the document itself); line 0 when nothing is recorded (a scene built in code).
/// For diagnostics about a loaded scene's fields.
MORPHOX_API SourceLocation location_of(const Scene& scene, const std::string& path);

/// Why `name` cannot name a layer (docs/scene-format.md "Names"), "" when it can: it must be an
/// identifier `[A-Za-z_][A-Za-z0-9_]*` and not a pass's channel prefix (`rgba`, `st`,
/// `coverage`, `forward`, `motion`) nor begin with `Crypto` (Cryptomatte's channels). The text
/// follows "'NAME' " in a message.
MORPHOX_API std::string layer_name_problem(const std::string& name);

}  // namespace morphox
