// `morphox init IMAGE [-o scene.yaml]`: writes a commented starter scene for an image, with a
// traced cage and a squash-and-stretch and a turn keyed on it; `morphox render` renders it.
// For a layered file (.psd, .ora) it writes a shot of one layer per layer of the file instead.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "morphox/image_file.h"
#include "morphox/load.h"
#include "morphox/poses.h"
#include "morphox/trace.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

namespace fs = std::filesystem;

struct InitOptions {
  std::string image;
  std::string output = "scene.yaml";
  int vertices = 16;
  double margin = 4.0;
  bool force = false;
};

std::string rounded_number(double v) {
  std::ostringstream out;
  out << std::round(v * 100) / 100;
  return out.str();
}

std::string point(Vec2 p) {
  return "[" + rounded_number(p.x) + ", " + rounded_number(p.y) + "]";
}

// Pixels kept clear around the animation: the antialiased edge and a little air.
constexpr int kRoom = 2;

// Whether the starter animation leaves the width × height image (with kRoom px to spare):
// then the scene fits its canvas (`canvas: {size: fit, margin: kRoom}`), else the canvas is the
// image. With `exterior: clear` nothing is drawn outside the cage, so the cages of all frames
// bound what is drawn.
bool animation_leaves_image(const Scene& scene, int width, int height) {
  const PoseTimeline timeline(scene);
  for (const int frame : scene.timeline.frames) {
    for (const Vec2 v : timeline.pose_at(frame)) {
      if (std::floor(v.x) - kRoom < 0 || std::floor(v.y) - kRoom < 0 ||
          std::ceil(v.x) + kRoom > width || std::ceil(v.y) + kRoom > height) {
        return true;
      }
    }
  }
  return false;
}

