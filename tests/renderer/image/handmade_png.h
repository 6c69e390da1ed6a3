#pragma once
// PNG files written byte by byte, for layouts and faults no encoder produces (palettes, low
// bit depths, tRNS, headers claiming absurd sizes).

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace morphox::testing {

inline std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

/// One chunk: length, type, data, CRC.
inline std::string png_chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  const auto crc =
      std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())));
  return be32(std::uint32_t(data.size())) + body + be32(crc);
}

/// A PNG of `rows` (each starting with its filter byte, zlib-compressed into one IDAT) with
/// the chunks `before_idat` after IHDR; interlace 1: `rows` are Adam7 passes (adam7_rows).
inline std::string handmade_png(std::uint32_t width, std::uint32_t height, int depth,
                                int colour_type, const std::string& before_idat,
                                const std::string& rows, int interlace = 0) {
  std::vector<Bytef> packed(compressBound(uLong(rows.size())));
  uLongf size = packed.size();
  compress(packed.data(), &size, reinterpret_cast<const Bytef*>(rows.data()), rows.size());
  const std::string ihdr = be32(width) + be32(height) + char(depth) + char(colour_type) +
                           std::string(2, '\0') + char(interlace);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + before_idat +
         png_chunk("IDAT", std::string(reinterpret_cast<char*>(packed.data()), size)) +
         png_chunk("IEND", "");
}

/// The seven Adam7 passes of an image of whole-byte pixels (`pixel_bytes` each, rows of
/// width·pixel_bytes in `pixels`), each pass row with filter byte 0, empty passes left out.
inline std::string adam7_rows(int width, int height, int pixel_bytes, const std::string& pixels) {
  static constexpr int x0[7] = {0, 4, 0, 2, 0, 1, 0}, dx[7] = {8, 8, 4, 4, 2, 2, 1};
  static constexpr int y0[7] = {0, 0, 4, 0, 2, 0, 1}, dy[7] = {8, 8, 8, 4, 4, 2, 2};
  std::string rows;
  for (int pass = 0; pass < 7; ++pass) {
    if (x0[pass] >= width) continue;
    for (int y = y0[pass]; y < height; y += dy[pass]) {
      rows += '\0';
      for (int x = x0[pass]; x < width; x += dx[pass]) {
        rows += pixels.substr(std::size_t(y * width + x) * pixel_bytes, pixel_bytes);
      }
    }
  }
  return rows;
}

}  // namespace morphox::testing
