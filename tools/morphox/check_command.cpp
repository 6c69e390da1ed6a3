// `morphox check SCENE`: loads and validates a scene and prints a summary (check_scene).

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "morphox/check.h"
#include "morphox/frames.h"
#include "morphox/spelling.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

// The compression frames of the output path are written with ("zip", "1:paeth:rle"), or null
// for a format without the setting.
std::string compression_json(const CheckReport& report) {
  return report.compression ? "\"" + spelling(*report.compression) + "\"" : "null";
}

template <typename T, typename F>
std::string json_list(const std::vector<T>& items, F&& format) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + format(items[i]);
  return out + "]";
}

// The resolved scene for scripts: one JSON object on stdout (docs/farm.md lists the fields).
// The memory figures are the estimate prepare checks before building anything: the mesh and
// table are not built here.
std::string memory_json(const MemoryForecast& m) {
  std::ostringstream out;
  out << "  \"memory\": {\"estimated\": true, \"mesh_vertices\": " << m.mesh_vertices
      << ", \"mesh_triangles\": " << m.mesh_triangles << ", \"table_bytes\": " << m.table_bytes
      << ", \"table_form\": \"" << (m.pose_basis_table ? "pose-basis" : "coordinates")
      << "\", \"basis_directions\": " << m.basis_directions
      << ", \"total_bytes\": " << m.total_bytes() << ", \"limit_bytes\": " << m.limit_bytes << "}";
  return out.str();
}

template <typename E>
std::string spelled(E value) {
  return json_string(spelling(value));
}

void print_json(const Scene& scene, const CheckReport& report) {
  const auto& t = scene.timeline;
  const auto& c = scene.coordinates;
  const Canvas& canvas = report.canvas;
  auto integer = [](int v) { return std::to_string(v); };
  std::ostringstream out;
  out << "{\n"
      << "  \"file\": " << json_string(scene.file) << ",\n"
      << "  \"image\": {\"path\": " << json_string(scene.image)
      << ", \"width\": " << report.image_width << ", \"height\": " << report.image_height << "},\n"
      << "  \"canvas\": {\"width\": " << canvas.width << ", \"height\": " << canvas.height
      << ", \"offset\": [" << exact_number(canvas.offset.x) << ", " << exact_number(canvas.offset.y)
      << "], \"origin\": [" << exact_number(canvas.origin.x) << ", "
      << exact_number(canvas.origin.y) << "], \"background\": ["
      << exact_number(scene.canvas.background[0]) << ", "
      << exact_number(scene.canvas.background[1]) << ", "
      << exact_number(scene.canvas.background[2]) << ", "
      << exact_number(scene.canvas.background[3]) << "]},\n"
      << "  \"cage\": {\"vertices\": " << scene.cage.size() << ", \"points\": "
      << json_list(
             scene.cage,
             [](const Vec2& v) { return "[" + exact_number(v.x) + ", " + exact_number(v.y) + "]"; })
      << "},\n"
      << "  \"coordinates\": {\"method\": " << spelled(c.method)
      << ", \"mapping\": " << spelled(c.mapping) << ", \"exterior\": " << spelled(c.exterior)
      << ", \"mesh\": {\"spacing\": " << exact_number(c.mesh.spacing)
      << ", \"tolerance\": " << exact_number(c.mesh.tolerance)
      << ", \"map_tolerance\": " << exact_number(c.mesh.map_tolerance)
      << "}, \"open_edges\": " << json_list(c.green.open_edges, integer) << "},\n"
      << "  \"sampling\": {\"filter\": " << spelled(scene.sampling.filter) << "},\n"
      << "  \"timeline\": {\"fps\": [" << t.fps.numerator << ", " << t.fps.denominator
      << "], \"interpolation\": " << spelled(t.interpolation)
      << ", \"keys\": " << json_list(t.keys, [](const Key& k) { return std::to_string(k.frame); })
      << ", \"frame_count\": " << t.frames.size();
  if (!t.frames.empty()) {
    out << ", \"first_frame\": " << t.frames.front() << ", \"last_frame\": " << t.frames.back();
  }
  out << ", \"frames\": " << json_list(t.frames, integer) << "},\n"
      << "  \"output\": {\"pattern\": " << json_string(scene.output.path)
      << ", \"depth\": " << spelled(report.depth)
      << ", \"compression\": " << compression_json(report)
      << ", \"passes\": " << json_list(scene.output.passes, [](Pass p) { return spelled(p); });
  if (!scene.output.path.empty() && !t.frames.empty()) {
    out << ", \"first\": " << json_string(frame_path(scene.output.path, t.frames.front()))
        << ", \"last\": " << json_string(frame_path(scene.output.path, t.frames.back()));
  }
  out << "},\n" << memory_json(report.memory) << "\n}\n";
  std::cout << out.str();
}

