#pragma once
/// Scene errors with their place in the file, printed compiler-style.

#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/export.h"

namespace morphox {

/// A 1-based position in a scene file; line 0 means "no position known".
struct SourceLocation {
  int line = 0;
  int column = 0;
};

/// One problem found in a scene.
struct Diagnostic {
  std::string file;  ///< scene path as the user gave it ("-" for standard input)
  SourceLocation location;
  std::string message;  ///< starts with the field path when there is one: "timeline.fps: …"
  /// The field the problem is about, as a path into the scene ("timeline.keys[1].frame",
  /// "--set" overrides by their key); empty when it concerns no one field.
  std::string field = {};
};

/// `path:line:col: error: message` (or `path: error: message` without a position).
MORPHOX_API std::string format_diagnostic(const Diagnostic& diagnostic);

/// A scene that cannot be used as it is: thrown by load_scene (every problem of the file at
/// once) and by prepare (problems found only then, such as an unreadable image or a render
/// over the memory limit). what() is the first diagnostic, formatted.
class MORPHOX_API SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<Diagnostic> diagnostics);
  /// Every problem, in file order; never empty.
  const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace morphox