std::string starter_scene(const InitOptions& o, const std::string& image_path, const Image& source,
                          const TracedCage& cage, const std::string& cage_value, bool fit_canvas) {
  // Squash and stretch stand on the shape's bottom; the turn leans about the same point.
  Vec2 lo = cage.vertices.front(), hi = lo;
  for (const Vec2 v : cage.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  const Vec2 base{(lo.x + hi.x) / 2, hi.y};
  const std::string stem = fs::path(o.image).stem().string();
  std::ostringstream s;
  s << "# A starter scene for " << fs::path(o.image).filename().string() << " (" << source.width()
    << "x" << source.height() << "), written by `morphox init`.\n"
    << "# Render it:   morphox render " << o.output << "\n"
    << "# Review it:   morphox preview " << o.output << " -o preview.gif --overlay cage\n"
    << "# The format is described in docs/scene-format.md.\n"
    << "morphox: 1\n"
    << "image: " << image_path << "\n"
    << "\n"
    << "# The rest cage is traced from the image's alpha whenever the scene is used, so it "
       "follows\n"
    << "# the image when that changes: " << o.vertices << " vertices, at least "
    << rounded_number(o.margin) << " px clear of every\n"
    << "# visible pixel. `morphox cage " << image_path << " --vertices " << o.vertices
    << " --preview cage.png`\n"
    << "# draws it with its vertex numbers (for `move:` and groups); `--yaml` prints it as a\n"
    << "# list to paste here instead, to keep it fixed.\n"
    << "cage: " << cage_value << "\n"
    << "\n";
  if (fit_canvas) {
    s << "# The squash, the stretch and the turn leave the image: the canvas is fitted to hold\n"
      << "# every frame, with room for the antialiased edge.\n"
      << "canvas: {size: fit, margin: " << kRoom << "}\n"
      << "\n";
  }
  s << "coordinates:\n"
    << "  method: mean-value    # or harmonic, green\n"
    << "  exterior: clear       # draw nothing outside the cage\n"
    << "sampling:\n"
    << "  filter: adaptive      # the default: the rest pose shows the image exactly\n"
    << "\n"
    << "timeline:\n"
    << "  fps: 24\n"
    << "  frames: 1-48\n"
    << "  keys:\n"
    << "    - frame: 1\n"
    << "      pose: rest\n"
    << "      ease: ease-in-out\n"
    << "    # Squash: wider and shorter, standing on the bottom of the shape.\n"
    << "    - frame: 10\n"
    << "      pose: {scale: {by: [1.15, 0.85], pivot: " << point(base) << "}}\n"
    << "      ease: ease-out\n"
    << "    # Stretch: taller and narrower, as it springs up.\n"
    << "    - frame: 18\n"
    << "      pose: {scale: {by: [0.92, 1.1], pivot: " << point(base) << "}}\n"
    << "      ease: ease-in-out\n"
    << "    - frame: 24\n"
    << "      pose: rest\n"
    << "      ease: ease-in-out\n"
    << "    # A turn: lean 12 degrees (counter-clockwise on screen) and back.\n"
    << "    - frame: 36\n"
    << "      pose: {rotate: {degrees: 12, pivot: " << point(base) << "}}\n"
    << "      ease: ease-in-out\n"
    << "    - frame: 48\n"
    << "      pose: rest\n"
    << "\n"
    << "output:\n"
    << "  path: out/" << stem << ".####.png   # beside this scene; # = one digit of the frame\n";
  return s.str();
}

// ---- layered files: one layer of the scene per layer of the file ----

// `text` as a YAML double-quoted scalar (a layer's name in its file may hold any character).
std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// A layer name for the file's layer `name` (layer_name_problem's rules), not in `taken`: runs
// of other characters become one '_'; a reserved or digit-led name is prefixed with `layer_`;
// a taken one gets `_2`, `_3`, ….
std::string scene_layer_name(const std::string& name, std::set<std::string>& taken) {
  std::string base;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    const bool word = c < 0x80 && (std::isalnum(c) || c == '_');
    if (word) {
      base += ch;
    } else if (!base.empty() && base.back() != '_') {
      base += '_';
    }
  }
  while (!base.empty() && base.back() == '_') base.pop_back();
  if (base.empty()) base = "layer";
  if (!layer_name_problem(base).empty()) base = "layer_" + base;
  std::string unique = base;
  for (int k = 2; taken.count(unique); ++k) unique = base + "_" + std::to_string(k);
  taken.insert(unique);
  return unique;
}

void warn(const std::string& message) {
  std::cerr << "morphox: warning: " << message << "\n";
}

// The file's layers that the scene can name: each has a name of its own in the file and
// pixels. Reports the others (left out) and fails on names the file gives twice.
bool layers_to_write(const LayeredImageInfo& file, const std::string& image,
                     std::vector<const ImageLayerInfo*>& out) {
  std::map<std::string, int> uses;
  for (const ImageLayerInfo& layer : file.layers) ++uses[layer.name];
  for (const auto& [name, count] : uses) {
    if (count > 1 && !name.empty()) {
      print_error(image + ": " + std::to_string(count) + " layers are named '" + name +
                  "' (a scene picks a layer by its name: rename them in the file)");
      return false;
    }
  }
  for (const ImageLayerInfo& layer : file.layers) {
    if (layer.name.empty()) {
      warn(image + ": a layer without a name is left out (a scene picks a layer by its name)");
    } else if (layer.width <= 0 || layer.height <= 0) {
      warn(image + ": layer '" + layer.name + "' has no pixels: left out");
    } else {
      out.push_back(&layer);
    }
  }
  if (out.empty()) {
    print_error(image + ": no layer with pixels to write a scene for");
    return false;
  }
  return true;
}

// Whether any pixel of the layer is visible to the trace (a cage needs one).
bool has_visible_pixels(const std::string& image, const std::string& layer, double threshold) {
  const AlphaPlane alpha = read_alpha(image, "", layer);
  return std::any_of(alpha.alpha.begin(), alpha.alpha.end(),
                     [&](float a) { return double(a) > threshold; });
}

