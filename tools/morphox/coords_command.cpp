// `morphox coords`: prints the cage coordinates of points, one line per point.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "renderer/coordinates/mean_value.h"
#include "scene/polygon.h"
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
};

bool read_points_file(const std::string& path, std::vector<Vec2>& points) {
  PointListResult result;
  if (path.empty() || path == "-") {
    result = read_point_list(std::cin, "<stdin>");
  } else {
    std::ifstream in(path);
    if (!in) {
      print_error("cannot open '" + path + "'");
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

int run_coords(const CoordsOptions& o) {
  std::vector<Vec2> cage;
  if (!o.scene.empty()) {
    std::optional<Scene> scene = load_scene_or_report(o.scene);
    if (!scene) return kExitUsage;
    cage = scene->cage;
  } else if (!read_points_file(o.cage, cage)) {
    return kExitUsage;
  }
  if (cage.size() < 3 || !is_simple_polygon(cage)) {
    print_error("the cage must be a simple polygon with at least 3 vertices");
    return kExitUsage;
  }
  if (o.method != "mean-value") {
    print_error("--method " + o.method + " is not supported yet");
    return kExitUsage;
  }
  std::vector<Vec2> points;
  if (!read_points_file(o.points, points)) return kExitUsage;

  std::vector<double> lambda(cage.size());
  for (const Vec2& p : points) {
    mean_value_coordinates(cage, p, lambda);
    for (std::size_t i = 0; i < lambda.size(); ++i) {
      std::printf(i ? " %.17g" : "%.17g", lambda[i]);
    }
    std::printf("\n");
  }
  return kExitOk;
}

}  // namespace

Command add_coords_command(CLI::App& app) {
  auto options = std::make_shared<CoordsOptions>();
  CLI::App* sub = app.add_subcommand("coords", "Print cage coordinates of points");
  sub->add_option("--method", options->method, "mean-value, harmonic or green")
      ->required()
      ->check(CLI::IsMember({"mean-value", "harmonic", "green"}));
  auto* scene = sub->add_option("--scene", options->scene, "Take the rest cage from a scene");
  auto* cage = sub->add_option("--cage", options->cage, "Cage file: one \"x y\" vertex per line");
  scene->excludes(cage);
  sub->add_option("--points", options->points,
                  "Points file: one \"x y\" per line (default: standard input)");
  sub->callback([scene, cage] {
    if (scene->count() + cage->count() != 1) {
      throw CLI::ValidationError("coords", "give exactly one of --scene or --cage");
    }
  });
  return [options] { return run_coords(*options); };
}

}  // namespace morphox::cli
