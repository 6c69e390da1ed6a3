#pragma once
/// Loading and validating scene files. scene/ is the only folder that includes yaml-cpp: the
/// loader reads the YAML tree (yaml_reader.h, read_sections.h), applies `--set` overrides to it
/// (scene_overrides.h) and fills defaults from scene_defaults.h.

#include <string>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/scene.h"

namespace morphox {

struct SceneValue;  // morphox/scene_value.h (not included: its load.h overloads these names)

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

/// Loads `path` like load_scene_file(path), with `overrides` applied to the YAML tree before it
/// is decoded. Each override is `KEY=VALUE`: KEY a dotted path into the scene
/// (`coordinates.method`, `output.path`, `timeline.keys[1].frame`, `cage[0]`; a sequence index
/// may also be written `keys.1`), VALUE YAML text (`green`, `[512, 512]`, `{spacing: 4}`).
/// Missing maps along KEY are created; sequence items must exist. Overridden values are checked
/// exactly like the file's (an unknown key is still an error), and every problem with one is
/// reported as `--set KEY=VALUE: error: message`. Overrides apply in order; a later one wins.
SceneLoadResult load_scene_file(const std::string& path, const std::vector<std::string>& overrides);

/// load_scene_string with overrides (see the load_scene_file overload above).
SceneLoadResult load_scene_string(const std::string& text,
                                  const std::vector<std::string>& overrides,
                                  const std::string& file, const std::string& base_dir);

/// Loads the scene document `value` (morphox/scene_value.h) as load_scene_string loads the
/// same document's text, with `overrides`: diagnostics about the document are named `file`
/// without a position (their field says where), and the scene's recorded locations are all
/// line 0.
SceneLoadResult load_scene_document(const SceneValue& value,
                                    const std::vector<std::string>& overrides,
                                    const std::string& file, const std::string& base_dir);

// location_of (the recorded place of a field) is declared in morphox/load.h.

/// Cross-field checks on a scene: cage simplicity, vertex counts of poses, strictly increasing
/// key frames, vertex / edge / group references. load_scene_* run it; scenes built in code can
/// call it directly. Diagnostics are located through `location_of`.
std::vector<Diagnostic> validate_scene(const Scene& scene);

}  // namespace morphox