std::string layered_scene(const InitOptions& o, const std::string& image_path,
                          const LayeredImageInfo& file,
                          const std::vector<const ImageLayerInfo*>& layers,
                          const std::vector<bool>& caged) {
  const std::string name = fs::path(o.image).filename().string();
  std::ostringstream s;
  s << "# A starter shot for " << name << " (" << file.format << ", " << file.width << "x"
    << file.height << ", " << layers.size() << " layer(s)), written by `morphox init`.\n"
    << "# Check it:   morphox check " << o.output << "\n"
    << "# Each layer below is one layer of the file (`layer:`, its name there), back to front,\n"
    << "# at the file's offset, with its opacity and visibility. Each has a cage traced from its\n"
    << "# alpha whenever the scene is used (" << o.vertices << " vertices, at least "
    << rounded_number(o.margin) << " px clear of every visible pixel;\n"
    << "# none for a layer with nothing visible): add `keys:` to a layer to animate it, as\n"
    << "# `timeline.keys` in a single-image scene. The format is described in\n"
    << "# docs/scene-format.md (\"Layers\").\n"
    << "morphox: 1\n"
    << "canvas: {size: [" << file.width << ", " << file.height << "]}   # the file's canvas\n"
    << "timeline: {fps: 24, frames: 1-48}\n"
    << "\n"
    << "layers:\n";
  std::set<std::string> taken;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const ImageLayerInfo& layer = *layers[i];
    s << "  - name: " << scene_layer_name(layer.name, taken);
    if (layer.blend != "normal") {
      s << "   # blends with '" << layer.blend << "' in the file; drawn with normal 'over' here";
    }
    s << "\n"
      << "    image: " << yaml_quoted(image_path) << "\n"
      << "    layer: " << yaml_quoted(layer.name) << "\n"
      << "    offset: [" << layer.x << ", " << layer.y << "]\n"
      << "    opacity: " << rounded_number(layer.opacity) << "\n"
      << "    visible: " << (layer.visible ? "true" : "false") << "\n";
    if (caged[i]) {
      s << "    cage: {trace: {margin: " << rounded_number(o.margin) << ", vertices: " << o.vertices
        << "}}\n";
    } else {
      s << "    # no cage: nothing in the layer is visible to trace one around\n";
    }
  }
  s << "\n"
    << "output:\n"
    << "  path: out/" << fs::path(o.image).stem().string()
    << ".####.png   # beside this scene; # = one digit of the frame\n";
  return s.str();
}

int run_layered_init(const InitOptions& o, const LayeredImageInfo& file) {
  std::vector<const ImageLayerInfo*> layers;
  if (!layers_to_write(file, o.image, layers)) return kExitUsage;
  std::vector<bool> caged;
  try {
    for (const ImageLayerInfo* layer : layers) {
      caged.push_back(has_visible_pixels(o.image, layer->name, kVisibleAlpha));
    }
  } catch (const ImageIoError& e) {
    print_error(e.what());
    return kExitUsage;
  }
  // Nothing the file applies to a layer is dropped without a word.
  for (const ImageLayerInfo* layer : layers) {
    const std::string named = "layer '" + layer->name + "' of " + o.image;
    if (layer->blend != "normal") {
      warn(named + " blends with '" + layer->blend +
           "'; the scene draws it with normal 'over' (morphox has no other blend mode)");
    }
    for (const std::string& note : layer->notes) {
      warn(named + " has " + note + ", which the scene does not apply");
    }
  }
  const fs::path scene_dir = fs::absolute(o.output).parent_path();
  const std::string image_path =
      fs::absolute(o.image).lexically_normal().lexically_relative(scene_dir).string();
  const std::string text = layered_scene(o, image_path, file, layers, caged);
  // The scene as written must load: the cages traced now (and cached for the next load).
  try {
    load_scene_string(text, (scene_dir / fs::path(o.output).filename()).string());
  } catch (const SceneError& e) {
    print_error("the scene written for " + o.image + " does not load:");
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  }
  std::error_code ignored;  // a failure shows as the write's error below
  fs::create_directories(scene_dir, ignored);
  if (!write_text_or_report(o.output, text)) return kExitFailure;
  const auto cages = std::count(caged.begin(), caged.end(), true);
  std::cerr << "morphox: wrote " << (o.output == "-" ? "the scene" : o.output) << " ("
            << layers.size() << " layer(s) of " << o.image << ", " << cages
            << " with a traced cage)";
  if (o.output != "-") std::cerr << "; check it with: morphox check " << o.output;
  std::cerr << "\n";
  return kExitOk;
}

