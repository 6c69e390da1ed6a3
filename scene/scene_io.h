#pragma once
/// Loading and validating scene files. The only place that includes yaml-cpp.

#include <string>
#include <vector>

#include "scene/diagnostic.h"
#include "scene/scene.h"

namespace morphox {

struct SceneLoadResult {
  Scene scene;
  std::vector<Diagnostic> errors;  ///< every problem found, in file order
  bool ok() const { return errors.empty(); }
};

/// Loads `path` ("-" reads standard input; relative paths then resolve against the working
/// directory). Never throws for bad input: every problem is returned in `errors`.
SceneLoadResult load_scene_file(const std::string& path);

/// Loads a scene from text. `file` names it in diagnostics; relative paths in it resolve
/// against `base_dir`.
SceneLoadResult load_scene_string(const std::string& text, const std::string& file = "<string>",
                                  const std::string& base_dir = ".");

}  // namespace morphox
