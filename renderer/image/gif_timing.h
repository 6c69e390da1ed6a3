#pragma once
/// GIF frame timing. A GIF gives each frame a delay in whole 1/100 s (its Graphic Control
/// Extension), and OpenImageIO 2.4 writes one delay for every frame, ⌊100 / fps⌋ (so 24 fps
/// would play at 25). write_animated_gif therefore rewrites each frame's delay in the written
/// file with gif_frame_delays, so the animation keeps the scene's rate over the sequence.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "morphox/settings.h"

namespace morphox {

/// Viewers (browsers among them) show a delay under 2/100 s as 1/10 s, so no delay is shorter.
inline constexpr int kMinGifDelay = 2;

/// Delays in 1/100 s for `count` frames at `fps`, by error diffusion: frame k ends at k/fps
/// rounded to the nearest 1/100 s (halves up), so the delays take the two values around
/// 100/fps (4 and 5 at 24 fps) and the first k frames last k/fps within 1/200 s. Above 50 fps
/// every delay is kMinGifDelay (the GIF plays at 50 fps). `fps` must be positive.
std::vector<int> gif_frame_delays(int count, Rational fps);

/// Sets the delay of each frame of the GIF file held in `gif` to `delays` (one per image in
/// the file, in order), walking the file's blocks (GIF89a). Returns an empty string, or what
/// is wrong with the file (not a GIF, truncated, a frame without a Graphic Control Extension,
/// another number of frames); `gif` is unchanged then.
std::string set_gif_frame_delays(std::vector<std::uint8_t>& gif, std::span<const int> delays);

/// set_gif_frame_delays on the file at `path`, rewritten in place. Returns an empty string or
/// the problem (including a failed read or write).
std::string set_gif_file_delays(const std::string& path, std::span<const int> delays);

}  // namespace morphox
