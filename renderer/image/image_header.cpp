#include "renderer/image/image_header.h"

#include <array>
#include <climits>
#include <cstdint>
#include <cstring>
#include <fstream>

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

// OpenEXR: magic, version and flags, then the first part's header: attributes (name, type,
// little-endian size, value) up to an empty name. The size is the dataWindow box2i
// (xMin, yMin, xMax, yMax; inclusive), as OIIO reports it.
std::optional<ImageSize> exr_size(std::istream& in) {
  unsigned char version[4];
  if (!read_bytes(in, version, sizeof version) || version[0] != 2) return std::nullopt;
  std::string name, type;
  for (int attributes = 0; attributes < 100000; ++attributes) {
    if (!read_name(in, name) || name.empty()) return std::nullopt;
    unsigned char size_bytes[4];
    if (!read_name(in, type) || !read_bytes(in, size_bytes, 4)) return std::nullopt;
    const std::int32_t size = little_endian32(size_bytes);
    if (size < 0) return std::nullopt;
    if (name == "dataWindow") {
      unsigned char box[16];
      if (type != "box2i" || size != 16 || !read_bytes(in, box, 16)) return std::nullopt;
      const std::int64_t width = std::int64_t(little_endian32(box + 8)) - little_endian32(box) + 1;
      const std::int64_t height =
          std::int64_t(little_endian32(box + 12)) - little_endian32(box + 4) + 1;
      if (width <= 0 || height <= 0 || width > INT_MAX || height > INT_MAX) return std::nullopt;
      return ImageSize{int(width), int(height)};
    }
    if (!in.seekg(size, std::ios::cur)) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<ImageSize> read_header_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return read_header_size(in);
}

std::optional<ImageSize> read_header_size(const std::string& path, const std::string& layer) {
  if (layer.empty()) return read_header_size(path);
  try {
    return read_layer_size(path, layer);
  } catch (const ImageIoError&) {
    return std::nullopt;
  }
}

std::optional<ImageSize> read_header_size(std::istream& in) {
  unsigned char magic[8] = {};
  if (!read_bytes(in, magic, 4)) return std::nullopt;
  if (std::memcmp(magic, kExrMagic.data(), 4) == 0) return exr_size(in);
  if (!read_bytes(in, magic + 4, 4)) return std::nullopt;
  if (std::memcmp(magic, kPngSignature.data(), 8) == 0) return png_size(in);
  return std::nullopt;
}

}  // namespace morphox
