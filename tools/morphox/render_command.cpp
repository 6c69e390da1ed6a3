// `morphox render SCENE`: renders the scene's frames to files.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <optional>
#include <stdexcept>
#include <vector>

#include "morphox/morphox.h"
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
  std::uint64_t memory_limit = 0;  // 0 = default_memory_limit()
  bool dry_run = false;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string cache;                   // --cache DIR
  std::string layer;                   // --layer NAME: that layer alone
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

// The frames to render: --frames or the scene's, cut to --chunk / --frames-from-env. Prints
// the error and returns false for a bad chunk.
struct ChosenFrames {
  std::vector<int> frames;
  std::optional<FrameChunk> chunk;
  std::size_t all_frames = 0;  // before the chunk was cut
  std::string chunk_text;      // "chunk K/N of M frames", or empty
};

bool choose_frames(const RenderOptions& o, const Scene& scene, ChosenFrames& chosen) {
  std::optional<std::vector<int>> listed = frames_or_report(scene, o.frames);
  if (!listed) return false;
  chosen.frames = std::move(*listed);
  // A chunk is cut from the list above (the scene's frames, or --frames), so that chunks
  // 1..N together render exactly what one whole render would.
  if (!o.chunk.empty()) {
    try {
      chosen.chunk = parse_chunk(o.chunk);
    } catch (const std::invalid_argument& e) {
      print_error(std::string("--chunk: ") + e.what());
      return false;
    }
  } else if (o.frames_from_env == "slurm") {
    try {
      chosen.chunk = slurm_array_chunk();
    } catch (const std::invalid_argument& e) {
      print_error(std::string("--frames-from-env slurm: ") + e.what());
      return false;
    }
  }
  chosen.all_frames = chosen.frames.size();
  if (!chosen.chunk) return true;
  chosen.frames = chunk_frames(chosen.frames, *chosen.chunk);
  chosen.chunk_text = "chunk " + std::to_string(chosen.chunk->index) + "/" +
                      std::to_string(chosen.chunk->count) + " of " +
                      std::to_string(chosen.all_frames) + " frames";
  return true;
}

// Prints the error and returns false when the frames cannot be written to `output`.
bool check_output_pattern(const Scene& scene, const OutputPattern& output,
                          const ChosenFrames& chosen) {
  if (output.pattern.empty()) {
    print_diagnostics(
        {Diagnostic{scene.file, {}, "no output path: give output.path in the scene or --output"}});
    return false;
  }
  // A chunk of one frame from a longer list still needs a pattern: its siblings share it.
  const std::size_t count = std::max(chosen.frames.size(), chosen.chunk ? chosen.all_frames : 0);
  const int first = chosen.frames.empty() ? 0 : chosen.frames.front();
  const std::string problem = morphox::output_problem(output.pattern, count, first);
  if (problem.empty()) return true;
  report_output_problem(scene, output, problem);
  return false;
}

// --dry-run: one "frame path" line per frame on stdout (" exists" appended when the file is
// there); nothing is read or written.
void print_dry_run(const RenderOptions& o, const std::string& pattern, const ChosenFrames& c) {
  int existing = 0;
  for (const int frame : c.frames) {
    const std::string path = frame_path(pattern, frame);
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    existing += exists;
    std::cout << frame << " " << path << (exists ? " exists" : "") << "\n";
  }
  if (!o.quiet) {
    std::cerr << "morphox: dry run: " << c.frames.size() << " frame(s)"
              << (c.chunk ? " (" + c.chunk_text + ")" : "") << ", " << existing
              << " already exist; nothing rendered\n";
  }
}

// "trace 0.000 s + image 0.100 s + mesh 0.500 s + coordinates 0.600 s + other 0.000 s", with
// "+ cache load … + cache store …" before "other" when a cache was used: the parts of
// PrepareReport::seconds.
std::string prepare_parts(const PrepareReport& prepare) {
  const PrepareTimes& t = prepare.times;
  std::string text = "trace " + seconds_text(t.trace) + " + image " + seconds_text(t.read) +
                     " + mesh " + seconds_text(t.mesh) + " + coordinates " +
                     seconds_text(t.coordinates);
  if (prepare.cache_used) {
    text += " + cache load " + seconds_text(t.cache_load) + " + cache store " +
            seconds_text(t.cache_store);
  }
  return text + " + other " + seconds_text(prepare.other_seconds());
}

