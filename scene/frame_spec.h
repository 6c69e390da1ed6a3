#pragma once
/// Frame lists: `N`, `A-B`, `A-BxS`, comma lists (`1-10,20,30-40x2`); negative frames allowed.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "morphox/frames.h"

namespace morphox {

// The public, throwing forms (parse_frames, parse_chunk, slurm_array_chunk, frame_path) and
// FrameChunk, chunk_frames and has_frame_placeholder are declared in morphox/frames.h; the
// forms here report errors as text, for the loader's diagnostics and the fuzzers.

struct FrameSpecResult {
  std::vector<int> frames;  ///< in the order given, duplicates removed
  std::string error;        ///< empty on success; otherwise names the offending text
  bool ok() const { return error.empty(); }
};

FrameSpecResult parse_frame_spec(const std::string& spec);

/// Expands an output pattern for one frame: each run of k `#` becomes the frame number
/// zero-padded to k digits; `%0Nd` / `%d` are accepted too.
std::string expand_frame_pattern(const std::string& pattern, int frame);

struct FrameChunkResult {
  FrameChunk chunk;
  std::string error;  ///< empty on success; otherwise names the offending text
  bool ok() const { return error.empty(); }
};

/// Parses `K/N` (1 <= K <= N).
FrameChunkResult parse_frame_chunk(const std::string& text);

/// The chunk of a Slurm array task, from SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT, or
/// SLURM_ARRAY_TASK_MIN / _MAX (and _STEP) when the count is absent. The task's position in
/// the array, (ID − MIN) / STEP + 1, is the chunk index, so `--array=0-3` and `--array=1-4`
/// both make 4 chunks. `getenv` looks a variable up (nullptr = unset); tests pass their own.
FrameChunkResult frame_chunk_from_slurm(const std::function<const char*(const char*)>& getenv);

}  // namespace morphox
