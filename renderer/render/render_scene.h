#pragma once
/// Rendering a scene to files, start to end: the one entry point a front end (the CLI) calls.
/// Checks the existing-file policy, prepares the scene (through the coordinate cache when one
/// is given), then renders and writes the frames (sequence.h).

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "morphox/scene.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/render/sequence.h"

namespace morphox {

struct RenderJob {
  std::vector<int> frames;     ///< frames to render, in order
  std::string output_pattern;  ///< `#` runs or `%04d`; empty = the scene's output.path
  ExistingFiles existing = ExistingFiles::refuse;
  std::string cache_dir;  ///< coordinate cache folder; empty = no cache
  /// Bytes the render may use; 0 = default_memory_limit() (prepare.h, memory_estimate.h).
  std::uint64_t memory_limit = 0;
  /// Checked after preparing, between frames and before every rename.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once the existing-file policy passed, before preparing.
  std::function<void()> on_preparing;
  /// Called after preparing, before the first frame.
  std::function<void(const PrepareReport&)> on_prepared;
  /// As SequenceOptions::on_frame_done.
  std::function<void(const FrameDone&)> on_frame_done;
};

struct RenderSceneReport {
  std::string output_pattern;  ///< the pattern the frames were written to
  PrepareReport prepare;
  bool frames_started = false;  ///< false when cancelled before the first frame
  SequenceReport frames;
  bool cancelled = false;  ///< a cancel arrived before or during the frames
};

/// `requested`, or the scene's output.path when it is empty.
std::string output_pattern_for(const Scene& scene, const std::string& requested);

/// Renders `job.frames` of `scene`. Throws ExistingOutputsError (refuse policy, before
/// anything is prepared), SceneError (the source cannot be read) and ImageIoError /
/// std::runtime_error for render and write failures.
RenderSceneReport render_scene(const Scene& scene, const RenderJob& job);

}  // namespace morphox