// "render 1.200 s + encode 14.800 s = 16.000 s over 48 frame(s), 8.100 s elapsed": each frame's
// own wall time, summed, so with frames in parallel the sum exceeds the elapsed time.
std::string frames_split(const SequenceReport& frames) {
  return "render " + seconds_text(frames.render_seconds) + " + encode " +
         seconds_text(frames.encode_seconds) + " = " +
         seconds_text(frames.render_seconds + frames.encode_seconds) + " over " +
         std::to_string(frames.rendered) + " frame(s), " + seconds_text(frames.seconds) +
         " elapsed";
}

void print_prepared(const RenderOptions& o, const PrepareReport& prepare) {
  if (prepare.cache_used && prepare.cache_lookup == CacheLookup::corrupt && !o.quiet) {
    std::cerr << "morphox: warning: coordinate cache entry in '" << o.cache
              << "' is corrupt; ignored it and computed the coordinates"
              << (prepare.cache_stored ? " (the entry is replaced)" : "") << "\n";
  }
  if (prepare.cache_used && !prepare.cache_store_error.empty() && !o.quiet) {
    std::cerr << "morphox: warning: coordinate cache not written: " << prepare.cache_store_error
              << "\n";
  }
  if (o.verbose && !o.quiet) {
    std::cerr << "morphox: prepared in " << prepare.seconds << " s";
    if (prepare.cache_used) {
      std::cerr << " (coordinate cache " << cache_lookup_name(prepare.cache_lookup)
                << (prepare.cache_stored ? ", stored" : "") << ")";
    }
    std::cerr << ": " << prepare_parts(prepare) << "\n";
    std::cerr << "morphox: mesh " << prepare.mesh_vertices << " vertices, "
              << prepare.mesh_triangles << " triangles; ";
    if (prepare.pose_basis_table) {
      std::cerr << "pose-basis table (" << prepare.basis_directions << " direction"
                << (prepare.basis_directions == 1 ? "" : "s") << ") ";
    } else {
      std::cerr << "coordinate table ";
    }
    std::cerr << prepare.table_bytes << " bytes; memory estimate "
              << format_bytes(prepare.estimated_bytes) << " of "
              << format_bytes(prepare.memory_limit) << " allowed\n";
  }
}

// The summary: frames, seconds, frames per second (of the frames actually rendered), then
// where the time went (docs/farm.md spells out the fields).
void print_summary(const std::string& pattern, const PrepareReport& prepare,
                   const SequenceReport& frames) {
  const double prepare_seconds = prepare.seconds;
  std::cerr << "morphox: " << frames.rendered << " frame(s) written";
  if (frames.skipped) std::cerr << ", " << frames.skipped << " skipped (existing)";
  std::cerr << " in " << (prepare_seconds + frames.seconds) << " s (prepare " << prepare_seconds
            << " s, frames " << frames.seconds << " s, "
            << (frames.seconds > 0 ? frames.rendered / frames.seconds : 0.0) << " frames/s) to "
            << pattern << "; " << frames_split(frames) << "; prepare "
            << seconds_text(prepare_seconds) << " = " << prepare_parts(prepare) << "\n";
}

void print_existing(const std::vector<std::string>& existing, std::size_t frame_count) {
  print_error("'" + existing.front() + "' exists (" + std::to_string(existing.size()) + " of " +
              std::to_string(frame_count) +
              " frames); pass --overwrite to replace or --skip-existing to resume");
}

