// `morphox preview SCENE -o PATH`: a contact sheet, an animated GIF or a video of the scene,
// rendered by the same code as `render` (renderer/preview/preview.h, docs/preview.md).

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>

#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/preview/preview.h"
#include "renderer/preview/video_pipe.h"
#include "renderer/render/prepare.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/progress.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

constexpr int kSheetFrames = 12;
constexpr double kFitWidth = 1280.0;

struct PreviewOptions {
  std::string scene;
  std::string output;
  std::string frames;
  double scale = 0.0;  // 0 = fit kFitWidth
  std::string overlay = "none";
  int onion = 0;
  int columns = 0;  // 0 = up to 4
  int threads = 0;
  std::string progress = "auto";
  std::vector<std::string> overrides;
};

enum class Kind { sheet, gif, video };

std::optional<Kind> kind_of(const std::string& path) {
  if (is_video_path(path)) return Kind::video;
  std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gif") return Kind::gif;
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return Kind::sheet;
  return std::nullopt;
}

int run_preview(const PreviewOptions& o) {
  const std::optional<Kind> kind = kind_of(o.output);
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
  std::string ffmpeg;
  if (*kind == Kind::video) {
    try {
      ffmpeg = find_ffmpeg();  // before any work: the missing program is the whole answer
    } catch (const VideoError& e) {
      print_error(e.what());
      return kExitFailure;
    }
  }
  std::optional<Scene> scene = load_scene_or_report(o.scene, o.overrides);
  if (!scene) return kExitUsage;
  std::optional<std::vector<int>> frames = frames_or_report(*scene, o.frames);
  if (!frames) return kExitUsage;
  if (frames->empty()) {
    print_error("no frames to preview");
    return kExitUsage;
  }
  if (*kind == Kind::sheet && o.frames.empty()) *frames = evenly_spaced(*frames, kSheetFrames);
  if (overlays.at(o.overlay) == PreviewOverlay::mesh &&
      scene->coordinates.mapping != Mapping::forward) {
    print_error("--overlay mesh: the scene has no render mesh (coordinates.mapping: inverse)");
    return kExitUsage;
  }

  ThreadLimit limit(o.threads);
  const std::atomic<bool>& cancel = install_cancel_handlers();
  ProgressReporter progress(resolve_progress_style(o.progress), false);
  try {
    const PreparedScene prepared = prepare_scene(*scene);
    const int columns = o.columns ? o.columns : std::min(4, int(frames->size()));
    PreviewLook look;
    const double fit =
        *kind == Kind::sheet ? (kFitWidth - 4.0 * (columns + 1)) / columns : kFitWidth;
    look.scale = o.scale > 0 ? o.scale : std::min(1.0, fit / prepared.settings.canvas_width);
    look.overlay = overlays.at(o.overlay);
    look.onion = o.onion;
    look.first_frame = *std::min_element(frames->begin(), frames->end());
    look.last_frame = *std::max_element(frames->begin(), frames->end());
    const auto [width, height] = preview_size(prepared, look.scale);

    const int total = int(frames->size());
    progress.start();
    auto frame_done = [&](std::size_t i) {
      FrameDone done;
      done.frame = (*frames)[i];
      done.done = int(i) + 1;
      done.total = total;
      progress.frame_done(done);
    };
    bool complete = true;
    if (*kind == Kind::sheet) {
      std::vector<Image> tiles(frames->size());
      complete = render_preview_frames(
          prepared, *frames, look,
          [&](std::size_t i, Image&& tile) {
            tiles[i] = std::move(tile);
            frame_done(i);
          },
          &cancel);
      if (complete) write_frame(o.output, contact_sheet(tiles, *frames, columns), {});
    } else if (*kind == Kind::gif) {
      const Rational fps = scene->timeline.fps;
      if (fps.numerator > 50 * fps.denominator) {
        std::cerr << "morphox: warning: a GIF frame lasts at least 2/100 s in viewers, so this "
                  << fps.numerator << "/" << fps.denominator
                  << " fps scene plays at 50 fps in the GIF (preview to .mp4 for its rate)\n";
      }
      // OIIO asks for frames in order; render them a batch at a time as it does.
      std::vector<Image> batch;
      std::size_t batch_start = 0;
      const std::size_t batch_size = std::size_t(std::max(1, current_concurrency()));
      write_animated_gif(o.output, width, height, total, fps, [&](int i) {
        if (cancel.load()) throw ImageIoError("cancelled");
        if (std::size_t(i) >= batch_start + batch.size()) {
          batch_start = std::size_t(i);
          const std::size_t end = std::min(frames->size(), batch_start + batch_size);
          const std::vector<int> part(frames->begin() + std::ptrdiff_t(batch_start),
                                      frames->begin() + std::ptrdiff_t(end));
          batch.assign(part.size(), Image());
          render_preview_frames(prepared, part, look,
                                [&](std::size_t k, Image&& image) { batch[k] = std::move(image); });
        }
        frame_done(std::size_t(i));
        return std::move(batch[std::size_t(i) - batch_start]);
      });
    } else {
      VideoPipe pipe(ffmpeg, o.output, width, height, scene->timeline.fps);
      complete = render_preview_frames(
          prepared, *frames, look,
          [&](std::size_t i, Image&& image) {
            pipe.write(image);
            frame_done(i);
          },
          &cancel);
      if (complete) pipe.finish();
    }
    progress.finish();
    if (!complete || cancel.load()) return exit_code_for_signal();
    std::cerr << "morphox: preview of " << total << " frame(s), " << width << "x" << height
              << (*kind == Kind::sheet ? " tiles" : "") << ", written to " << o.output << "\n";
    return kExitOk;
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
