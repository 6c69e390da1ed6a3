#pragma once
// Runs the YAML readers of scene/ (yaml_reader.h, read_sections.h) on text, without the rest of
// the loader: no other section, no defaults filled by read_scene, no validation.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scene/read_sections.h"
#include "scene/scene_validate.h"
#include "scene/yaml_reader.h"

namespace morphox::testing {

/// What a reader left behind: the scene it filled, its diagnostics and the paths it marked
/// unparsed.
struct SectionRead {
  Scene scene;
  std::vector<Diagnostic> errors;
  UnparsedPaths unparsed;

  /// Every diagnostic formatted ("s.yaml:4:17: error: …"), one per line.
  std::string messages() const {
    std::string out;
    for (const Diagnostic& d : errors) out += format_diagnostic(d) + "\n";
    return out;
  }
};

/// The first entry of the map `root` (the YAML text's top-level map).
inline yaml_io::Entry first_entry(const YAML::Node& root) {
  const auto it = root.begin();
  return {it->first.Scalar(), it->first, it->second};
}

/// Parses `yaml` (a map of one key, as the scene file would hold it, in file "s.yaml" of folder
/// "/shots") and calls `read(reader, entry)` with that key's entry.
template <typename Read>
SectionRead read_section(const std::string& yaml, Read read) {
  SectionRead out;
  out.scene.file = "s.yaml";
  out.scene.base_dir = "/shots";
  const YAML::Node root = YAML::Load(yaml);
  yaml_io::Reader reader(out.scene, out.errors, out.unparsed);
  read(reader, first_entry(root));
  return out;
}

}  // namespace morphox::testing
