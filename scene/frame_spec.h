#pragma once
/// Frame lists: `N`, `A-B`, `A-BxS`, comma lists (`1-10,20,30-40x2`); negative frames allowed.

#include <optional>
#include <string>
#include <vector>

namespace morphox {

struct FrameSpecResult {
  std::vector<int> frames;  ///< in the order given, duplicates removed
  std::string error;        ///< empty on success; otherwise names the offending text
  bool ok() const { return error.empty(); }
};

FrameSpecResult parse_frame_spec(const std::string& spec);

/// Expands an output pattern for one frame: each run of k `#` becomes the frame number
/// zero-padded to k digits; `%0Nd` / `%d` are accepted too.
std::string expand_frame_pattern(const std::string& pattern, int frame);

/// True when the pattern contains a frame placeholder (`#` or `%d`, `%0Nd`).
bool has_frame_placeholder(const std::string& pattern);

}  // namespace morphox
