#pragma once
/// Rendering a frame sequence to files: what render_sequence (shot.h) is told and reports.

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/export.h"

namespace morphox {

/// What to do with frames whose output file exists.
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

/// How render_sequence treats existing outputs, cancellation and progress.
struct SequenceOptions {
  ExistingFiles existing = ExistingFiles::refuse;
  /// Checked between frames and before every rename; set it to stop early.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once per finished frame, serialised.
  std::function<void(const FrameDone&)> on_frame_done;
  /// A layered shot's layer to render alone, by name (`render --layer`): after its opacity, on
  /// a transparent canvas, placed by its parents; empty = the composite of all layers.
  std::string layer;
};

/// What render_sequence did.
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

/// The refuse policy's condition: some outputs already exist. The caller words it for its
/// users (the CLI names its --overwrite and --skip-existing flags).
class MORPHOX_API ExistingOutputsError : public std::runtime_error {
 public:
  ExistingOutputsError(std::vector<std::string> existing, std::size_t frame_count);
  std::vector<std::string> existing;  ///< the frames' outputs that exist, in frame order
  std::size_t frame_count = 0;        ///< frames asked for
};

}  // namespace morphox
