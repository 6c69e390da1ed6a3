#include "tools/morphox/common.h"

#include <CLI/CLI.hpp>

#include <iostream>

#include "scene/frame_spec.h"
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

CLI::Option* add_set_option(CLI::App& sub, std::vector<std::string>& overrides) {
  return sub
      .add_option("--set", overrides,
                  "Override a scene field: KEY=VALUE, KEY a dotted path (coordinates.method)")
      ->allow_extra_args(false);
}

std::optional<std::vector<int>> frames_or_report(const Scene& scene, const std::string& spec) {
  if (spec.empty()) return scene.timeline.frames;
  FrameSpecResult parsed = parse_frame_spec(spec);
  if (!parsed.ok()) {
    print_error("--frames: " + parsed.error);
    return std::nullopt;
  }
  return std::move(parsed.frames);
}

void print_error(const std::string& message) {
  std::cerr << "morphox: error: " << message << "\n";
}

}  // namespace morphox::cli
