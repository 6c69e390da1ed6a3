#pragma once
/// PNG files through libpng, written and read as OpenImageIO 2.4's PNG plugin does (the same
/// chunks, the same zlib settings, the same tags on reading), for the direct path of
/// direct_io.h. Failures throw ImageIoError naming the file.

#include <atomic>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "morphox/settings.h"

namespace morphox {

/// Interleaved samples as stored, and the colour space OIIO's reader reports for the file.
struct PngPixels {
  int width = 0;
  int height = 0;
  int channels = 0;   ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palettes and tRNS expanded)
  int bit_depth = 8;  ///< 8 or 16 (1, 2 and 4 are expanded to 8)
  /// width × height × channels samples as OIIO converts them to float: v · (1 / (2^depth − 1)).
  std::vector<float> samples;
  /// "sRGB" (an sRGB chunk, or no tag), "linear" (gAMA 1), "GammaX.Y" (another gAMA,
  /// formatted %.2g), or the value of a `oiio:ColorSpace` text chunk, which overrides.
  std::string colour_space;
};

/// Reads `path`. The size in its header is checked against check_source_size (image_limits.h)
/// before any pixel memory is allocated. Decoded a row at a time: once `cancel`
/// (core/cancel.h) is set, Cancelled is thrown within a few dozen rows.
PngPixels read_png(const std::string& path, const std::atomic<bool>* cancel = nullptr);

/// The same, keeping only the alpha samples (channels 1; 1 everywhere for a file without
/// alpha), the values read_png gives them. A non-interlaced file is read a row at a time, so
/// that besides the alpha plane only a row of samples is held; an interlaced one is held
/// whole while it is read, as by read_png.
PngPixels read_png_alpha(const std::string& path, const std::atomic<bool>* cancel = nullptr);

/// read_png and read_png_alpha of a PNG in a stream, from its current position to its end
/// (what the path forms read; the fuzz target tools/fuzz/fuzz_png.cpp gives them bytes).
/// `name` is the file's name in messages.
PngPixels read_png(std::istream& in, const std::string& name,
                   const std::atomic<bool>* cancel = nullptr);
PngPixels read_png_alpha(std::istream& in, const std::string& name,
                         const std::atomic<bool>* cancel = nullptr);

/// What write_png stores beside the pixels: OIIO's tEXt chunks in OIIO's order.
struct PngTextChunk {
  std::string key;
  std::string text;
};

/// Writes interleaved RGBA rows (8-bit, or 16-bit in native byte order) to `path` with OIIO's
/// chunks for an sRGB image: gAMA/sRGB/cHRM, oFFs 0,0, tIME from `date_time`
/// ("YYYY:MM:DD hh:mm:ss"), then `texts`. `compression` must be a PNG compression. Encoded a
/// row at a time: once `cancel` is set, Cancelled is thrown within a few dozen rows (the
/// caller removes what was written).
void write_png(const std::string& path, int width, int height, int bit_depth, const void* pixels,
               const Compression& compression, const std::string& date_time,
               const std::vector<PngTextChunk>& texts, const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
