// libFuzzer target: frame lists (parse_frame_spec), chunks (parse_frame_chunk, chunk_frames)
// and output patterns (expand_frame_pattern, has_frame_placeholder). The first line is the
// frame list, the second the chunk, the third the pattern.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "scene/frame_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string spec, chunk, pattern;
  std::getline(in, spec);
  std::getline(in, chunk);
  std::getline(in, pattern);

  const morphox::FrameSpecResult frames = morphox::parse_frame_spec(spec);
  const morphox::FrameChunkResult parsed = morphox::parse_frame_chunk(chunk);
  if (frames.ok() && parsed.ok()) (void)morphox::chunk_frames(frames.frames, parsed.chunk);
  (void)morphox::has_frame_placeholder(pattern);
  const int frame = frames.ok() && !frames.frames.empty() ? frames.frames.front() : 1;
  (void)morphox::expand_frame_pattern(pattern, frame);
  return 0;
}
