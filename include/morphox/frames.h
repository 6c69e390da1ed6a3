#pragma once
/// Frame lists, farm chunks and output path patterns (docs/farm.md): what `--frames`, `--chunk`
/// and `--frames-from-env` and a frame's file name are made of.

#include <string>
#include <string_view>
#include <vector>

#include "morphox/export.h"

namespace morphox {

/// The frames of a list: `N`, `A-B`, `A-BxS` (every S-th frame, S > 0; A > B counts down) and
/// comma lists of them, `1-10,20,30-40x2`; negative frames allowed. In the order given, repeats
/// removed; at most 1,000,000 frames. Throws std::invalid_argument naming the offending text
/// ("invalid frame range '1-x' (expected N, A-B or A-BxS with S > 0)").
MORPHOX_API std::vector<int> parse_frames(std::string_view spec);

/// One of `count` contiguous chunks of a frame list (1 ≤ index ≤ count): farm tasks that render
/// a list between them.
struct FrameChunk {
  int index = 1;
  int count = 1;
};

/// `K/N` (1 ≤ K ≤ N). Throws std::invalid_argument naming the text.
MORPHOX_API FrameChunk parse_chunk(std::string_view text);

/// The chunk of this process's Slurm array task, from SLURM_ARRAY_TASK_ID and
/// SLURM_ARRAY_TASK_COUNT, or SLURM_ARRAY_TASK_MIN / _MAX (and _STEP) when the count is absent:
/// the task's position in the array, (ID − MIN) / STEP + 1, is the chunk index, so
/// `--array=0-3` and `--array=1-4` both make 4 chunks. Throws std::invalid_argument when the
/// variables are missing or describe a sparse array.
MORPHOX_API FrameChunk slurm_array_chunk();

/// The frames of `chunk` within `frames`: the list is cut, in its order, into `chunk.count`
/// contiguous runs whose lengths differ by at most one (the longer runs first). With more
/// chunks than frames, the last chunks are empty. Concatenating chunks 1..N gives `frames`.
MORPHOX_API std::vector<int> chunk_frames(const std::vector<int>& frames, FrameChunk chunk);

/// The output path of `frame` for `pattern`: each run of k `#` becomes the frame number
/// zero-padded to k digits (`-0005` for −5), `%0Nd` / `%d` likewise, `%%` a `%`.
MORPHOX_API std::string frame_path(const std::string& pattern, int frame);

/// True when `pattern` holds a frame number placeholder (`#`, `%d` or `%0Nd`), as a pattern
/// for more than one frame must.
MORPHOX_API bool has_frame_placeholder(const std::string& pattern);

}  // namespace morphox
