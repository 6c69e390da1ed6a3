// libFuzzer target: PNG files through the direct reader (direct_io.h: read_source_image and
// read_source_alpha over png_file.cpp and libpng; see direct_read.h for what is checked). libpng
// refuses a chunk whose CRC is wrong, which almost every mutation makes it: each input is read
// as it is and, when some chunk's CRC is wrong, again with every CRC recomputed, so that the
// mutations reach the chunks' contents.

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "tools/fuzz/direct_read.h"

namespace {

std::uint32_t big_endian32(const std::string& s, std::size_t at) {
  return std::uint32_t(std::uint8_t(s[at])) << 24 | std::uint32_t(std::uint8_t(s[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(s[at + 2])) << 8 | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Recomputes the CRC of every whole chunk after the signature; true if one changed.
bool fix_crcs(std::string& png) {
  bool changed = false;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = big_endian32(png, at);
    if (length > png.size() - at - 12) break;
    const auto* body = reinterpret_cast<const Bytef*>(png.data() + at + 4);
    const std::uint32_t crc = std::uint32_t(crc32(0, body, uInt(length) + 4));
    const std::size_t crc_at = at + 8 + length;
    if (big_endian32(png, crc_at) != crc) {
      for (int i = 0; i < 4; ++i) png[crc_at + std::size_t(i)] = char(crc >> (24 - 8 * i));
      changed = true;
    }
    at = crc_at + 4;
  }
  return changed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  morphox::fuzz::read_directly(bytes);
  if (fix_crcs(bytes)) morphox::fuzz::read_directly(bytes);
  return 0;
}
