// `morphox coords`: prints the cage coordinates of points, one line per point.

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/coordinates.h"
#include "morphox/poses.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/point_list.h"

namespace morphox::cli {
namespace {

struct CoordsOptions {
  std::string method;
  std::string scene;
  std::string cage;
  std::string points;
  std::optional<double> spacing;    // harmonic mesh spacing (overrides the scene's)
  std::optional<double> tolerance;  // harmonic mesh tolerance (overrides the scene's)
  bool jacobian = false;
  int frame = 0;
  bool has_frame = false;
  std::vector<std::string> overrides;  // --set KEY=VALUE, with --scene
};

bool read_points_file(const std::string& path, std::vector<Vec2>& points) {
  PointListResult result;
  if (path.empty() || path == "-") {
    result = read_point_list(std::cin, "<stdin>");
  } else {
    std::ifstream in(path);
    if (!in) {
      print_error("cannot open '" + path + "': " + std::strerror(errno));
      return false;
    }
    result = read_point_list(in, path);
  }
  if (!result.error.empty()) {
    std::cerr << result.error << "\n";
    return false;
  }
  points = std::move(result.points);
  return true;
}

// "mean-value, harmonic or green": the methods for a message.
std::string method_list() {
  const std::vector<std::string_view> names = coordinate_method_spellings();
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
    list += names[i];
  }
  return list;
}

// Prints one line per point (the Jacobian with --jacobian).
int print_coordinates(const CoordsOptions& o, const std::optional<Scene>& scene,
                      const CoordinateSpec& spec, const std::vector<Vec2>& points) {
  // Harmonic solves on the rest mesh here (zeros outside the cage); green prints the
  // partial-cage map's φ then ψ, the raw values outside the cage and beyond no open edge.
  const CoordinateField field(spec);
  if (o.jacobian) {
    // The pose: the scene's timeline at --frame, else the rest cage (identity).
    const Pose pose = o.has_frame ? PoseTimeline(*scene).pose_at(o.frame) : Pose(spec.cage);
    for (const Vec2& p : points) {
      const std::array<double, 4> j = field.jacobian(p, pose);
      std::printf("%.17g %.17g %.17g %.17g\n", j[0], j[1], j[2], j[3]);
    }
    return kExitOk;
  }
  std::vector<double> values(field.size());
  for (const Vec2& p : points) {
    field.evaluate(p, values);
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::printf(i ? " %.17g" : "%.17g", values[i]);
    }
    std::printf("\n");
  }
  return kExitOk;
}

int run_coords(const CoordsOptions& o) {
  // The cage and settings the coordinates are evaluated with: the scene's (its open edges and
  // mesh settings), or the defaults for --cage.
  CoordinateSpec spec;
  std::optional<Scene> scene;
  if (!o.scene.empty()) {
    scene = load_single_image_scene_or_report(o.scene, o.overrides, "coords");
    if (!scene) return kExitUsage;
    spec.cage = scene->cage;
    spec.green_open_edges = scene->coordinates.green.open_edges;
    spec.mesh = scene->coordinates.mesh;
  } else if (!read_points_file(o.cage, spec.cage)) {
    return kExitUsage;
  }
  if (!is_simple_cage(spec.cage)) {
    print_error("--cage '" + o.cage + "': the cage must be a simple polygon with at least 3 " +
                "vertices");
    return kExitUsage;
  }
  const std::optional<CoordinateMethod> method = coordinate_method_named(o.method);
  if (!method) {
    print_error("--method " + o.method + ": expected " + method_list());
    return kExitUsage;
  }
  if (o.jacobian && *method != CoordinateMethod::green) {
    print_error("--jacobian is available for --method green only");
    return kExitUsage;
  }
  std::vector<Vec2> points;
  if (!read_points_file(o.points, points)) return kExitUsage;

  spec.method = *method;
  if (*method == CoordinateMethod::harmonic) {
    if (o.spacing) spec.mesh.spacing = *o.spacing;
    if (o.tolerance) spec.mesh.tolerance = *o.tolerance;
  }
  const std::string doing =
      "computing " + o.method + " coordinates for '" + (o.scene.empty() ? o.cage : o.scene) + "'";
  try {
    return print_coordinates(o, scene, spec, points);
  } catch (const std::exception& e) {
    print_failure(doing, e);
    return kExitFailure;
  }
}

}  // namespace

Command add_coords_command(CLI::App& app) {
  auto options = std::make_shared<CoordsOptions>();
  CLI::App* sub = app.add_subcommand("coords", "Print cage coordinates of points");
  std::vector<std::string> methods;
  for (const std::string_view name : coordinate_method_spellings()) methods.emplace_back(name);
  sub->add_option("--method", options->method, method_list())
      ->required()
      ->check(CLI::IsMember(methods));
  auto* scene = sub->add_option("--scene", options->scene, "Take the rest cage from a scene");
  auto* cage = sub->add_option("--cage", options->cage, "Cage file: one \"x y\" vertex per line");
  scene->excludes(cage);
  sub->add_option("--spacing", options->spacing,
                  "harmonic: mesh spacing in px (default: the scene's, else 16)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--tolerance", options->tolerance,
                  "harmonic: mesh coordinate-error tolerance (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--points", options->points,
                  "Points file: one \"x y\" per line (default: standard input)");
  sub->add_flag("--jacobian", options->jacobian,
                "green: print the 2x2 Jacobian dx'/dx dx'/dy dy'/dx dy'/dy of the deformed map "
                "per point instead of coordinates (pose: --frame, else the rest cage)");
  auto* frame =
      sub->add_option("--frame", options->frame, "With --jacobian: the scene's pose at this frame");
  frame->needs(scene);
  add_set_option(*sub, options->overrides)->needs(scene);
  sub->callback([scene, cage, frame, options] {
    options->has_frame = frame->count() > 0;
    if (scene->count() + cage->count() != 1) {
      throw CLI::ValidationError("coords", "give exactly one of --scene or --cage");
    }
  });
  return [options] { return run_coords(*options); };
}

}  // namespace morphox::cli
