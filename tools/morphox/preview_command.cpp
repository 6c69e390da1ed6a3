// `morphox preview SCENE -o PATH`: a contact sheet, an animated GIF or a video of the scene,
// rendered by the same code as `render` (write_preview, morphox/preview.h; docs/preview.md).

#include <atomic>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/preview.h"
#include "morphox/shot.h"
#include "morphox/threads.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/progress.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

constexpr int kSheetFrames = 12;

struct PreviewOptions {
  std::string scene;
  std::string output;
  std::string frames;
  double scale = 0.0;  // 0 = fit 1280 px wide
  std::string overlay = "none";
  int onion = 0;
  int columns = 0;  // 0 = up to 4
  int threads = 0;
  std::string progress = "auto";
  std::vector<std::string> overrides;
};

int run_preview(const PreviewOptions& o) {
  const std::optional<PreviewKind> kind = preview_kind(o.output);
  if (!kind) {
    print_error("-o: '" + o.output +
                "' is not a preview format (.png or .jpg contact sheet, .gif, .mp4, .mov, .webm)");
    return kExitUsage;
  }
  const std::map<std::string, PreviewOverlay> overlays = {{"none", PreviewOverlay::none},
                                                          {"cage", PreviewOverlay::cage},
                                                          {"mesh", PreviewOverlay::mesh}};
  if (!overlays.contains(o.overlay)) {
    print_error("--overlay: expected cage, mesh or none, got '" + o.overlay + "'");
    return kExitUsage;
  }
  if (o.scale < 0.0 || o.onion < 0 || o.columns < 0) {
    print_error("--scale, --onion and --columns must not be negative");
    return kExitUsage;
  }
  PreviewSettings settings;
  if (*kind == PreviewKind::video) {
    try {
      settings.ffmpeg = find_ffmpeg();  // before any work: the missing program is the whole answer
    } catch (const VideoError& e) {
      print_error(e.what());
      return kExitFailure;
    }
  }
  const std::atomic<bool>& cancel = install_cancel_handlers();
  std::optional<Scene> scene = load_scene_or_report(o.scene, o.overrides);
  if (!scene) return kExitUsage;
  std::optional<std::vector<int>> frames = frames_or_report(*scene, o.frames);
  if (!frames) return kExitUsage;
  if (frames->empty()) {
    print_error("no frames to preview");
    return kExitUsage;
  }
  if (*kind == PreviewKind::sheet && o.frames.empty()) {
    *frames = evenly_spaced(*frames, kSheetFrames);
  }
  settings.overlay = overlays.at(o.overlay);
  if (settings.overlay == PreviewOverlay::mesh && scene->coordinates.mapping != Mapping::forward) {
    print_error("--overlay mesh: the scene has no render mesh (coordinates.mapping: inverse)");
    return kExitUsage;
  }

  ThreadLimit limit(o.threads);
  ProgressReporter progress(resolve_progress_style(o.progress), false);
  settings.scale = o.scale;
  settings.onion = o.onion;
  settings.columns = o.columns;
  settings.cancel = &cancel;
  settings.on_frame_done = [&](const FrameDone& frame) { progress.frame_done(frame); };
  try {
    PrepareOptions preparing;
    preparing.cancel = &cancel;
    preparing.on_step = step_reporter(false);
    const Shot shot = prepare(*scene, preparing);
    set_current_step("preview frames");
    progress.start();
    const Rational fps = scene->timeline.fps;
    if (*kind == PreviewKind::gif && fps.numerator > 50 * fps.denominator) {
      std::cerr << "morphox: warning: a GIF frame lasts at least 2/100 s in viewers, so this "
                << fps.numerator << "/" << fps.denominator
                << " fps scene plays at 50 fps in the GIF (preview to .mp4 for its rate)\n";
    }
    const PreviewReport report = write_preview(shot, *frames, o.output, settings);
    progress.finish();
    if (report.cancelled || cancel.load()) return exit_code_for_signal();
    std::cerr << "morphox: preview of " << report.frames << " frame(s), " << report.width << "x"
              << report.height << (*kind == PreviewKind::sheet ? " tiles" : "") << ", written to "
              << o.output << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    progress.finish();
    return exit_code_for_signal();
  } catch (const SceneError& e) {
    progress.finish();
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  } catch (const std::exception& e) {
    progress.finish();
    if (cancel.load()) return exit_code_for_signal();
    print_error(e.what());
    return kExitFailure;
  }
}

}  // namespace

Command add_preview_command(CLI::App& app) {
  auto o = std::make_shared<PreviewOptions>();
  CLI::App* sub = app.add_subcommand(
      "preview",
      "Render a contact sheet (.png, .jpg), an animated .gif or a video (.mp4, .mov, "
      ".webm, through ffmpeg) to review the animation");
  sub->add_option("scene", o->scene, "Scene file (YAML), or - for standard input")->required();
  sub->add_option("-o,--output", o->output, "The preview file; its extension picks the kind")
      ->required();
  sub->add_option("--frames", o->frames,
                  "Frames (default: the scene's; up to 12 evenly spaced for a sheet)");
  sub->add_option("--scale", o->scale,
                  "Preview pixels per canvas pixel (default: fit 1280 px wide)");
  sub->add_option("--overlay", o->overlay, "Draw the deformed cage, the render mesh or none")
      ->capture_default_str();
  sub->add_option("--onion", o->onion, "Ghost the cage outlines of K earlier and later frames");
  sub->add_option("--columns", o->columns, "Tiles per row of a contact sheet (default up to 4)");
  sub->add_option("-t,--threads", o->threads, "Worker threads (0 = all cores)");
  sub->add_option("--progress", o->progress, "auto, bar, lines or none")->capture_default_str();
  add_set_option(*sub, o->overrides);
  return [o] { return run_preview(*o); };
}

}  // namespace morphox::cli
