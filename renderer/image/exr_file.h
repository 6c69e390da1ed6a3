#pragma once
/// OpenEXR files through the OpenEXR library, written with the header OpenImageIO 2.4's EXR
/// plugin writes for morphox's frames and read for the channel layouts whose meaning needs no
/// interpretation, for the direct path of direct_io.h. Failures throw ImageIoError naming the
/// file.

#include <atomic>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "morphox/settings.h"
#include "renderer/image/image_io.h"

namespace morphox {

/// One channel to write: `values` are read at values[(y · width + x) · stride].
struct ExrChannel {
  std::string name;
  bool half = false;  ///< stored as half (converted with round-to-nearest-even), else float
  const float* values = nullptr;
  std::size_t stride = 1;
};

struct ExrWriteHeader {
  int width = 0;
  int height = 0;
  /// The data (and display) window's origin; the window is width × height from it.
  int x = 0;
  int y = 0;
  Compression compression;  ///< an EXR compression
  Rational fps;
  std::string software;
  std::string date_time;  ///< "YYYY:MM:DD hh:mm:ss", stored as `capDate`
  int threads = 1;        ///< > 1: OpenEXR's global pool compresses with that many threads
  /// More string attributes (refused if one names an attribute this header sets itself).
  std::span<const HeaderAttribute> attributes;
};

/// Writes a single-part scanline file. Every write is checked, including the offset table
/// OpenEXR writes when the file is closed (its destructor would swallow that error). Written
/// (and read, below) in bands of kExrRowsPerPoll rows, whole chunks of every compression, so
/// the bytes do not depend on it: once `cancel` (core/cancel.h) is set, Cancelled is thrown
/// after the band in progress (the caller removes what was written).
void write_exr(const std::string& path, const ExrWriteHeader& header,
               std::span<const ExrChannel> channels, const std::atomic<bool>* cancel = nullptr);

/// Rows per band: a multiple of the scanlines per chunk of every compression (1, 16, 32, 256).
inline constexpr int kExrRowsPerPoll = 256;

/// A linear EXR as premultiplied RGBA (grey copied to RGB, missing alpha = 1), the data window
/// being the image (as OIIO reads it). Nothing if the file is an EXR this reader leaves to
/// OIIO: other channel layouts (layers only, chroma, subsampled, integer), deep or multi-part
/// files, or a header naming its own colour space.
std::optional<Image> read_exr(const std::string& path, const std::atomic<bool>* cancel = nullptr);

/// read_exr's alpha alone (1 where the file has no A), the same values, for the same files.
std::optional<AlphaPlane> read_exr_alpha(const std::string& path,
                                         const std::atomic<bool>* cancel = nullptr);

/// read_exr and read_exr_alpha of an EXR in a seekable stream, from its current position to
/// its end (what the path forms read; the fuzz target tools/fuzz/fuzz_exr.cpp gives them
/// bytes). `name` is the file's name in messages.
std::optional<Image> read_exr(std::istream& in, const std::string& name,
                             const std::atomic<bool>* cancel = nullptr);
std::optional<AlphaPlane> read_exr_alpha(std::istream& in, const std::string& name,
                                         const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
