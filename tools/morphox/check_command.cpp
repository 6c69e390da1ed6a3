// `morphox check SCENE`: loads and validates a scene and prints a summary.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/output_format.h"
#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/render/memory_estimate.h"
#include "renderer/render/prepare.h"
#include "scene/enum_names.h"
#include "scene/frame_spec.h"
#include "scene/scene_defaults.h"
#include "scene/scene_io.h"
#include "scene/timeline.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

// The compression frames of the output path are written with ("zip", "1:paeth:rle"), or null
// for a format without the setting.
std::string compression_json(const OutputSettings& output) {
  const std::optional<Compression> c = compression_for_output(output.path, output.compression);
  return c ? "\"" + compression_name(*c) + "\"" : "null";
}

// JSON text for a string: quotes, backslashes and control characters escaped.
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

template <typename T, typename F>
std::string json_list(const std::vector<T>& items, F&& format) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + format(items[i]);
  return out + "]";
}

// The resolved scene for scripts: one JSON object on stdout (docs/farm.md lists the fields).
// The estimate prepare_scene checks before building anything (memory_estimate.h): the mesh
// and table are not built here, so these are the estimate's figures.
std::string memory_json(const Scene& scene, ImageSize size) {
  const RenderPlan plan = plan_render(scene, size, 0);
  const MemoryEstimate& e = plan.estimate;
  const std::optional<PoseBasis>& basis = plan.coordinates.basis;
  std::ostringstream out;
  out << "  \"memory\": {\"estimated\": true, \"mesh_vertices\": " << e.mesh_vertices
      << ", \"mesh_triangles\": " << e.mesh_triangles << ", \"table_bytes\": " << e.table
      << ", \"table_form\": \"" << (basis ? "pose-basis" : "coordinates")
      << "\", \"basis_directions\": " << (basis ? basis->dimension() : 0)
      << ", \"total_bytes\": " << e.total() << ", \"limit_bytes\": " << default_memory_limit()
      << "}";
  return out.str();
}

void print_json(const Scene& scene, ImageSize size, int cw, int ch) {
  const auto& t = scene.timeline;
  const auto& c = scene.coordinates;
  auto integer = [](int v) { return std::to_string(v); };
  std::ostringstream out;
  out << "{\n"
      << "  \"file\": " << json_string(scene.file) << ",\n"
      << "  \"image\": {\"path\": " << json_string(scene.image) << ", \"width\": " << size.width
      << ", \"height\": " << size.height << "},\n"
      << "  \"canvas\": {\"width\": " << cw << ", \"height\": " << ch << ", \"offset\": ["
      << exact_number(scene.canvas.offset.x) << ", " << exact_number(scene.canvas.offset.y)
      << "], \"background\": [" << exact_number(scene.canvas.background[0]) << ", "
      << exact_number(scene.canvas.background[1]) << ", "
      << exact_number(scene.canvas.background[2]) << ", "
      << exact_number(scene.canvas.background[3]) << "]},\n"
      << "  \"cage\": {\"vertices\": " << scene.cage.size() << ", \"points\": "
      << json_list(
             scene.cage,
             [](const Vec2& v) { return "[" + exact_number(v.x) + ", " + exact_number(v.y) + "]"; })
      << "},\n"
      << "  \"coordinates\": {\"method\": " << json_string(enum_name(c.method))
      << ", \"mapping\": " << json_string(enum_name(c.mapping))
      << ", \"exterior\": " << json_string(enum_name(c.exterior))
      << ", \"mesh\": {\"spacing\": " << exact_number(c.mesh.spacing)
      << ", \"tolerance\": " << exact_number(c.mesh.tolerance)
      << ", \"map_tolerance\": " << exact_number(c.mesh.map_tolerance)
      << "}, \"open_edges\": " << json_list(c.green.open_edges, integer) << "},\n"
      << "  \"sampling\": {\"filter\": " << json_string(enum_name(scene.sampling.filter)) << "},\n"
      << "  \"timeline\": {\"fps\": [" << t.fps.numerator << ", " << t.fps.denominator
      << "], \"interpolation\": " << json_string(enum_name(t.interpolation))
      << ", \"keys\": " << json_list(t.keys, [](const Key& k) { return std::to_string(k.frame); })
      << ", \"frame_count\": " << t.frames.size();
  if (!t.frames.empty()) {
    out << ", \"first_frame\": " << t.frames.front() << ", \"last_frame\": " << t.frames.back();
  }
  out << ", \"frames\": " << json_list(t.frames, integer) << "},\n"
      << "  \"output\": {\"pattern\": " << json_string(scene.output.path)
      << ", \"depth\": " << json_string(enum_name(scene.output.depth))
      << ", \"compression\": " << compression_json(scene.output) << ", \"passes\": "
      << json_list(scene.output.passes, [](Pass p) { return json_string(enum_name(p)); });
  if (!scene.output.path.empty() && !t.frames.empty()) {
    out << ", \"first\": " << json_string(expand_frame_pattern(scene.output.path, t.frames.front()))
        << ", \"last\": " << json_string(expand_frame_pattern(scene.output.path, t.frames.back()));
  }
  out << "},\n" << memory_json(scene, size) << "\n}\n";
  std::cout << out.str();
}

