// `morphox check SCENE`: loads and validates a scene and prints a summary.

#include <iostream>
#include <memory>

#include "renderer/image/image_io.h"
#include "scene/frame_spec.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

const char* method_name(CoordinateMethod m) {
  switch (m) {
    case CoordinateMethod::mean_value: return "mean-value";
    case CoordinateMethod::harmonic: return "harmonic";
    case CoordinateMethod::green: return "green";
  }
  return "?";
}

int run_check(const std::string& path) {
  std::optional<Scene> scene = load_scene_or_report(path);
  if (!scene) return kExitUsage;
  ImageSize size;
  try {
    size = read_image_size(scene->image);
  } catch (const ImageIoError& e) {
    print_diagnostics({Diagnostic{scene->file, scene->image_location,
                                  "cannot read image '" + scene->image + "': " + e.what()}});
    return kExitUsage;
  }
  const auto& t = scene->timeline;
  const int cw = scene->canvas.size ? (*scene->canvas.size)[0] : size.width;
  const int ch = scene->canvas.size ? (*scene->canvas.size)[1] : size.height;
  std::cout << scene->file << ": ok\n"
            << "  image:       " << scene->image << " (" << size.width << "x" << size.height
            << ")\n"
            << "  canvas:      " << cw << "x" << ch << "\n"
            << "  cage:        " << scene->cage.size() << " vertices\n"
            << "  coordinates: " << method_name(scene->coordinates.method) << ", "
            << (scene->coordinates.mapping == Mapping::forward ? "forward" : "inverse") << ", "
            << (scene->coordinates.exterior == Exterior::deform ? "exterior deform"
                                                                : "exterior clear")
            << ", mesh spacing " << scene->coordinates.mesh.spacing << " px\n"
            << "  timeline:    " << t.keys.size() << " key(s), " << t.frames.size()
            << " frame(s)";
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
  auto scene = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scene and print a summary");
  sub->add_option("scene", *scene, "Scene file (YAML), or - for standard input")->required();
  return [scene] { return run_check(*scene); };
}

}  // namespace morphox::cli
