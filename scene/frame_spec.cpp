#include "scene/frame_spec.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace morphox {
namespace {

// A cap on the expanded list so that a typo such as `1-1000000000` fails with a message instead
// of allocating gigabytes.
constexpr std::int64_t max_frames = 1'000'000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Reads an optionally negative integer at the front of `s`; advances `s` past it.
bool read_int(std::string_view& s, int& out) {
  std::size_t digits_start = (!s.empty() && s.front() == '-') ? 1 : 0;
  std::size_t end = digits_start;
  while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
  if (end == digits_start) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + end, out);
  if (ec != std::errc() || ptr != s.data() + end) return false;
  s.remove_prefix(end);
  return true;
}

struct Range {
  int first = 0;
  int last = 0;
  int step = 1;
};

// One comma-separated item: `N`, `A-B` or `A-BxS`.
bool parse_item(std::string_view item, Range& range) {
  if (!read_int(item, range.first)) return false;
  range.last = range.first;
  range.step = 1;
  if (item.empty()) return true;
  if (item.front() != '-') return false;
  item.remove_prefix(1);
  if (!read_int(item, range.last)) return false;
  if (item.empty()) return true;
  if (item.front() != 'x') return false;
  item.remove_prefix(1);
  if (item.empty() || item.front() == '-') return false;
  if (!read_int(item, range.step) || !item.empty()) return false;
  return range.step > 0;
}

// `frames` without repeats, each at its first position, in time linear in the list (a million
// frames through std::unordered_set or a sort take over a second in the fuzzers' instrumented
// builds): a flag per frame number when the listed span is at most a few times the cap, else an
// open-addressing set, at most half full.
std::vector<int> first_occurrences(const std::vector<int>& frames) {
  std::vector<int> result;
  if (frames.empty()) return result;
  result.reserve(frames.size());
  auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
  const std::int64_t low = *lo;
  if (std::int64_t(*hi) - low < 4 * max_frames) {
    std::vector<char> seen(std::size_t(*hi - low + 1), 0);
    for (int f : frames) {
      if (!seen[std::size_t(f - low)]) result.push_back(f);
      seen[std::size_t(f - low)] = 1;
    }
    return result;
  }
  int bits = 4;
  while ((std::size_t(1) << bits) < 2 * frames.size()) ++bits;
  const std::size_t mask = (std::size_t(1) << bits) - 1;
  std::vector<int> slot(mask + 1);
  std::vector<char> used(mask + 1, 0);
  for (int f : frames) {
    // Fibonacci hashing: the product's top bits spread strided lists over the table.
    std::size_t i = (std::uint64_t(std::uint32_t(f)) * 0x9E3779B97F4A7C15ull) >> (64 - bits);
    while (used[i] && slot[i] != f) i = (i + 1) & mask;
    if (used[i]) continue;
    used[i] = 1;
    slot[i] = f;
    result.push_back(f);
  }
  return result;
}

}  // namespace

