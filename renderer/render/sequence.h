#pragma once
/// Rendering a frame sequence to files: frames (and the tiles inside each frame) in
/// parallel, each written to a temp file and renamed into place.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/sequence.h"
#include "morphox/shot.h"
#include "renderer/image/image_io.h"
#include "renderer/render/prepare.h"

namespace morphox {

/// Threads a frame's encoder may use: 1 while frames are still unstarted (each thread has a
/// frame), else an equal share of `threads` among the `in_flight` frames (this one
/// included): a single frame, or the tail of a chunk, gets the threads left idle.
int encoder_threads_for(int threads, int unstarted, int in_flight);

/// Output path of every frame in `frames` (same order).
std::vector<std::string> frame_paths(const std::string& pattern, const std::vector<int>& frames);

/// Throws ExistingOutputsError when the output of any of `frames` exists.
void refuse_existing_outputs(const std::string& pattern, const std::vector<int>& frames);

/// What render_sequence renders: SequenceOptions with the frames and the resolved pattern.
struct SequenceJob : SequenceOptions {
  std::vector<int> frames;     ///< frames to render, in order
  std::string output_pattern;  ///< resolved path pattern (`#` runs, `%04d`)
  /// How the frames are written (frame_write_settings of the scene for output_pattern); unset =
  /// prepared.settings.write_settings(), resolved for the pattern the scene was prepared with.
  std::optional<FrameWriteSettings> write;
};

/// One rendered frame as it is written: its RGBA and the EXR layers and header attributes
/// beside it (write_frame); `storage` keeps what the layers' values refer to alive.
struct FrameToWrite {
  Image rgba;
  std::vector<DataLayer> layers;
  std::vector<HeaderAttribute> attributes;
  std::shared_ptr<const void> storage;
};

/// Renders the frame `frame` of a sequence; called from several threads at once.
using FrameRendering = std::function<FrameToWrite(double frame)>;

/// Renders each of job.frames with `render` and writes it as `write` says, frames in parallel:
/// the loop of the overload below, for any renderer (a single-image scene, a layered shot).
SequenceReport render_sequence(const FrameRendering& render, const SequenceJob& job,
                               const FrameWriteSettings& write);

/// Renders and writes the frames with `prepared.settings` (job.write for the output depth,
/// compression and frame rate when given). Under ExistingFiles::refuse, refuse_existing_outputs
/// first. Throws ImageIoError / std::runtime_error on failure (the first failing frame in frame
/// order); frames already renamed into place stay complete. First removes the frames' temp files
/// that a killed process on this machine left (orphaned_temp_files), so reruns leave no debris.
SequenceReport render_sequence(const PreparedScene& prepared, const SequenceJob& job);

}  // namespace morphox
