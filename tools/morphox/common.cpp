#include "tools/morphox/common.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/atomic_file.h"
#include "renderer/image/image_io.h"
#include "renderer/trace/traced_scene.h"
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
  // `cage: {trace: …}`: every command sees the traced cage (one image read).
  if (std::vector<Diagnostic> errors = resolve_traced_cage(result.scene); !errors.empty()) {
    print_diagnostics(errors);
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

std::string cage_points_text(const std::vector<Vec2>& cage) {
  std::string text = "[";
  char number[64];
  for (std::size_t i = 0; i < cage.size(); ++i) {
    std::snprintf(number, sizeof number, "%s[%.17g, %.17g]", i ? ", " : "", cage[i].x, cage[i].y);
    text += number;
  }
  return text + "]";
}

bool trace_image_or_report(const std::string& image, const TraceOptions& options, Image& source,
                           TracedCage& cage) {
  try {
    source = read_source_image(image);
    cage = trace_cage(source, options);
    return true;
  } catch (const ImageIoError& e) {
    print_error(e.what());
  } catch (const TraceError& e) {
    print_error(image + ": " + e.what());
  }
  return false;
}

bool write_text_or_report(const std::string& path, const std::string& text) {
  const std::string temp = temp_path_beside(path);
  std::ofstream(temp, std::ios::binary) << text;
  if (const std::string problem = rename_into_place(temp, path); !problem.empty()) {
    print_error("cannot write '" + path + "': " + problem);
    return false;
  }
  return true;
}

void print_error(const std::string& message) {
  std::cerr << "morphox: error: " << message << "\n";
}

}  // namespace morphox::cli
