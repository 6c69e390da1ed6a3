#pragma once
/// Videos through the `ffmpeg` program (docs/preview.md): frames are piped to it as raw 8-bit
/// sRGB, never written to disk first. ffmpeg writes a temp name beside the output, renamed
/// into place once it exits cleanly (core/output_target.h: for a FIFO or a character device,
/// a temp file in the system's temp folder, copied into it, as MP4 seeks back to its index).

#include <sys/types.h>

#include <atomic>
#include <stdexcept>
#include <string>

#include "core/output_target.h"
#include "morphox/errors.h"
#include "morphox/image.h"
#include "morphox/preview.h"
#include "morphox/scene.h"

namespace morphox {

// VideoError (errors.h) and find_ffmpeg (preview.h) are declared with the public API.

/// True for the extensions written through ffmpeg: .mp4 .mov (H.264) and .webm (VP9), any case.
bool is_video_path(const std::string& path);

class VideoPipe {
 public:
  /// Starts `ffmpeg` encoding width × height frames at `fps` into `path`; throws VideoError
  /// first if `path` cannot be written (a directory, a block device, a socket).
  VideoPipe(const std::string& ffmpeg, const std::string& path, int width, int height,
            Rational fps);
  /// Without finish(): stops ffmpeg and removes its temp file.
  ~VideoPipe();
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  /// Sends one frame (linear premultiplied, composited opaque; width × height).
  void write(const Image& frame);
  /// Ends the stream, waits for ffmpeg and renames its file into place; throws VideoError if
  /// ffmpeg failed. Returns false, nothing renamed, if `cancel` (core/cancel.h) is set while
  /// ffmpeg finishes (the destructor then stops it and removes its file).
  bool finish(const std::atomic<bool>* cancel = nullptr);

 private:
  void stop();
  std::string path_;
  StagedOutput output_;
  int width_ = 0;
  int height_ = 0;
  int input_ = -1;  // the write end of ffmpeg's standard input
  pid_t child_ = -1;
};

/// 8-bit sRGB RGB bytes of an opaque linear image, row-major (the video and GIF frames).
std::string to_srgb8_rgb(const Image& image);

}  // namespace morphox
