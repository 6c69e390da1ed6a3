#include "renderer/image/image_header.h"

#include <array>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <utility>

#include "renderer/image/layered_image.h"

namespace morphox {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};
constexpr std::array<unsigned char, 4> kExrMagic = {0x76, 0x2f, 0x31, 0x01};

std::uint32_t big_endian32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
         std::uint32_t(p[3]);
}

std::int32_t little_endian32(const unsigned char* p) {
  return std::int32_t(std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                      std::uint32_t(p[3]) << 24);
}

bool read_bytes(std::istream& in, unsigned char* out, std::size_t n) {
  return bool(in.read(reinterpret_cast<char*>(out), std::streamsize(n)));
}

// PNG: the signature, then IHDR first, whose data starts with width and height (big-endian,
// 1 … 2^31 − 1).
std::optional<ImageSize> png_size(std::istream& in) {
  unsigned char chunk[16];
  if (!read_bytes(in, chunk, sizeof chunk)) return std::nullopt;
  if (big_endian32(chunk) != 13 || std::memcmp(chunk + 4, "IHDR", 4) != 0) return std::nullopt;
  const std::uint32_t width = big_endian32(chunk + 8), height = big_endian32(chunk + 12);
  if (width == 0 || height == 0 || width > INT_MAX || height > INT_MAX) return std::nullopt;
  return ImageSize{int(width), int(height)};
}

// A NUL-terminated attribute name or type (at most 255 characters with long names).
bool read_name(std::istream& in, std::string& out) {
  out.clear();
  for (int i = 0; i < 256; ++i) {
    const int c = in.get();
    if (c == EOF) return false;
    if (c == 0) return true;
    out.push_back(char(c));
  }
  return false;
}

// The value sizes of OpenEXR 3.1's attribute types that have one: OpenEXR reads that many
// bytes whatever size the file gives, so a file giving another is read by OpenEXR from other
// places than by the walk below.
std::optional<std::int32_t> fixed_value_size(const std::string& type) {
  static constexpr std::pair<const char*, std::int32_t> kSizes[] = {{"box2i", 16},
                                                                    {"box2f", 16},
                                                                    {"chromaticities", 32},
                                                                    {"compression", 1},
                                                                    {"deepImageState", 1},
                                                                    {"double", 8},
                                                                    {"envmap", 1},
                                                                    {"float", 4},
                                                                    {"int", 4},
                                                                    {"keycode", 28},
                                                                    {"lineOrder", 1},
                                                                    {"m33f", 36},
                                                                    {"m33d", 72},
                                                                    {"m44f", 64},
                                                                    {"m44d", 128},
                                                                    {"rational", 8},
                                                                    {"tiledesc", 9},
                                                                    {"timecode", 8},
                                                                    {"v2i", 8},
                                                                    {"v2f", 8},
                                                                    {"v2d", 16},
                                                                    {"v3i", 12},
                                                                    {"v3f", 12},
                                                                    {"v3d", 24}};
  for (const auto& [name, size] : kSizes) {
    if (type == name) return size;
  }
  return std::nullopt;
}

// Reads a value of `size` bytes whose structure OpenEXR walks rather than taking its size
// (a channel list: entries of a name and 16 bytes up to an empty name; a string vector:
// entries of a length and that many bytes), false unless that structure fills it exactly.
bool walk_structured_value(std::istream& in, const std::string& type, std::int32_t size) {
  std::int64_t left = size;
  if (type == "chlist") {
    std::string channel;
    while (true) {
      if (!read_name(in, channel)) return false;
      left -= std::int64_t(channel.size()) + 1;
      if (channel.empty()) return left == 0;
      unsigned char rest[16];
      if (left < 16 || !read_bytes(in, rest, sizeof rest)) return false;
      left -= 16;
    }
  }
  // stringvector
  while (left > 0) {
    unsigned char length_bytes[4];
    if (left < 4 || !read_bytes(in, length_bytes, 4)) return false;
    const std::int32_t length = little_endian32(length_bytes);
    left -= 4;
    if (length < 0 || length > left || !in.seekg(length, std::ios::cur)) return false;
    left -= length;
  }
  return true;
}

// `text` from a file, for a message: bytes outside printable ASCII as \xNN.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += c;
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned(static_cast<unsigned char>(c)));
      out += escaped;
    }
  }
  return out;
}

