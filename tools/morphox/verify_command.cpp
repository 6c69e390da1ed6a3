// `morphox verify SCENE --frame N`: checks a rendered frame's map against the exact coordinates
// (verify, morphox/verify.h) and reports max and median |F(x) − y| in canvas pixels.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morphox/shot.h"
#include "morphox/verify.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

struct VerifyOptions {
  std::string scene;
  int frame = 0;
  double tolerance = 0.1;
  bool json = false;
  std::string layer;                   // --layer NAME: that layer of a shot alone
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

// What verify checks: the scene's one image, or the layers of a shot (one, or all in order).
std::vector<std::string> layers_to_verify(const Scene& scene, const std::string& only) {
  if (!only.empty()) return {only};
  std::vector<std::string> names;
  for (const Layer& layer : scene.layers) names.push_back(layer.name);
  return names;
}

// One result: a line of text, or a JSON object (a shot's layers: one per line, each named).
void print_result(const VerifyOptions& o, const std::string& layer, const FrameVerification& result,
                  bool pass) {
  if (o.json) {
    const std::string named = layer.empty() ? "" : "\"layer\": " + json_string(layer) + ", ";
    std::printf(
        "{%s\"frame\": %d, \"pixels\": %zu, \"max_px\": %.6g, \"median_px\": %.6g, "
        "\"tolerance_px\": %.6g, \"pass\": %s}\n",
        named.c_str(), o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
        pass ? "true" : "false");
  } else {
    const std::string named = layer.empty() ? "" : "layer " + layer + ", ";
    std::printf("%sframe %d: %zu pixels, max %.4g px, median %.4g px (tolerance %.4g px): %s\n",
                named.c_str(), o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
                pass ? "ok" : "FAILED");
  }
}

int run_verify(const VerifyOptions& o) {
  std::optional<Scene> scene = load_scene_or_report(o.scene, o.overrides);
  if (!scene) return kExitUsage;
  if (!o.layer.empty()) {
    if (const std::string problem = layer_flag_problem(*scene, o.layer); !problem.empty()) {
      print_error("--layer " + o.layer + ": " + problem);
      return kExitUsage;
    }
  }
  const std::vector<std::string> layers = layers_to_verify(*scene, o.layer);
  // The st pass it checks is the forward mapping's (a cage-less layer is drawn that way).
  bool forward = scene->coordinates.mapping == Mapping::forward;
  for (const Layer& layer : scene->layers) {
    const bool checked = o.layer.empty() || o.layer == layer.name;
    if (checked && layer.has_cage()) {
      forward = forward && layer.coordinates.mapping == Mapping::forward;
    }
  }
  if (!forward) {
    print_error("verify needs coordinates.mapping: forward (it checks the st pass of the mesh)");
    return kExitUsage;
  }
  std::vector<std::pair<std::string, FrameVerification>> results;
  try {
    PrepareOptions preparing;
    preparing.cancel = &install_cancel_handlers();
    preparing.on_step = step_reporter(false);
    const Shot shot = prepare(*scene, preparing);
    if (layers.empty()) results.emplace_back("", verify(shot, o.frame));
    for (const std::string& name : layers) results.emplace_back(name, verify(shot, o.frame, name));
  } catch (const Cancelled&) {
    return exit_code_for_signal();
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  } catch (const std::exception& e) {
    print_failure("verifying frame " + std::to_string(o.frame) + " of '" + scene->file + "'", e);
    return kExitFailure;
  }
  bool all_pass = true;
  for (const auto& [name, result] : results) {
    const bool pass = result.max_px < o.tolerance;
    all_pass = all_pass && pass;
    print_result(o, name, result, pass);
  }
  return all_pass ? kExitOk : kExitFailure;
}

}  // namespace

Command add_verify_command(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "verify", "Check a frame's map against the exact coordinates through its st pass");
  sub->add_option("scene", options->scene, "Scene file (- = standard input)")->required();
  sub->add_option("--frame", options->frame, "The frame to check")->required();
  sub->add_option("--tolerance", options->tolerance,
                  "Largest accepted position error in px (default 0.1)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", options->json,
                "Print the result as one JSON object (a shot: one per layer, one a line)");
  sub->add_option("--layer", options->layer, "A shot's layer: verify it alone (default: each)");
  add_set_option(*sub, options->overrides);
  return [options] { return run_verify(*options); };
}

}  // namespace morphox::cli
