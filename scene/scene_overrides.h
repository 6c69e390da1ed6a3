#pragma once
/// Internal to scene/: `--set KEY=VALUE` overrides, applied to the YAML tree before it is
/// decoded, so an overridden value goes through exactly the checks a value in the file does
/// (load_scene_file in scene_io.h describes the syntax).
///
/// Each override's nodes are parsed from text placed on lines past the end of the file (the
/// value text preceded by that many newlines), so their marks, and every diagnostic located by
/// them, fall in a line range that belongs to that override alone; such diagnostics are then
/// renamed to `--set KEY=VALUE`. yaml-cpp offers no way to set a node's mark directly.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "morphox/diagnostic.h"

namespace YAML {
class Node;
}

namespace morphox {

/// One step of an override's KEY.
struct OverrideStep {
  std::string key;                   ///< map key (also the digits of a `.N` step)
  std::optional<std::size_t> index;  ///< set for `[N]` (and, when applied, for `.N` on a list)
  bool bracketed = false;            ///< written `[N]`
};

/// "timeline.keys[1].pose" → timeline, keys, [1], pose. Returns an error message or "".
std::string split_override_path(const std::string& path, std::vector<OverrideStep>& steps);

/// The lines one applied override's text was parsed on.
struct OverrideLines {
  int first = 0;
  int last = 0;
  std::string label;  ///< "--set KEY=VALUE"
};

/// Lines in `text` (a last line without a newline counts).
int line_count(const std::string& text);

/// Applies `overrides` to `root` in order, parsing their text on lines from `first_line` on
/// (past the end of the file). A malformed override is reported in `errors`, named by it and
/// without a position, and skipped. Returns the lines of the applied ones.
std::vector<OverrideLines> apply_overrides(YAML::Node& root,
                                           const std::vector<std::string>& overrides,
                                           int first_line, std::vector<Diagnostic>& errors);

/// Renames diagnostics located on an override's lines to that override (no position).
void attribute_to_overrides(std::vector<Diagnostic>& diagnostics,
                            const std::vector<OverrideLines>& lines);

}  // namespace morphox
