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
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

int run_verify(const VerifyOptions& o) {
  std::optional<Scene> scene = load_single_image_scene_or_report(o.scene, o.overrides, "verify");
  if (!scene) return kExitUsage;
  if (scene->coordinates.mapping != Mapping::forward) {
    print_error("verify needs coordinates.mapping: forward (it checks the st pass of the mesh)");
    return kExitUsage;
  }
  FrameVerification result;
  try {
    PrepareOptions preparing;
    preparing.cancel = &install_cancel_handlers();
    preparing.on_step = step_reporter(false);
    result = verify(prepare(*scene, preparing), o.frame);
  } catch (const Cancelled&) {
    return exit_code_for_signal();
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  } catch (const std::exception& e) {
    print_failure("verifying frame " + std::to_string(o.frame) + " of '" + scene->file + "'", e);
    return kExitFailure;
  }
  const bool pass = result.max_px < o.tolerance;
  if (o.json) {
    std::printf(
        "{\"frame\": %d, \"pixels\": %zu, \"max_px\": %.6g, \"median_px\": %.6g, "
        "\"tolerance_px\": %.6g, \"pass\": %s}\n",
        o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
        pass ? "true" : "false");
  } else {
    std::printf("frame %d: %zu pixels, max %.4g px, median %.4g px (tolerance %.4g px): %s\n",
                o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
                pass ? "ok" : "FAILED");
  }
  return pass ? kExitOk : kExitFailure;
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
  sub->add_flag("--json", options->json, "Print the result as one JSON object");
  add_set_option(*sub, options->overrides);
  return [options] { return run_verify(*options); };
}

}  // namespace morphox::cli