int run_init(const InitOptions& o) {
  const bool to_standard_output = o.output == "-";
  if (!o.force && !to_standard_output && fs::exists(o.output)) {
    print_error("'" + o.output + "' exists (use --force to replace it)");
    return kExitUsage;
  }
  std::optional<LayeredImageInfo> layered;
  try {
    layered = read_image_layers(o.image);
  } catch (const ImageIoError& e) {
    print_error(e.what());
    return kExitUsage;
  }
  // A PSD without layers is a flat image: its composite, as for any other image.
  if (layered && !layered->layers.empty()) return run_layered_init(o, *layered);
  TraceOptions trace;
  trace.margin = o.margin;
  trace.vertices = o.vertices;
  trace.cancel = &install_cancel_handlers();
  Image source;
  TracedCage cage;
  if (!trace_image_or_report(o.image, trace, source, cage, step_reporter(false))) {
    return kExitUsage;
  }
  // The image as the scene names it: relative to the scene's folder.
  const fs::path scene_dir = fs::absolute(o.output).parent_path();
  const std::string image_path =
      fs::absolute(o.image).lexically_normal().lexically_relative(scene_dir).string();
  // The canvas from the animation itself: the scene with this cage written out, loaded and
  // played (the written scene traces the same cage from the same image).
  std::ostringstream cage_list;
  cage_list.precision(17);
  cage_list << "[";
  for (std::size_t i = 0; i < cage.vertices.size(); ++i) {
    cage_list << (i ? ", " : "") << "[" << cage.vertices[i].x << ", " << cage.vertices[i].y << "]";
  }
  cage_list << "]";
  const std::string origin = (scene_dir / fs::path(o.output).filename()).string();
  const Scene played =
      load_scene_string(starter_scene(o, image_path, source, cage, cage_list.str(), false), origin);
  const bool fit_canvas = animation_leaves_image(played, source.width(), source.height());
  const std::string traced = "{trace: {margin: " + rounded_number(o.margin) +
                             ", vertices: " + std::to_string(o.vertices) + "}}";
  std::error_code ignored;  // a failure shows as the write's error below
  fs::create_directories(scene_dir, ignored);
  if (!write_text_or_report(o.output,
                            starter_scene(o, image_path, source, cage, traced, fit_canvas))) {
    return kExitFailure;
  }
  std::cerr << "morphox: wrote " << (to_standard_output ? "the scene" : o.output) << " ("
            << cage.vertices.size() << "-vertex traced cage, 48 frames)";
  if (!to_standard_output) std::cerr << "; render it with: morphox render " << o.output;
  std::cerr << "\n";
  return kExitOk;
}

}  // namespace

Command add_init_command(CLI::App& app) {
  auto o = std::make_shared<InitOptions>();
  CLI::App* sub = app.add_subcommand(
      "init", "Write a commented starter scene for an image (a shot of its layers for .psd, .ora)");
  sub->add_option("image", o->image, "The image to animate (a layered .psd or .ora: each layer)")
      ->required();
  sub->add_option("-o,--output", o->output, "The scene file to write (- = standard output)")
      ->capture_default_str();
  sub->add_option("--vertices", o->vertices, "Vertices of the traced cage")->capture_default_str();
  sub->add_option("--margin", o->margin, "Clearance of the cage around the image, px")
      ->capture_default_str();
  sub->add_flag("--force", o->force, "Replace an existing scene file");
  return [o] { return run_init(*o); };
}

}  // namespace morphox::cli
