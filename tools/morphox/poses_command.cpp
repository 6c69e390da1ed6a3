// `morphox poses SCENE`: prints the interpolated cage of every frame.

#include <cstdio>
#include <memory>

#include "morphox/poses.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

struct PosesOptions {
  std::string scene;
  std::string frames;
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

int run_poses(const PosesOptions& o) {
  std::optional<Scene> scene = load_single_image_scene_or_report(o.scene, o.overrides, "poses");
  if (!scene) return kExitUsage;
  const std::optional<std::vector<int>> frames = frames_or_report(*scene, o.frames);
  if (!frames) return kExitUsage;
  // Built once: every interpolation mode (ARAP's triangulation and factorisation included).
  const PoseTimeline timeline(*scene);
  if (scene->cage_trace) {
    std::printf("# traced rest cage: %s\n", cage_points_text(scene->cage).c_str());
  }
  for (int frame : *frames) {
    std::printf("%d", frame);
    for (const Vec2& v : timeline.pose_at(frame)) std::printf(" %.17g %.17g", v.x, v.y);
    std::printf("\n");
  }
  return kExitOk;
}

}  // namespace

Command add_poses_command(CLI::App& app) {
  auto options = std::make_shared<PosesOptions>();
  CLI::App* sub = app.add_subcommand("poses", "Print the interpolated cage of every frame");
  sub->add_option("scene", options->scene, "Scene file (YAML), or - for standard input")
      ->required();
  sub->add_option("--frames", options->frames, "Frames to print: N, A-B, A-BxS, comma lists");
  add_set_option(*sub, options->overrides);
  return [options] { return run_poses(*options); };
}

}  // namespace morphox::cli
