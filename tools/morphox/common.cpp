#include "tools/morphox/common.h"

#include <iostream>

#include "scene/scene_io.h"

namespace morphox::cli {

void print_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::cerr << format_diagnostic(d) << "\n";
}

std::optional<Scene> load_scene_or_report(const std::string& path) {
  return load_scene_or_report(path, {});
}

std::optional<Scene> load_scene_or_report(const std::string& path,
                                          const std::vector<std::string>& overrides) {
  SceneLoadResult result = load_scene_file(path, overrides);
  if (!result.ok()) {
    print_diagnostics(result.errors);
    return std::nullopt;
  }
  return std::move(result.scene);
}

void print_error(const std::string& message) { std::cerr << "morphox: error: " << message << "\n"; }

}  // namespace morphox::cli