FrameSpecResult parse_frame_spec(const std::string& spec) {
  FrameSpecResult result;
  if (trim(spec).empty()) {
    result.error = "empty frame list";
    return result;
  }
  std::vector<int> listed;  // every frame as written, repeats included
  std::string_view rest = spec;
  while (true) {
    std::size_t comma = rest.find(',');
    std::string_view item = trim(rest.substr(0, comma));
    Range range;
    if (item.empty()) {
      result.error = "empty item in frame list '" + spec + "'";
      break;
    }
    if (!parse_item(item, range)) {
      result.error =
          "invalid frame range '" + std::string(item) + "' (expected N, A-B or A-BxS with S > 0)";
      break;
    }
    std::int64_t span = std::int64_t(range.last) - range.first;
    std::int64_t count = (span < 0 ? -span : span) / range.step + 1;
    if (count > max_frames || std::int64_t(listed.size()) + count > max_frames) {
      result.error = "frame range '" + std::string(item) + "' makes more than " +
                     std::to_string(max_frames) + " frames";
      break;
    }
    // A reverse range (A > B) counts down by the step.
    std::int64_t delta = span < 0 ? -range.step : range.step;
    for (std::int64_t i = 0, f = range.first; i < count; ++i, f += delta) listed.push_back(int(f));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (result.ok()) result.frames = first_occurrences(listed);
  return result;
}

namespace {

// Frame number zero-padded to `width` digits; a negative frame gets '-' before the padded
// magnitude, so `-5` with `####` is `-0005`.
std::string padded(int frame, int width) {
  std::int64_t magnitude = frame < 0 ? -std::int64_t(frame) : frame;
  std::string digits = std::to_string(magnitude);
  if (int(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  return frame < 0 ? "-" + digits : digits;
}

// Recognises `%d` or `%0Nd` at `pos`; returns its length (0 if none) and the width.
std::size_t printf_placeholder(const std::string& s, std::size_t pos, int& width) {
  if (pos >= s.size() || s[pos] != '%') return 0;
  std::size_t i = pos + 1;
  width = 0;
  if (i < s.size() && s[i] == '0') {
    ++i;
    std::size_t digits_start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (width <= 32) width = width * 10 + (s[i] - '0');  // any wider is refused below
      ++i;
    }
    if (i == digits_start || width > 32) return 0;
  }
  if (i < s.size() && s[i] == 'd') return i + 1 - pos;
  return 0;
}

}  // namespace

std::string expand_frame_pattern(const std::string& pattern, int frame) {
  std::string out;
  std::size_t i = 0;
  while (i < pattern.size()) {
    if (pattern[i] == '#') {
      std::size_t run = 0;
      while (i + run < pattern.size() && pattern[i + run] == '#') ++run;
      out += padded(frame, int(run));
      i += run;
      continue;
    }
    int width = 0;
    if (std::size_t len = printf_placeholder(pattern, i, width)) {
      out += padded(frame, width);
      i += len;
      continue;
    }
    if (pattern.compare(i, 2, "%%") == 0) {
      out += '%';
      i += 2;
      continue;
    }
    out += pattern[i++];
  }
  return out;
}

bool has_frame_placeholder(const std::string& pattern) {
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    int width = 0;
    if (pattern[i] == '#' || printf_placeholder(pattern, i, width) > 0) return true;
    if (pattern.compare(i, 2, "%%") == 0) ++i;
  }
  return false;
}

namespace {

// A whole decimal integer, optionally signed; nothing else around it.
bool parse_whole_int(std::string_view text, int& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

FrameChunkResult parse_frame_chunk(const std::string& text) {
  FrameChunkResult result;
  const std::size_t slash = text.find('/');
  int k = 0, n = 0;
  if (slash == std::string::npos || !parse_whole_int(std::string_view(text).substr(0, slash), k) ||
      !parse_whole_int(std::string_view(text).substr(slash + 1), n)) {
    result.error = "invalid chunk '" + text + "' (expected K/N, e.g. 2/8)";
  } else if (n < 1 || k < 1 || k > n) {
    result.error = "invalid chunk '" + text + "' (need 1 <= K <= N)";
  } else {
    result.chunk = {k, n};
  }
  return result;
}

FrameChunkResult frame_chunk_from_slurm(const std::function<const char*(const char*)>& getenv) {
  FrameChunkResult result;
  auto read = [&](const char* name, int& out) {
    const char* value = getenv(name);
    return value != nullptr && parse_whole_int(value, out);
  };
  int id = 0, min = 0, max = 0, count = 0, step = 1;
  if (!read("SLURM_ARRAY_TASK_ID", id)) {
    result.error = "SLURM_ARRAY_TASK_ID is not set (not running as a Slurm array task?)";
    return result;
  }
  if (!read("SLURM_ARRAY_TASK_MIN", min)) min = 0;
  if (!read("SLURM_ARRAY_TASK_STEP", step) || step < 1) step = 1;
  const bool have_count = read("SLURM_ARRAY_TASK_COUNT", count);
  if (!have_count) {
    if (!read("SLURM_ARRAY_TASK_MIN", min) || !read("SLURM_ARRAY_TASK_MAX", max)) {
      result.error =
          "SLURM_ARRAY_TASK_COUNT (or SLURM_ARRAY_TASK_MIN and _MAX) is not set; cannot tell "
          "how many chunks the array has";
      return result;
    }
    count = (max - min) / step + 1;
  }
  const int index = (id - min) / step + 1;
  if (count < 1 || index < 1 || index > count || (id - min) % step != 0) {
    result.error = "SLURM_ARRAY_TASK_ID " + std::to_string(id) + " is not a task of an array of " +
                   std::to_string(count) + " starting at " + std::to_string(min) + " with step " +
                   std::to_string(step) +
                   " (a sparse --array list such as 1,5,9 cannot be mapped to chunks; use a "
                   "range such as 1-4)";
    return result;
  }
  result.chunk = {index, count};
  return result;
}

std::vector<int> chunk_frames(const std::vector<int>& frames, FrameChunk chunk) {
  const std::int64_t total = std::int64_t(frames.size());
  const std::int64_t n = chunk.count < 1 ? 1 : chunk.count;
  const std::int64_t k = std::clamp<std::int64_t>(chunk.index, 1, n) - 1;
  // The first `total % n` chunks hold one frame more than the others.
  const std::int64_t base = total / n, extra = total % n;
  const std::int64_t begin = k * base + std::min(k, extra);
  const std::int64_t size = base + (k < extra ? 1 : 0);
  return {frames.begin() + begin, frames.begin() + begin + size};
}

// The public forms (morphox/frames.h): the same parsers, their errors thrown.

std::vector<int> parse_frames(std::string_view spec) {
  FrameSpecResult result = parse_frame_spec(std::string(spec));
  if (!result.ok()) throw std::invalid_argument(result.error);
  return std::move(result.frames);
}

FrameChunk parse_chunk(std::string_view text) {
  const FrameChunkResult result = parse_frame_chunk(std::string(text));
  if (!result.ok()) throw std::invalid_argument(result.error);
  return result.chunk;
}

FrameChunk slurm_array_chunk() {
  const FrameChunkResult result =
      frame_chunk_from_slurm([](const char* name) { return std::getenv(name); });
  if (!result.ok()) throw std::invalid_argument(result.error);
  return result.chunk;
}

std::string frame_path(const std::string& pattern, int frame) {
  return expand_frame_pattern(pattern, frame);
}

}  // namespace morphox