int run_render(const RenderOptions& o) {
  const std::atomic<bool>& cancel = install_cancel_handlers();
  // -o is checked as the flag it is before the scene is read, then applied with the --set
  // overrides before validation (the output format decides which depths and passes are valid).
  if (!o.output.empty() && !is_writable_image_path(o.output)) {
    print_error("--output '" + o.output + "' is not a .png, .exr, .tif or .jpg path");
    return kExitUsage;
  }
  // -v prints each step of loading and preparing as it starts (step_reporter).
  const std::function<void(std::string_view)> on_step = step_reporter(o.verbose && !o.quiet);
  Scene scene;
  try {
    LoadOptions load{o.overrides, o.output, std::nullopt};
    if (!o.cache.empty()) load.cache_dir = o.cache;  // the traced cage's cache too
    load.cancel = &cancel;
    load.on_step = on_step;
    on_step("loading scene");  // reading, checking and tracing it
    scene = load_scene(o.scene, load);
  } catch (const Cancelled&) {
    return exit_code_for_signal();
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  }
  if (!o.layer.empty()) {
    if (const std::string problem = layer_flag_problem(scene, o.layer); !problem.empty()) {
      print_error("--layer " + o.layer + ": " + problem);
      return kExitUsage;
    }
  }
  ChosenFrames chosen;
  if (!choose_frames(o, scene, chosen)) return kExitUsage;
  const std::vector<int>& frames = chosen.frames;
  const std::string pattern = o.output.empty() ? scene.output.path : o.output;
  if (!check_output_pattern(scene, {pattern, !o.output.empty()}, chosen)) return kExitUsage;
  if (o.dry_run) {
    print_dry_run(o, pattern, chosen);
    return kExitOk;
  }
  if (frames.empty()) {
    if (!o.quiet) std::cerr << "morphox: " << chosen.chunk_text << " is empty; nothing to render\n";
    return kExitOk;
  }
  SequenceOptions sequence;
  sequence.existing = o.overwrite       ? ExistingFiles::overwrite
                      : o.skip_existing ? ExistingFiles::skip
                                        : ExistingFiles::refuse;
  // Refused before preparing: nothing is computed or cached for a render that cannot run.
  if (sequence.existing == ExistingFiles::refuse) {
    if (const std::vector<std::string> existing = existing_outputs(pattern, frames);
        !existing.empty()) {
      print_existing(existing, frames.size());
      return kExitUsage;
    }
  }

  ThreadLimit limit(resolve_threads(o.threads));
  const ProgressStyle style = o.quiet ? ProgressStyle::none : resolve_progress_style(o.progress);
  ProgressReporter progress(style, o.verbose && !o.quiet,
                            resolve_progress_format(o.progress_format));
  if (o.verbose && !o.quiet) {
    std::cerr << "morphox: " << frames.size() << " frame(s) " << frames.front() << ".."
              << frames.back() << (chosen.chunk ? " (" + chosen.chunk_text + ")" : "") << ", "
              << worker_threads() << " thread(s)\n";
  }
  PrepareOptions preparing;
  preparing.memory_limit = o.memory_limit;
  preparing.cache_dir = o.cache;
  preparing.cancel = &cancel;
  preparing.on_step = on_step;
  bool frames_started = false;
  try {
    const Shot shot = prepare(scene, preparing);
    print_prepared(o, shot.report());
    if (cancel.load()) return exit_code_for_signal();
    on_step("frames");
    progress.start();
    frames_started = true;
    sequence.cancel = &cancel;
    sequence.layer = o.layer;
    sequence.on_frame_done = [&](const FrameDone& frame) { progress.frame_done(frame); };
    // Refuse is checked again there: a file that appeared while preparing is not overwritten.
    const SequenceReport report = render_sequence(shot, frames, pattern, sequence);
    progress.finish();
    if (report.cancelled) return exit_code_for_signal();
    if (!o.quiet) print_summary(pattern, shot.report(), report);
  } catch (const Cancelled&) {
    return exit_code_for_signal();
  } catch (const ExistingOutputsError& e) {
    if (frames_started) progress.finish();
    print_existing(e.existing, e.frame_count);
    return kExitUsage;
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics());
    return kExitUsage;
  } catch (const std::exception& e) {
    progress.finish();
    if (cancel.load()) return exit_code_for_signal();
    print_failure("rendering '" + scene.file + "'", e);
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
  sub->add_option("--layer", options->layer,
                  "Render one layer of a shot alone (after its opacity, on a transparent canvas)");
  sub->add_flag("-n,--dry-run", options->dry_run,
                "Print the frames and output paths that would be rendered, render nothing");
  sub->add_flag("-q,--quiet", options->quiet, "No progress and no summary");
  sub->add_flag("-v,--verbose", options->verbose, "Per-frame timings");
  sub->add_option("--memory-limit", options->memory_limit,
                  "Bytes the render may use (suffixes k, M, G = 10^3, 10^6, 10^9; KiB, MiB, GiB); "
                  "a scene estimated to need more is refused (exit 2). Default: 75% of physical "
                  "memory, or of ulimit -v")
      ->transform(CLI::AsSizeValue(true));
  return [options] { return run_render(*options); };
}

}  // namespace morphox::cli
