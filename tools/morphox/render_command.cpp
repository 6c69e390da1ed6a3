// `morphox render SCENE`: renders the scene's frames to files.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/parallel.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/image/image_io.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "scene/frame_spec.h"
#include "scene/scene_defaults.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/progress.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string frames;
  std::string chunk;            // K/N
  std::string frames_from_env;  // "slurm"
  std::string output;
  int threads = 0;
  bool overwrite = false;
  bool skip_existing = false;
  std::string progress = "auto";
  std::string progress_format = "auto";
  bool quiet = false;
  bool verbose = false;
  bool dry_run = false;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string cache;                   // --cache DIR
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

int run_render(const RenderOptions& o) {
  const std::atomic<bool>& cancel = install_cancel_handlers();
  std::optional<Scene> loaded = load_scene_or_report(o.scene, o.overrides);
  if (!loaded) return kExitUsage;
  Scene& scene = *loaded;

  std::optional<std::vector<int>> chosen = frames_or_report(scene, o.frames);
  if (!chosen) return kExitUsage;
  std::vector<int> frames = std::move(*chosen);
  // A chunk is cut from the list above (the scene's frames, or --frames), so that chunks
  // 1..N together render exactly what one whole render would.
  std::optional<FrameChunk> chunk;
  if (!o.chunk.empty()) {
    FrameChunkResult parsed = parse_frame_chunk(o.chunk);
    if (!parsed.ok()) {
      print_error("--chunk: " + parsed.error);
      return kExitUsage;
    }
    chunk = parsed.chunk;
  } else if (o.frames_from_env == "slurm") {
    FrameChunkResult parsed =
        frame_chunk_from_slurm([](const char* name) { return std::getenv(name); });
    if (!parsed.ok()) {
      print_error("--frames-from-env slurm: " + parsed.error);
      return kExitUsage;
    }
    chunk = parsed.chunk;
  }
  const std::size_t all_frames = frames.size();
  if (chunk) frames = chunk_frames(frames, *chunk);
  const std::string chunk_text = chunk ? "chunk " + std::to_string(chunk->index) + "/" +
                                             std::to_string(chunk->count) + " of " +
                                             std::to_string(all_frames) + " frames"
                                       : "";
  std::string pattern = o.output.empty() ? scene.output.path : o.output;
  if (pattern.empty()) {
    print_error(scene.file + ": no output path: give output.path in the scene or --output");
    return kExitUsage;
  }
  if (!is_writable_image_path(pattern)) {
    print_error("output '" + pattern + "': use .png, .exr, .tif or .jpg");
    return kExitUsage;
  }
  if ((frames.size() > 1 || (chunk && all_frames > 1)) && !has_frame_placeholder(pattern)) {
    print_error("output '" + pattern + "' has no frame number placeholder (# or %04d) but " +
                std::to_string(frames.size()) + " frames are rendered");
    return kExitUsage;
  }
  // A depth chosen for one format does not carry over when --output picks another.
  scene.output.depth = depth_for_output(pattern, scene.output.depth);

  if (o.dry_run) {
    // One "frame path" line per frame on stdout (" exists" appended when the file is there);
    // nothing is read or written.
    const std::vector<std::string> paths = frame_paths(pattern, frames);
    int existing = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      std::error_code ec;
      const bool exists = std::filesystem::exists(paths[i], ec);
      existing += exists;
      std::cout << frames[i] << " " << paths[i] << (exists ? " exists" : "") << "\n";
    }
    if (!o.quiet) {
      std::cerr << "morphox: dry run: " << frames.size() << " frame(s)"
                << (chunk ? " (" + chunk_text + ")" : "") << ", " << existing
                << " already exist; nothing rendered\n";
    }
    return kExitOk;
  }
  if (frames.empty()) {
    if (!o.quiet) std::cerr << "morphox: " << chunk_text << " is empty; nothing to render\n";
    return kExitOk;
  }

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
      print_error("'" + existing.front() + "' exists (" + std::to_string(existing.size()) + " of " +
                  std::to_string(frames.size()) +
                  " frames); pass --overwrite to replace or --skip-existing to resume");
      return kExitUsage;
    }
  }
  const ProgressStyle style = o.quiet ? ProgressStyle::none : resolve_progress_style(o.progress);
  ProgressReporter progress(style, o.verbose && !o.quiet,
                            resolve_progress_format(o.progress_format));
  sequence.on_frame_done = [&](int frame, int done, int total, double seconds) {
    progress.frame_done(frame, done, total, seconds);
  };

  if (o.verbose && !o.quiet) {
    std::cerr << "morphox: " << frames.size() << " frame(s) " << frames.front() << ".."
              << frames.back() << (chunk ? " (" + chunk_text + ")" : "") << ", "
              << current_concurrency() << " thread(s)\n";
  }

  try {
    const auto prepare_start = std::chrono::steady_clock::now();
    CoordinateCache cache;
    cache.dir = o.cache;
    const PreparedScene prepared = prepare_scene(scene, o.cache.empty() ? nullptr : &cache);
    const double prepare_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - prepare_start).count();
    if (!o.cache.empty() && !cache.store_error.empty() && !o.quiet) {
      std::cerr << "morphox: warning: coordinate cache not written: " << cache.store_error << "\n";
    }
    if (o.verbose && !o.quiet) {
      std::cerr << "morphox: prepared in " << prepare_seconds << " s";
      if (!o.cache.empty()) {
        std::cerr << " (coordinate cache " << cache_lookup_name(cache.lookup)
                  << (cache.stored ? ", stored" : "") << ")";
      }
      std::cerr << "\n";
    }
    if (cancel.load()) return exit_code_for_signal();
    progress.start();
    const SequenceReport report = render_sequence(prepared, scene, sequence);
    progress.finish();
    if (report.cancelled) return exit_code_for_signal();
    if (!o.quiet) {
      // The summary: frames, seconds, frames per second (of the frames actually rendered).
      std::cerr << "morphox: " << report.rendered << " frame(s) written";
      if (report.skipped) std::cerr << ", " << report.skipped << " skipped (existing)";
      std::cerr << " in " << (prepare_seconds + report.seconds) << " s (prepare " << prepare_seconds
                << " s, frames " << report.seconds << " s, "
                << (report.seconds > 0 ? report.rendered / report.seconds : 0.0) << " frames/s) to "
                << pattern << "\n";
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
  auto* chunk = sub->add_option("--chunk", options->chunk,
                                "Render only the K-th of N contiguous chunks of the frames (K/N)");
  sub->add_option("--frames-from-env", options->frames_from_env,
                  "Take the chunk from the scheduler: slurm (SLURM_ARRAY_TASK_ID / _COUNT)")
      ->check(CLI::IsMember({"slurm"}))
      ->excludes(chunk);
  sub->add_option("-o,--output", options->output,
                  "Output path pattern (# = one digit of the frame number, or %04d)");
  sub->add_option("-t,--threads", options->threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  auto* overwrite = sub->add_flag("--overwrite", options->overwrite, "Replace existing frames");
  sub->add_flag("--skip-existing", options->skip_existing, "Keep frames that already exist")
      ->excludes(overwrite);
  sub->add_option("--progress", options->progress, "auto, bar, lines or none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
  sub->add_option("--progress-format", options->progress_format,
                  "Progress lines: plain (ALF_PROGRESS / Progress: N%), openjd, or auto")
      ->check(CLI::IsMember({"auto", "plain", "openjd"}));
  sub->add_option("--set", options->overrides,
                  "Override a scene field: KEY=VALUE, KEY a dotted path (coordinates.method)")
      ->allow_extra_args(false);
  sub->add_option("--cache", options->cache,
                  "Folder for the coordinate cache (mesh + table, shared by chunks and reruns)");
  sub->add_flag("-n,--dry-run", options->dry_run,
                "Print the frames and output paths that would be rendered, render nothing");
  sub->add_flag("-q,--quiet", options->quiet, "No progress and no summary");
  sub->add_flag("-v,--verbose", options->verbose, "Per-frame timings");
  return [options] { return run_render(*options); };
}

}  // namespace morphox::cli
