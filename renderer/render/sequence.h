#pragma once
/// Rendering a frame sequence to files: frames (and the tiles inside each frame) in
/// parallel, each written to a temp file and renamed into place.

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "renderer/render/prepare.h"

namespace morphox {

enum class ExistingFiles { refuse, overwrite, skip };

struct SequenceOptions {
  std::vector<int> frames;     ///< frames to render, in order
  std::string output_pattern;  ///< resolved path pattern (`#` runs, `%04d`)
  ExistingFiles existing = ExistingFiles::refuse;
  /// Checked between frames and before every rename; set it to stop early.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once per finished frame, serialised: frame number, frames done, frames total,
  /// seconds the frame took.
  std::function<void(int frame, int done, int total, double seconds)> on_frame_done;
};

struct SequenceReport {
  int rendered = 0;
  int skipped = 0;
  bool cancelled = false;
  double seconds = 0.0;
};

/// Output path of every frame in `frames` (same order).
std::vector<std::string> frame_paths(const std::string& pattern, const std::vector<int>& frames);

/// The refuse policy's condition: some outputs already exist. The caller words it for its
/// users (the CLI names its --overwrite and --skip-existing flags).
class ExistingOutputsError : public std::runtime_error {
 public:
  ExistingOutputsError(std::vector<std::string> existing, std::size_t frame_count);
  std::vector<std::string> existing;  ///< the frames' outputs that exist, in frame order
  std::size_t frame_count = 0;        ///< frames asked for
};

/// Throws ExistingOutputsError when the output of any of `frames` exists.
void refuse_existing_outputs(const std::string& pattern, const std::vector<int>& frames);

/// Renders and writes the frames with `prepared.settings` (output depth and frame rate
/// included). Under ExistingFiles::refuse, refuse_existing_outputs first. Throws ImageIoError /
/// std::runtime_error on failure (the first failing frame in frame order); frames already
/// renamed into place stay complete.
SequenceReport render_sequence(const PreparedScene& prepared, const SequenceOptions& options);

}  // namespace morphox