int run_check(const std::string& path, const std::vector<std::string>& overrides, bool json) {
  std::optional<Scene> scene = load_scene_or_report(path, overrides);
  if (!scene) return kExitUsage;
  // What `render` would refuse before preparing: the frames cannot be written as the scene
  // says (several frames to one file, a folder that cannot be created).
  if (!scene->output.path.empty()) {
    const OutputPattern output{scene->output.path, false};
    const auto& frames = scene->timeline.frames;
    const std::string problem =
        output_problem(output, frames.size(), frames.empty() ? 0 : frames.front());
    if (!problem.empty()) {
      report_output_problem(*scene, output, problem);
      return kExitUsage;
    }
  }
  ImageSize size;
  try {
    size = read_image_size(scene->image);
  } catch (const ImageIoError& e) {
    print_diagnostics({Diagnostic{scene->file, scene->image_location,
                                  "cannot read image '" + scene->image + "': " + e.what()}});
    return kExitUsage;
  } catch (const ImageModuleError& e) {  // a PNG/EXR size needs no module; others do
    print_failure("reading the size of image '" + scene->image + "'", e);
    return kExitFailure;
  }
  if (!scene->image_colorspace.empty()) {
    std::string problem;
    try {
      problem = colour_space_error(scene->image_colorspace);
    } catch (const ImageModuleError& e) {
      print_failure("checking image_colorspace '" + scene->image_colorspace + "'", e);
      return kExitFailure;
    }
    if (!problem.empty()) {
      print_diagnostics({Diagnostic{scene->file, location_of(*scene, "image_colorspace"),
                                    "image_colorspace: " + problem}});
      return kExitUsage;
    }
  }
  const auto& t = scene->timeline;
  const int cw = scene->canvas.size ? (*scene->canvas.size)[0] : size.width;
  const int ch = scene->canvas.size ? (*scene->canvas.size)[1] : size.height;
  if (json) {
    print_json(*scene, size, cw, ch);
    return kExitOk;
  }
  std::cout << scene->file << ": ok\n"
            << "  image:       " << scene->image << " (" << size.width << "x" << size.height
            << ")\n"
            << "  canvas:      " << cw << "x" << ch << "\n"
            << "  cage:        " << scene->cage.size() << " vertices"
            << (scene->cage_trace ? ", traced: " + cage_points_text(scene->cage) : "") << "\n"
            << "  coordinates: " << enum_name(scene->coordinates.method) << ", "
            << enum_name(scene->coordinates.mapping) << ", exterior "
            << enum_name(scene->coordinates.exterior) << ", mesh spacing "
            << scene->coordinates.mesh.spacing << " px\n"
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
