// `morphox poses SCENE`: prints the interpolated cage of every frame (of a shot, every layer's
// cage on the canvas, or one layer's with --layer).

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/poses.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

struct PosesOptions {
  std::string scene;
  std::string frames;
  std::string layer;                   // --layer NAME: that layer alone
  bool bones = false;                  // --bones: the skeleton instead of the cages
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

void print_cage(const Pose& cage) {
  for (const Vec2& v : cage) std::printf(" %.17g %.17g", v.x, v.y);
  std::printf("\n");
}

// A shot: each line `NAME FRAME x0 y0 …` in canvas pixels, or `FRAME x0 y0 …` of one layer.
int print_layer_poses(const Scene& scene, const std::vector<int>& frames, const std::string& only) {
  std::optional<LayerPoses> poses;
  try {
    poses.emplace(scene);
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  }
  const std::vector<std::string>& names = poses->layers();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Layer& layer = scene.layers[i];
    if (layer.cage_trace && (only.empty() || only == names[i])) {
      std::printf("# traced rest cage of %s: %s\n", names[i].c_str(),
                  cage_points_text(layer.cage).c_str());
    }
  }
  for (int frame : frames) {
    const std::vector<Pose> cages = poses->cages_at(frame);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!only.empty() && only != names[i]) continue;
      if (only.empty()) std::printf("%s ", names[i].c_str());
      std::printf("%d", frame);
      print_cage(cages[i]);
    }
  }
  return kExitOk;
}

// `FRAME NAME hx hy tx ty` per bone and frame, canvas pixels.
int print_bone_poses(const Scene& scene, const std::vector<int>& frames) {
  if (!scene.skeleton) {
    print_error("--bones: the scene has no skeleton");
    return kExitUsage;
  }
  const BonePoses bones(scene);
  for (int frame : frames) {
    for (const BonePose& bone : bones.bones_at(frame)) {
      std::printf("%d %s %.17g %.17g %.17g %.17g\n", frame, bone.name.c_str(), bone.head.x,
                  bone.head.y, bone.tail.x, bone.tail.y);
    }
  }
  return kExitOk;
}

int run_poses(const PosesOptions& o) {
  std::optional<Scene> scene = load_scene_or_report(o.scene, o.overrides);
  if (!scene) return kExitUsage;
  if (o.bones) {
    if (!o.layer.empty()) {
      print_error("--bones: bones are the shot's; --layer does not apply");
      return kExitUsage;
    }
    const std::optional<std::vector<int>> frames = frames_or_report(*scene, o.frames);
    if (!frames) return kExitUsage;
    return print_bone_poses(*scene, *frames);
  }
  if (!o.layer.empty()) {
    if (const std::string problem = layer_flag_problem(*scene, o.layer); !problem.empty()) {
      print_error("--layer " + o.layer + ": " + problem);
      return kExitUsage;
    }
  }
  const std::optional<std::vector<int>> frames = frames_or_report(*scene, o.frames);
  if (!frames) return kExitUsage;
  if (!scene->layers.empty()) return print_layer_poses(*scene, *frames, o.layer);
  // Built once: every interpolation mode (ARAP's triangulation and factorisation included).
  const PoseTimeline timeline(*scene);
  if (scene->cage_trace) {
    std::printf("# traced rest cage: %s\n", cage_points_text(scene->cage).c_str());
  }
  for (int frame : *frames) {
    std::printf("%d", frame);
    print_cage(timeline.pose_at(frame));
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
  sub->add_option("--layer", options->layer,
                  "A shot's layer: print its cage alone, in canvas pixels");
  sub->add_flag("--bones", options->bones,
                "Print the skeleton instead: FRAME NAME hx hy tx ty per bone, canvas pixels");
  add_set_option(*sub, options->overrides);
  return [options] { return run_poses(*options); };
}

}  // namespace morphox::cli