// ---- scenes with layers (not rendered yet: the scene as loaded, no image sizes or memory) ----

std::string point_json(Vec2 v) {
  return "[" + exact_number(v.x) + ", " + exact_number(v.y) + "]";
}

// A constant as its value, keys as [{"frame": f, "value": v}, …].
template <typename T, typename F>
std::string keyed_json(const Keyed<T>& keyed, F&& format) {
  if (keyed.keys.empty()) return format(keyed.value);
  return json_list(keyed.keys, [&](const ValueKey<T>& k) {
    return "{\"frame\": " + std::to_string(k.frame) + ", \"value\": " + format(k.value) + "}";
  });
}

// "none", "points" or "traced".
std::string cage_kind(const Layer& layer) {
  if (layer.cage_trace) return "traced";
  return layer.cage.empty() ? "none" : "points";
}

std::string layer_json(const Layer& layer) {
  const auto& c = layer.coordinates;
  std::ostringstream out;
  out << "    {\"name\": " << json_string(layer.name) << ", \"image\": " << json_string(layer.image)
      << ", \"layer\": " << (layer.image_layer.empty() ? "null" : json_string(layer.image_layer))
      << ", \"image_colorspace\": " << json_string(layer.image_colorspace)
      << ", \"cage\": {\"kind\": \"" << cage_kind(layer)
      << "\", \"vertices\": " << layer.cage.size()
      << ", \"points\": " << json_list(layer.cage, point_json) << "}";
  if (layer.has_cage()) {
    out << ", \"coordinates\": {\"method\": " << spelled(c.method)
        << ", \"mapping\": " << spelled(c.mapping) << ", \"exterior\": " << spelled(c.exterior)
        << "}";
  } else {
    out << ", \"coordinates\": null";
  }
  out << ", \"sampling\": {\"filter\": " << spelled(layer.sampling.filter) << "}"
      << ", \"keys\": "
      << json_list(layer.keys, [](const Key& k) { return std::to_string(k.frame); })
      << ", \"offset\": " << keyed_json(layer.offset, point_json)
      << ", \"opacity\": " << keyed_json(layer.opacity, exact_number) << ", \"visible\": "
      << keyed_json(layer.visible, [](bool v) { return std::string(v ? "true" : "false"); })
      << ", \"parent\": " << (layer.parent.empty() ? "null" : json_string(layer.parent)) << "}";
  return out.str();
}

