#include "renderer/image/gif_timing.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace morphox {

std::vector<int> gif_frame_delays(int count, Rational fps) {
  if (fps.numerator <= 0 || fps.denominator <= 0) {
    throw std::invalid_argument("gif_frame_delays: the frame rate must be positive");
  }
  std::vector<int> delays;
  delays.reserve(std::size_t(std::max(0, count)));
  const std::int64_t num = fps.numerator, den = fps.denominator;
  std::int64_t shown = 0;  // centiseconds the frames so far last
  for (std::int64_t k = 1; k <= count; ++k) {
    // round(100 k den / num), halves up, in integers: the same delays on every machine.
    const std::int64_t end = (200 * k * den + num) / (2 * num);
    const std::int64_t delay = std::max<std::int64_t>(kMinGifDelay, end - shown);
    delays.push_back(int(std::min<std::int64_t>(delay, 65535)));
    shown += delays.back();
  }
  return delays;
}

namespace {

// Walks a GIF's blocks (GIF89a, §17-§27), calling `control(offset)` with the offset of each
// Graphic Control Extension's delay field and `image()` at each image descriptor.
class GifWalker {
 public:
  explicit GifWalker(const std::vector<std::uint8_t>& gif) : gif_(gif) {}

  template <typename OnControl, typename OnImage>
  std::string walk(OnControl&& control, OnImage&& image) {
    if (gif_.size() < 13 || !std::equal(gif_.begin(), gif_.begin() + 3, "GIF")) {
      return "not a GIF file";
    }
    at_ = 13;  // header (6) and logical screen descriptor (7)
    if (!skip_colour_table(gif_[10])) return truncated();
    while (at_ < gif_.size()) {
      const std::uint8_t introducer = gif_[at_++];
      if (introducer == 0x3B) return "";  // trailer
      if (introducer == 0x21) {           // extension
        if (at_ >= gif_.size()) return truncated();
        const std::uint8_t label = gif_[at_++];
        if (label == 0xF9) {  // graphic control: size 4, packed, delay (2, LSB first), …
          if (at_ + 6 > gif_.size() || gif_[at_] != 4) return "a malformed graphic control block";
          control(at_ + 2);
        }
        if (!skip_sub_blocks()) return truncated();
      } else if (introducer == 0x2C) {  // image descriptor: 9 bytes, the last packed
        if (at_ + 10 > gif_.size()) return truncated();
        const std::uint8_t packed = gif_[at_ + 8];
        at_ += 9;
        if (!skip_colour_table(packed)) return truncated();
        ++at_;  // LZW minimum code size
        if (!skip_sub_blocks()) return truncated();
        if (std::string problem = image(); !problem.empty()) return problem;
      } else {
        return "an unknown block (byte " + std::to_string(int(introducer)) + ")";
      }
    }
    return truncated();
  }

 private:
  static std::string truncated() { return "the file is truncated"; }

  bool skip_colour_table(std::uint8_t packed) {
    if (packed & 0x80) at_ += 3 * (std::size_t(2) << (packed & 7));
    return at_ <= gif_.size();
  }
  bool skip_sub_blocks() {
    while (at_ < gif_.size()) {
      const std::size_t size = gif_[at_++];
      if (size == 0) return true;
      at_ += size;
    }
    return false;
  }

  const std::vector<std::uint8_t>& gif_;
  std::size_t at_ = 0;
};

}  // namespace

std::string set_gif_frame_delays(std::vector<std::uint8_t>& gif, std::span<const int> delays) {
  std::vector<std::size_t> fields;  // delay field of each image, in order
  std::size_t pending = 0;          // the last control block not yet claimed by an image
  bool have_pending = false;
  const std::string problem = GifWalker(gif).walk(
      [&](std::size_t field) {
        pending = field;
        have_pending = true;
      },
      [&]() -> std::string {
        if (!have_pending) return "a frame without a graphic control block";
        fields.push_back(pending);
        have_pending = false;
        return "";
      });
  if (!problem.empty()) return problem;
  if (fields.size() != delays.size()) {
    return "the file has " + std::to_string(fields.size()) + " frame(s), expected " +
           std::to_string(delays.size());
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const int d = std::clamp(delays[i], 0, 65535);
    gif[fields[i]] = std::uint8_t(d & 0xFF);
    gif[fields[i] + 1] = std::uint8_t(d >> 8);
  }
  return "";
}

std::string set_gif_file_delays(const std::string& path, std::span<const int> delays) {
  std::vector<std::uint8_t> gif;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "cannot read it back";
    gif.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) return "cannot read it back";
  }
  if (std::string problem = set_gif_frame_delays(gif, delays); !problem.empty()) return problem;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(gif.data()), std::streamsize(gif.size()));
  out.close();
  return out ? "" : "cannot rewrite its frame delays";
}

}  // namespace morphox
