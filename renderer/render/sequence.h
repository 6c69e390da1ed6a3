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

/// One finished frame, as SequenceOptions::on_frame_done reports it.
struct FrameDone {
  int frame = 0;  ///< frame number
  int done = 0;   ///< frames finished so far (written or skipped), this one included
  int total = 0;  ///< frames in the sequence
  /// The frame's wall time: render_seconds + encode_seconds (for a skipped frame, the check
  /// that its output exists).
  double seconds = 0.0;
  double render_seconds = 0.0;  ///< rendering the frame (and its data passes)
  double encode_seconds = 0.0;  ///< write_frame: conversion, encoding, rename
  int encoder_threads = 1;      ///< threads the encoder was given (encoder_threads_for)
  bool skipped = false;         ///< its output existed (ExistingFiles::skip)
};

struct SequenceOptions {
  std::vector<int> frames;     ///< frames to render, in order
  std::string output_pattern;  ///< resolved path pattern (`#` runs, `%04d`)
  ExistingFiles existing = ExistingFiles::refuse;
  /// Checked between frames and before every rename; set it to stop early.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once per finished frame, serialised.
  std::function<void(const FrameDone&)> on_frame_done;
};

struct SequenceReport {
  int rendered = 0;
  int skipped = 0;
  bool cancelled = false;
  double seconds = 0.0;  ///< elapsed wall time of the whole sequence
  /// FrameDone::render_seconds and encode_seconds summed over the `rendered` frames. Each is a
  /// frame's own wall time, so with frames in parallel the sums exceed `seconds`.
  double render_seconds = 0.0;
  double encode_seconds = 0.0;
};

/// Threads a frame's encoder may use: 1 while frames are still unstarted (each thread has a
/// frame), else an equal share of `threads` among the `in_flight` frames (this one
/// included): a single frame, or the tail of a chunk, gets the threads left idle.
int encoder_threads_for(int threads, int unstarted, int in_flight);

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
/// renamed into place stay complete. First removes the frames' temp files that a killed
/// process on this machine left (orphaned_temp_files), so reruns leave no debris.
SequenceReport render_sequence(const PreparedScene& prepared, const SequenceOptions& options);

}  // namespace morphox
