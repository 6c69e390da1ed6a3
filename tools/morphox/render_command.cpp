// `morphox render SCENE`: renders the scene's frames to files.

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "renderer/image/image_io.h"
#include "renderer/render/parallel.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "scene/frame_spec.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/progress.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string frames;
  std::string output;
  int threads = 0;
  bool overwrite = false;
  bool skip_existing = false;
  std::string progress = "auto";
  bool quiet = false;
  bool verbose = false;
};

// --threads wins; then the variables farm managers and OIIO users set.
int resolve_threads(int requested) {
  if (requested > 0) return requested;
  for (const char* name : {"OPENIMAGEIO_THREADS", "CUE_THREADS", "SLURM_CPUS_PER_TASK"}) {
    if (const char* value = std::getenv(name)) {
      const int n = std::atoi(value);
      if (n > 0) return n;
    }
  }
  return 0;
}

// A depth chosen for one format does not carry over when --output picks another.
OutputDepth depth_for(const std::string& path, OutputDepth depth) {
  const bool exr = path.size() >= 4 && (path.substr(path.size() - 4) == ".exr" ||
                                        path.substr(path.size() - 4) == ".EXR");
  const bool float_depth = depth == OutputDepth::half || depth == OutputDepth::float32;
  if (exr && !float_depth) return OutputDepth::half;
  if (!exr && float_depth) return OutputDepth::uint8;
  return depth;
}

int run_render(const RenderOptions& o) {
  const std::atomic<bool>& cancel = install_cancel_handlers();
  std::optional<Scene> loaded = load_scene_or_report(o.scene);
  if (!loaded) return kExitUsage;
  Scene& scene = *loaded;

  std::vector<int> frames = scene.timeline.frames;
  if (!o.frames.empty()) {
    FrameSpecResult spec = parse_frame_spec(o.frames);
    if (!spec.ok()) {
      print_error("--frames: " + spec.error);
      return kExitUsage;
    }
    frames = spec.frames;
  }
  std::string pattern = o.output.empty() ? scene.output.path : o.output;
  if (pattern.empty()) {
    print_error(scene.file + ": no output path: give output.path in the scene or --output");
    return kExitUsage;
  }
  if (!is_writable_image_path(pattern)) {
    print_error("output '" + pattern + "': use .png, .exr, .tif or .jpg");
    return kExitUsage;
  }
  if (frames.size() > 1 && !has_frame_placeholder(pattern)) {
    print_error("output '" + pattern + "' has no frame number placeholder (# or %04d) but " +
                std::to_string(frames.size()) + " frames are rendered");
    return kExitUsage;
  }
  scene.output.depth = depth_for(pattern, scene.output.depth);

  ThreadLimit limit(resolve_threads(o.threads));
  SequenceOptions sequence;
  sequence.frames = frames;
  sequence.output_pattern = pattern;
  sequence.existing = o.overwrite       ? ExistingFiles::overwrite
                      : o.skip_existing ? ExistingFiles::skip
                                        : ExistingFiles::refuse;
  sequence.cancel = &cancel;
  if (sequence.existing == ExistingFiles::refuse) {
    const auto existing = existing_outputs(pattern, frames);
    if (!existing.empty()) {
      print_error("'" + existing.front() + "' exists (" + std::to_string(existing.size()) +
                  " of " + std::to_string(frames.size()) +
                  " frames); pass --overwrite to replace or --skip-existing to resume");
      return kExitUsage;
    }
  }
  const ProgressStyle style = o.quiet ? ProgressStyle::none : resolve_progress_style(o.progress);
  ProgressReporter progress(style, o.verbose && !o.quiet);
  sequence.on_frame_done = [&](int frame, int done, int total, double seconds) {
    progress.frame_done(frame, done, total, seconds);
  };

  try {
    const PreparedScene prepared = prepare_scene(scene);
    if (cancel.load()) return exit_code_for_signal();
    const SequenceReport report = render_sequence(prepared, scene, sequence);
    progress.finish();
    if (report.cancelled) return exit_code_for_signal();
    if (!o.quiet) {
      std::cerr << "morphox: " << report.rendered << " frame(s) written";
      if (report.skipped) std::cerr << ", " << report.skipped << " skipped (existing)";
      std::cerr << " in " << report.seconds << " s ("
                << (report.seconds > 0 ? report.rendered / report.seconds : 0.0)
                << " frames/s) to " << pattern << "\n";
    }
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics);
    return kExitUsage;
  } catch (const std::exception& e) {
    progress.finish();
    if (cancel.load()) return exit_code_for_signal();
    print_error(e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render the scene's frames to PNG or EXR files");
  sub->add_option("scene", options->scene, "Scene file (YAML), or - for standard input")
      ->required();
  sub->add_option("--frames", options->frames, "Frames to render: N, A-B, A-BxS, comma lists");
  sub->add_option("-o,--output", options->output,
                  "Output path pattern (# = one digit of the frame number, or %04d)");
  sub->add_option("-t,--threads", options->threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  auto* overwrite = sub->add_flag("--overwrite", options->overwrite, "Replace existing frames");
  sub->add_flag("--skip-existing", options->skip_existing, "Keep frames that already exist")
      ->excludes(overwrite);
  sub->add_option("--progress", options->progress, "auto, bar, lines or none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
  sub->add_flag("-q,--quiet", options->quiet, "No progress and no summary");
  sub->add_flag("-v,--verbose", options->verbose, "Per-frame timings");
  return [options] { return run_render(*options); };
}

}  // namespace morphox::cli