void print_layered_json(const Scene& scene, const CheckReport& report) {
  const auto& t = scene.timeline;
  const auto& canvas = scene.canvas;
  auto integer = [](int v) { return std::to_string(v); };
  std::ostringstream out;
  out << "{\n  \"file\": " << json_string(scene.file) << ",\n  \"canvas\": {";
  out << "\"width\": " << report.canvas.width << ", \"height\": " << report.canvas.height
      << ", \"origin\": [" << exact_number(report.canvas.origin.x) << ", "
      << exact_number(report.canvas.origin.y) << "]";
  if (canvas.fit) out << ", \"size\": \"fit\", \"margin\": " << exact_number(canvas.margin);
  out << ", \"background\": [" << exact_number(canvas.background[0]) << ", "
      << exact_number(canvas.background[1]) << ", " << exact_number(canvas.background[2]) << ", "
      << exact_number(canvas.background[3]) << "]},\n"
      << "  \"timeline\": {\"fps\": [" << t.fps.numerator << ", " << t.fps.denominator
      << "], \"interpolation\": " << spelled(t.interpolation)
      << ", \"frame_count\": " << t.frames.size();
  if (!t.frames.empty()) {
    out << ", \"first_frame\": " << t.frames.front() << ", \"last_frame\": " << t.frames.back();
  }
  out << ", \"frames\": " << json_list(t.frames, integer) << "},\n  \"layers\": [\n";
  for (std::size_t i = 0; i < scene.layers.size(); ++i) {
    out << layer_json(scene.layers[i]) << (i + 1 < scene.layers.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"order\": "
      << json_list(scene.order,
                   [](const OrderKey& k) {
                     return "{\"frame\": " + std::to_string(k.frame) + ", \"layers\": " +
                            json_list(k.layers,
                                      [](const std::string& n) { return json_string(n); }) +
                            "}";
                   })
      << ",\n"
      << "  \"output\": {\"pattern\": " << json_string(scene.output.path)
      << ", \"passes\": " << json_list(scene.output.passes, [](Pass p) { return spelled(p); })
      << "},\n  \"renderable\": true\n}\n";
  std::cout << out.str();
}

// "640x480", or for a fitted canvas "640x480 at [-12, 4] (fit, margin 2 px)": the window and
// the canvas point its pixel (0, 0) shows.
std::string canvas_text(const Scene& scene, const Canvas& canvas) {
  std::string text = std::to_string(canvas.width) + "x" + std::to_string(canvas.height);
  if (!scene.canvas.fit) return text;
  std::ostringstream margin;
  margin << scene.canvas.margin;
  return text + " at [" + exact_number(canvas.origin.x) + ", " + exact_number(canvas.origin.y) +
         "] (fit, margin " + margin.str() + " px)";
}

// One line per layer: name, image, cage, method, parent, offset.
void print_layered(const Scene& scene, const CheckReport& report) {
  const auto& t = scene.timeline;
  std::cout << scene.file << ": ok\n"
            << "  canvas:      " << canvas_text(scene, report.canvas) << "\n";
  std::cout << "  timeline:    " << t.frames.size() << " frame(s)";
  if (!t.frames.empty()) std::cout << " " << t.frames.front() << ".." << t.frames.back();
  std::cout << " at " << t.fps.numerator;
  if (t.fps.denominator != 1) std::cout << "/" << t.fps.denominator;
  std::cout << " fps\n  layers:      " << scene.layers.size() << " (back to front)\n";
  for (const Layer& layer : scene.layers) {
    std::cout << "    " << layer.name << ": " << layer.image;
    if (!layer.image_layer.empty()) std::cout << " (layer '" << layer.image_layer << "')";
    std::cout << ", ";
    if (!layer.has_cage()) {
      std::cout << "no cage";
    } else {
      std::cout << (layer.cage_trace ? "traced " : "") << layer.cage.size() << "-vertex cage, "
                << spelling(layer.coordinates.method) << ", " << layer.keys.size() << " key(s)";
    }
    if (!layer.parent.empty()) std::cout << ", parent " << layer.parent;
    std::cout << ", offset ";
    if (layer.offset.keys.empty()) {
      std::cout << "[" << exact_number(layer.offset.value.x) << ", "
                << exact_number(layer.offset.value.y) << "]";
    } else {
      std::cout << "keyed (" << layer.offset.keys.size() << " keys)";
    }
    std::cout << "\n";
  }
  if (!scene.order.empty()) std::cout << "  order:       " << scene.order.size() << " key(s)\n";
  if (!scene.output.path.empty()) std::cout << "  output:      " << scene.output.path << "\n";
}

int run_check(const std::string& path, const std::vector<std::string>& overrides, bool json) {
  std::optional<Scene> scene = load_scene_or_report(path, overrides);
  if (!scene) return kExitUsage;
  CheckReport report;
  try {
    report = check_scene(*scene);
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  } catch (const ImageModuleError& e) {  // a PNG/EXR size needs no module; others do
    print_error(e.what());
    return kExitFailure;
  }
  if (!scene->layers.empty()) {
    if (json) {
      print_layered_json(*scene, report);
    } else {
      print_layered(*scene, report);
    }
    return kExitOk;
  }
  if (json) {
    print_json(*scene, report);
    return kExitOk;
  }
  const auto& t = scene->timeline;
  const auto& c = scene->coordinates;
  std::cout << scene->file << ": ok\n"
            << "  image:       " << scene->image << " (" << report.image_width << "x"
            << report.image_height << ")\n"
            << "  canvas:      " << canvas_text(*scene, report.canvas) << "\n"
            << "  cage:        " << scene->cage.size() << " vertices"
            << (scene->cage_trace ? ", traced: " + cage_points_text(scene->cage) : "") << "\n"
            << "  coordinates: " << spelling(c.method) << ", " << spelling(c.mapping)
            << ", exterior " << spelling(c.exterior) << ", mesh spacing " << c.mesh.spacing
            << " px\n"
            << "  timeline:    " << t.keys.size() << " key(s), " << t.frames.size() << " frame(s)";
  if (!t.frames.empty()) std::cout << " " << t.frames.front() << ".." << t.frames.back();
  std::cout << " at " << t.fps.numerator;
  if (t.fps.denominator != 1) std::cout << "/" << t.fps.denominator;
  std::cout << " fps\n";
  if (!scene->output.path.empty()) {
    std::cout << "  output:      " << scene->output.path << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  struct CheckOptions {
    std::string scene;
    std::vector<std::string> overrides;
    bool json = false;
  };
  auto options = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scene and print a summary");
  sub->add_option("scene", options->scene, "Scene file (YAML), or - for standard input")
      ->required();
  add_set_option(*sub, options->overrides);
  sub->add_flag("--json", options->json, "Print the resolved scene as JSON (for scripts)");
  return [options] { return run_check(options->scene, options->overrides, options->json); };
}

}  // namespace morphox::cli
