#include "tools/morphox/common.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>

#include "morphox/errors.h"
#include "morphox/files.h"
#include "morphox/frames.h"
#include "morphox/image_file.h"
#include "morphox/load.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

// The program's start, near enough: static objects are made before main runs.
const std::chrono::steady_clock::time_point g_started = std::chrono::steady_clock::now();

}  // namespace

std::function<void(std::string_view)> step_reporter(bool verbose) {
  return [verbose](std::string_view step) {
    set_current_step(step);
    if (!verbose) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - g_started).count();
    char at[32];
    std::snprintf(at, sizeof at, "%.3f", seconds);
    std::cerr << "morphox: at " << at << " s: " << step << "\n" << std::flush;
  };
}

void print_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::cerr << format_diagnostic(d) << "\n";
}

std::optional<Scene> load_scene_or_report(const std::string& path) {
  return load_scene_or_report(path, {});
}

std::optional<Scene> load_scene_or_report(const std::string& path,
                                          const std::vector<std::string>& overrides) {
  try {
    LoadOptions options;
    options.overrides = overrides;
    options.cancel = &install_cancel_handlers();
    options.on_step = step_reporter(false);
    options.on_step("loading scene");
    return load_scene(path, options);  // `cage: {trace: …}` traced: every command sees it
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return std::nullopt;
  }
}

std::optional<Scene> load_single_image_scene_or_report(const std::string& path,
                                                       const std::vector<std::string>& overrides,
                                                       const std::string& command) {
  std::optional<Scene> scene = load_scene_or_report(path, overrides);
  if (scene && !scene->layers.empty()) {
    print_diagnostics({{scene->file, location_of(*scene, "layers"),
                        "layers: 'morphox " + command +
                            "' does not read scenes with layers yet (morphox check lists them)",
                        "layers"}});
    return std::nullopt;
  }
  return scene;
}

std::string layer_flag_problem(const Scene& scene, const std::string& name) {
  if (scene.layers.empty()) return "the scene has no layers";
  std::string names;
  for (const Layer& layer : scene.layers) {
    if (layer.name == name) return "";
    names += (names.empty() ? "" : ", ") + layer.name;
  }
  return "the scene has no layer of that name (its layers: " + names + ")";
}

CLI::Option* add_set_option(CLI::App& sub, std::vector<std::string>& overrides) {
  return sub
      .add_option("--set", overrides,
                  "Override a scene field: KEY=VALUE, KEY a dotted path (coordinates.method)")
      ->allow_extra_args(false);
}

std::optional<std::vector<int>> frames_or_report(const Scene& scene, const std::string& spec) {
  if (spec.empty()) return scene.timeline.frames;
  try {
    return parse_frames(spec);
  } catch (const std::invalid_argument& e) {
    print_error(std::string("--frames: ") + e.what());
    return std::nullopt;
  }
}

std::string exact_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string cage_points_text(const std::vector<Vec2>& cage) {
  std::string text = "[";
  for (std::size_t i = 0; i < cage.size(); ++i) {
    text += (i ? ", [" : "[") + exact_number(cage[i].x) + ", " + exact_number(cage[i].y) + "]";
  }
  return text + "]";
}

bool trace_image_or_report(const std::string& image, const TraceOptions& options, Image& source,
                           TracedCage& cage, const std::function<void(std::string_view)>& on_step) {
  try {
    if (on_step) on_step("reading image alpha");
    const AlphaPlane alpha = read_alpha(image, "", options.cancel);  // the trace reads nothing else
    source = Image::size_only(alpha.width, alpha.height);
    if (on_step) on_step("tracing");
    cage = trace_cage(alpha, options);
    return true;
  } catch (const ImageIoError& e) {
    print_error(e.what());
  } catch (const TraceError& e) {
    print_error(image + ": " + e.what());
  }
  return false;
}

bool write_text_or_report(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    if (std::cout) return true;
    print_error("cannot write the standard output");
    return false;
  }
  try {
    write_file_atomically(path, text);
    return true;
  } catch (const std::runtime_error& e) {
    print_error(e.what());
    return false;
  }
}

void print_error(const std::string& message) {
  std::cerr << "morphox: error: " << message << "\n";
}

void print_failure(const std::string& doing, const std::exception& e) {
  const bool memory = dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
  print_error(doing + ": " + (memory ? std::string("out of memory") : std::string(e.what())));
}

void report_output_problem(const Scene& scene, const OutputPattern& output,
                           const std::string& problem) {
  if (output.from_flag) {
    print_error("--output '" + output.pattern + "' " + problem);
  } else {
    print_diagnostics({Diagnostic{scene.file, location_of(scene, "output.path"),
                                  "output.path: '" + output.pattern + "' " + problem}});
  }
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

}  // namespace morphox::cli