// One part's OpenEXR header: attributes (name, type, little-endian size, value) up to an empty
// name. `window` gets each dataWindow box2i (xMin, yMin, xMax, yMax; inclusive) as the walk
// passes it, so that a window given twice is the last, as OpenEXR keeps it. Every attribute is
// checked: its value within the stream (`end`, when known), of its type's size or structure.
// Those are what make OpenEXR (in the direct reader and in OIIO) read the header as this walk
// does and allocate no more for a value than the file holds: it allocates, and for strings
// zeroes, the size a value claims before reading it (a 1 KB file whose Software string claimed
// 2 GB cost 2.2 GB and 9 s). False for a header cut short or malformed, with `problem` set for
// those failing the checks (said here, not left to OIIO).
bool walk_header(std::istream& in, std::optional<std::streamoff> end, int& attributes_left,
                 std::optional<ImageSize>& window, std::string& problem) {
  std::string name, type;
  for (; attributes_left > 0; --attributes_left) {
    if (!read_name(in, name)) return false;
    if (name.empty()) return true;
    unsigned char size_bytes[4];
    if (!read_name(in, type) || !read_bytes(in, size_bytes, 4)) return false;
    const std::int32_t size = little_endian32(size_bytes);
    const std::string attribute =
        "its header's attribute '" + printable(name) + "' (" + printable(type) + ")";
    if (size < 0) {
      problem = attribute + " has a negative size, " + std::to_string(size);
      return false;
    }
    // Also what a file cut inside its header looks like.
    if (end && size > *end - std::streamoff(in.tellg())) {
      problem = attribute + " claims " + std::to_string(size) + " bytes, more than the file holds";
      return false;
    }
    if (const std::optional<std::int32_t> fixed = fixed_value_size(type); fixed && size != *fixed) {
      problem =
          attribute + " has " + std::to_string(size) + " bytes, not " + std::to_string(*fixed);
      return false;
    }
    // OpenEXR reads size / 4 floats of a float vector.
    if (type == "floatvector" && size % 4 != 0) {
      problem = attribute + " has " + std::to_string(size) + " bytes, not a multiple of 4";
      return false;
    }
    if (name == "dataWindow") {
      unsigned char box[16];
      if (type != "box2i" || !read_bytes(in, box, 16)) return false;
      const std::int64_t width = std::int64_t(little_endian32(box + 8)) - little_endian32(box) + 1;
      const std::int64_t height =
          std::int64_t(little_endian32(box + 12)) - little_endian32(box + 4) + 1;
      if (width <= 0 || height <= 0 || width > INT_MAX || height > INT_MAX) return false;
      window = ImageSize{int(width), int(height)};
    } else if (type == "chlist" || type == "stringvector") {
      if (!walk_structured_value(in, type, size)) {
        problem = attribute + " does not fill its " + std::to_string(size) + " bytes";
        return false;
      }
    } else if (!in.seekg(size, std::ios::cur)) {
      return false;
    }
  }
  return false;
}

// OpenEXR: magic, version and flags, then the first part's header (walk_header), whose last
// dataWindow is the size, as OIIO reports it. A multi-part file (flag bit 12) has more headers,
// up to an empty one, which OpenEXR reads as well: they are walked and checked too.
std::optional<ImageSize> exr_size(std::istream& in, std::string& problem) {
  unsigned char version[4];
  if (!read_bytes(in, version, sizeof version) || version[0] != 2) return std::nullopt;
  // Where the stream ends, when it can tell (a file or a buffer).
  std::optional<std::streamoff> end;
  if (const std::streampos here = in.tellg(); here != std::streampos(-1)) {
    if (in.seekg(0, std::ios::end)) end = std::streamoff(in.tellg());
    in.clear();
    in.seekg(here);
  }
  int attributes_left = 100000;
  std::optional<ImageSize> window;
  if (!walk_header(in, end, attributes_left, window, problem)) return std::nullopt;
  if ((version[1] & 0x10) != 0) {
    std::optional<ImageSize> other_window;
    while (true) {
      const int next = in.peek();
      if (next == EOF) return std::nullopt;
      if (next == 0) break;  // the empty header ending the list
      if (!walk_header(in, end, attributes_left, other_window, problem)) return std::nullopt;
    }
  }
  return window;
}

}  // namespace

std::optional<ImageSize> read_header_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return read_header_size(in, path);
}

std::optional<ImageSize> read_header_size(const std::string& path, const std::string& layer) {
  if (layer.empty()) return read_header_size(path);
  try {
    return read_layer_size(path, layer);
  } catch (const ImageIoError&) {
    return std::nullopt;
  }
}

std::optional<ImageSize> read_header_size(std::istream& in, const std::string& name) {
  unsigned char magic[8] = {};
  if (!read_bytes(in, magic, 4)) return std::nullopt;
  if (std::memcmp(magic, kExrMagic.data(), 4) == 0) {
    std::string problem;
    const std::optional<ImageSize> size = exr_size(in, problem);
    if (!problem.empty())
      throw ImageIoError(name + ": not a readable OpenEXR file (" + problem + ")");
    return size;
  }
  if (!read_bytes(in, magic + 4, 4)) return std::nullopt;
  if (std::memcmp(magic, kPngSignature.data(), 8) == 0) return png_size(in);
  return std::nullopt;
}

}  // namespace morphox
