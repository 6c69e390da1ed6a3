#pragma once
/// Scene errors with their place in the file, printed compiler-style.

#include <string>
#include <vector>

namespace morphox {

/// A 1-based position in a scene file; line 0 means "no position known".
struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  std::string file;  ///< scene path as the user gave it ("-" for standard input)
  SourceLocation location;
  std::string message;
};

/// `path:line:col: error: message` (or `path: error: message` without a position).
std::string format_diagnostic(const Diagnostic& diagnostic);

/// Thrown by library code that finds a problem in a scene only while preparing it
/// (e.g. an unreadable image); the tool prints every diagnostic and exits with 2.
struct SceneError {
  std::vector<Diagnostic> diagnostics;
};

}  // namespace morphox
