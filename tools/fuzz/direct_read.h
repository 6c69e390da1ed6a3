#pragma once
// What fuzz_png and fuzz_exr do with each input: read it as a source image and as a source
// alpha plane through the direct reader (renderer/image/direct_io.h over png_file.cpp and
// exr_file.cpp), as `render` and `cage` read images. A bad file must end in ImageIoError or in
// "left to OIIO" (nothing), never in a crash, a sanitizer report or another exception; what
// is read must be consistent: the size within the limits and the header reader's (when it
// gives one), and the alpha plane the image's alpha, bit for bit.
//
// Inputs that claim more than fuzzing can give are skipped, or AddressSanitizer's costs would
// pass for the reader's: it poisons the shadow of every large block when it is allocated and
// freed, so that a header claiming 16384 x 16384 pixels, which the reader allocates untouched
// before finding the data short (0.02 s without sanitizers), takes seconds, and so does an EXR
// claiming tiles of 2 x 825 M pixels on a 5 x 3 image, for which OpenEXR allocates its
// decompression buffers untouched (0.05 s). An input of a fuzzer's size (4 KB, some 4 MB once
// inflated) holds no more than about a million pixels: skipped are headers claiming more than
// kMaxFuzzPixels, and EXRs whose chunk of lines or tile would take more than
// kMaxFuzzChunkBytes.

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfMultiPartInputFile.h>
#include <ImfStdIO.h>
#include <ImfTileDescription.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <optional>
#include <sstream>
#include <string>

#include "renderer/image/direct_io.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_limits.h"

namespace morphox::fuzz {

inline constexpr std::int64_t kMaxFuzzPixels = std::int64_t(1) << 20;
inline constexpr std::uint64_t kMaxFuzzChunkBytes = std::uint64_t(16) << 20;

/// The bytes of one chunk (a block of scanlines, or a tile) of the EXR's first part, of all its
/// channels, as OpenEXR sizes its buffers; 0 for what OpenEXR cannot open. Only for a header
/// read_header_size accepts, which OpenEXR reads without allocating more than the file holds.
inline std::uint64_t exr_chunk_bytes(const std::string& bytes) {
  try {
    Imf::StdISStream stream;
    stream.str(bytes);
    Imf::MultiPartInputFile file(stream, 0);
    const Imf::Header& header = file.header(0);
    std::uint64_t pixel_bytes = 0;
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
      pixel_bytes += c.channel().type == Imf::HALF ? 2 : 4;
    }
    if (header.hasTileDescription()) {
      const Imf::TileDescription& tile = header.tileDescription();
      return std::uint64_t(tile.xSize) * tile.ySize * pixel_bytes;
    }
    const Imath::Box2i& window = header.dataWindow();
    const std::uint64_t width = std::uint64_t(std::int64_t(window.max.x) - window.min.x + 1);
    std::uint64_t lines = 1;
    switch (header.compression()) {
      case Imf::ZIP_COMPRESSION:
      case Imf::PXR24_COMPRESSION:
        lines = 16;
        break;
      case Imf::PIZ_COMPRESSION:
      case Imf::B44_COMPRESSION:
      case Imf::B44A_COMPRESSION:
      case Imf::DWAA_COMPRESSION:
        lines = 32;
        break;
      case Imf::DWAB_COMPRESSION:
        lines = 256;
        break;
      default:
        break;
    }
    return width * lines * pixel_bytes;
  } catch (const std::exception&) {
    return 0;
  }
}

enum class Outcome { read, left_to_oiio, refused };

template <typename Read>
Outcome attempt(Read&& read) {
  try {
    return read() ? Outcome::read : Outcome::left_to_oiio;
  } catch (const ImageIoError&) {
    return Outcome::refused;
  }
}

inline void read_directly(const std::string& bytes) {
  std::optional<ImageSize> header;
  try {
    std::istringstream in(bytes);
    header = read_header_size(in, "<fuzz>");
  } catch (const ImageIoError&) {  // refused: so are the reads below
  }
  if (header && std::int64_t(header->width) * header->height > kMaxFuzzPixels) return;
  if (header && bytes.starts_with("\x76\x2f\x31\x01") &&
      exr_chunk_bytes(bytes) > kMaxFuzzChunkBytes) {
    return;
  }
  std::optional<Image> image;
  std::optional<AlphaPlane> alpha;
  const Outcome image_outcome = attempt([&] {
    std::istringstream in(bytes);
    image = direct_io::read_source_image(in, "<fuzz>", "");
    return image.has_value();
  });
  const Outcome alpha_outcome = attempt([&] {
    std::istringstream in(bytes);
    alpha = direct_io::read_source_alpha(in, "<fuzz>", "");
    return alpha.has_value();
  });
  // The alpha plane is read from the same files, failing where the image fails.
  if (image_outcome != alpha_outcome) __builtin_trap();
  if (!image) return;
  const int width = image->width(), height = image->height();
  if (!source_size_error(width, height).empty()) __builtin_trap();
  // `check` sizes sources by the header reader: a size it gives must be the pixels read. (It may
  // give none where libpng still reads the file, e.g. for an unknown chunk before IHDR: then
  // `check` asks OIIO.)
  if (header && (header->width != width || header->height != height)) __builtin_trap();
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  if (image->pixels().size() != pixels * 4) __builtin_trap();
  if (alpha->width != width || alpha->height != height || alpha->alpha.size() != pixels) {
    __builtin_trap();
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    if (std::memcmp(&alpha->alpha[i], &image->pixels()[4 * i + 3], sizeof(float)) != 0) {
      __builtin_trap();
    }
  }
}

}  // namespace morphox::fuzz
