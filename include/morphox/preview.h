#pragma once
/// Pictures for review (docs/preview.md): previews of a shot — a contact sheet, an animated GIF
/// or a video — and a cage drawn over its image.

#include <atomic>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/export.h"
#include "morphox/image.h"
#include "morphox/sequence.h"
#include "morphox/shot.h"
#include "morphox/vec2.h"

namespace morphox {

/// What is drawn over a preview's frames: nothing, the frame's deformed cage (yellow), or the
/// deformed render mesh (blue; forward mapping only: nothing is drawn for `mapping: inverse`).
enum class PreviewOverlay { none, cage, mesh };

/// The kinds of preview file.
enum class PreviewKind {
  sheet,  ///< one image of tiles in rows, each labelled with its frame number
  gif,    ///< an animated GIF at the scene's frame rate
  video,  ///< H.264 (.mp4, .mov) or VP9 (.webm) through the ffmpeg program
};

/// The kind `path`'s extension asks for, in any case: .png, .jpg, .jpeg a sheet; .gif; .mp4,
/// .mov, .webm a video. nullopt for any other.
MORPHOX_API std::optional<PreviewKind> preview_kind(const std::string& path);

/// The ffmpeg program videos are encoded with: $MORPHOX_FFMPEG when set (it must be an
/// executable file), else the first executable `ffmpeg` on $PATH. Throws VideoError saying
/// where it was looked for when there is none.
MORPHOX_API std::string find_ffmpeg();

/// Up to `count` frames spread evenly over `frames`, the first and last included, in order (all
/// of them when there are no more than `count`): the frames of a contact sheet.
MORPHOX_API std::vector<int> evenly_spaced(const std::vector<int>& frames, int count);

/// How write_preview draws and reports.
struct PreviewSettings {
  /// Preview pixels per canvas pixel (> 0); 0 = fit 1280 px wide (the whole sheet, one frame of
  /// a GIF or video), never enlarged.
  double scale = 0.0;
  PreviewOverlay overlay = PreviewOverlay::none;
  /// Ghost the cage outlines of this many frames before (blue) and after (red) each frame,
  /// fading with distance, within the frames previewed (≥ 0).
  int onion = 0;
  /// A sheet's tiles per row (≥ 0); 0 = as many as frames, at most 4.
  int columns = 0;
  /// A video's ffmpeg program; empty = find_ffmpeg().
  std::string ffmpeg;
  /// Set from any thread to stop: checked between batches of frames (and before each frame of a
  /// GIF); write_preview then leaves no file and returns with `cancelled`.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once per frame rendered, in frame order, on the calling thread: FrameDone's frame,
  /// done and total (its times are 0).
  std::function<void(const FrameDone&)> on_frame_done;
};

/// What write_preview wrote.
struct PreviewReport {
  int frames = 0;  ///< frames previewed
  int width = 0;   ///< a frame's (a sheet's tile's) size in pixels: round(canvas × scale), ≥ 1
  int height = 0;
  bool cancelled = false;  ///< stopped by PreviewSettings::cancel; no file was written
};

/// Renders `frames` (not empty) of `shot` as Shot::render renders them, scaled, over a grey
/// checkerboard, with the overlays of `settings`, several at a time in parallel, and writes them
/// to `path` as preview_kind(path) says (replacing it): a sheet through write_frame, a GIF, or a
/// video piped to ffmpeg as raw 8-bit sRGB (a temp name renamed into place once ffmpeg exits
/// cleanly). Deterministic for any thread count. Throws std::invalid_argument for a path of no
/// preview kind, no frames or negative settings, VideoError when ffmpeg is missing or fails,
/// ImageIoError when the file cannot be written; no file is left then.
MORPHOX_API PreviewReport write_preview(const Shot& shot, const std::vector<int>& frames,
                                        const std::string& path,
                                        const PreviewSettings& settings = {});

/// `image` (linear premultiplied, as read_image gives it) enlarged k = max(1, ⌊768 / its larger
/// side⌋) times, over an 8 px checkerboard, with `cage` (source pixels) drawn in yellow 1.5 px
/// lines and each vertex a red dot with its index (user order) beside it: what
/// `morphox cage --preview` writes, for numbering `move:` and groups. Opaque, k × the size.
MORPHOX_API Image cage_preview(const Image& image, std::span<const Vec2> cage);

}  // namespace morphox
