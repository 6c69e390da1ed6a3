#include "renderer/image/direct_io.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/cancel.h"
#include "core/output_format.h"
#include "renderer/image/display_encoding.h"
#include "renderer/image/exr_file.h"
#include "renderer/image/frame_file.h"
#include "renderer/image/png_file.h"
#include "renderer/image/transfer_function.h"

// Each step mirrors image_io.cpp's OIIO calls (read as float with unassociated alpha kept,
// expand to RGBA, colorconvert the colour channels, premultiply), so that the two paths agree
// value for value; tests/renderer/image/direct_io_test.cpp compares them.

namespace morphox::direct_io {
namespace {

constexpr const char* kSoftware = "morphox " MORPHOX_VERSION;
// A fixed stamp, as the OIIO module writes: reruns are byte-identical.
constexpr const char* kDateTime = "2000:01:01 00:00:00";

enum class FileKind { png, exr, other };

std::ifstream open_source(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    // Said here, with the system's reason, rather than by loading OIIO just to be told.
    const int reason = errno;
    throw ImageIoError("cannot open '" + path +
                       "': " + (reason ? std::strerror(reason) : "cannot be opened"));
  }
  return in;
}

// The kind by the first bytes; the stream is left where it was.
FileKind sniff(std::istream& in) {
  const std::istream::pos_type start = in.tellg();
  std::array<unsigned char, 8> magic{};
  const bool whole = bool(in.read(reinterpret_cast<char*>(magic.data()), 8));
  in.clear();
  in.seekg(start);
  // Shorter than any PNG or EXR: OIIO's reader reports it.
  if (!whole) return FileKind::other;
  if (std::memcmp(magic.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return FileKind::png;
  if (std::memcmp(magic.data(), "\x76\x2f\x31\x01", 4) == 0) return FileKind::exr;
  return FileKind::other;
}

bool ocio_configured() {
  const char* ocio = std::getenv("OCIO");
  return ocio && *ocio;
}

// Whether a PNG read from colour space `requested` can go the direct path at all.
bool png_direct(const std::string& requested) {
  // With $OCIO set, OIIO resolves even "sRGB" through that config: leave it to the module.
  const bool requested_linear =
      !requested.empty() && builtin_transfer_function(requested) &&
      builtin_transfer_function(requested)->kind == TransferFunction::Kind::linear;
  if (ocio_configured() && !requested_linear) return false;
  return requested.empty() || builtin_transfer_function(requested).has_value();
}

// The transfer function of a PNG read from `requested`, nothing for a text chunk naming an
// OpenColorIO space (left to the module).
std::optional<TransferFunction> png_transfer(const PngPixels& png, const std::string& requested) {
  return builtin_transfer_function(requested.empty() ? png.colour_space : requested);
}

// Whether an EXR read from colour space `requested` can go the direct path: an EXR is
// linear, and converting from another space needs OIIO's unpremultiplying transform.
bool exr_direct(const std::string& requested) {
  if (requested.empty()) return true;
  const std::optional<TransferFunction> t = builtin_transfer_function(requested);
  return t && t->kind == TransferFunction::Kind::linear;
}

// The PNG's samples as read_source_image gives them; nothing for a text chunk naming an
// OpenColorIO space.
std::optional<Image> png_source(const PngPixels& png, const std::string& requested,
                                const std::atomic<bool>* cancel) {
  const std::optional<TransferFunction> transfer = png_transfer(png, requested);
  if (!transfer) return std::nullopt;
  const int n = png.channels;
  const bool grey = n <= 2;
  const int alpha = (n == 2 || n == 4) ? n - 1 : -1;
  Image image = Image::uninitialised(png.width, png.height);
  const std::size_t pixels = std::size_t(png.width) * std::size_t(png.height);
  // Linearising costs a power per sample: polled per few rows' worth of pixels.
  constexpr std::size_t kPixelsPerPoll = std::size_t(1) << 16;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (i % kPixelsPerPoll == 0) throw_if_cancelled(cancel);
    const float* s = png.samples.data() + i * std::size_t(n);
    float* d = image.pixels().data() + 4 * i;
    d[0] = s[0];
    d[1] = s[grey ? 0 : 1];
    d[2] = s[grey ? 0 : 2];
    d[3] = alpha >= 0 ? s[alpha] : 1.0f;
    if (transfer->kind != TransferFunction::Kind::linear) {
      for (int c = 0; c < 3; ++c) d[c] = to_linear(*transfer, d[c]);
    }
    // OIIO's premult: colour × alpha, skipped where alpha is 1.
    if (d[3] != 1.0f) {
      for (int c = 0; c < 3; ++c) d[c] *= d[3];
    }
  }
  return image;
}

std::optional<Image> read_png_source(std::istream& in, const std::string& path,
                                     const std::string& requested,
                                     const std::atomic<bool>* cancel) {
  if (!png_direct(requested)) return std::nullopt;
  return png_source(read_png(in, path, cancel), requested, cancel);
}

// The alpha plane of a PNG read for `requested`, nothing when the module must convert it.
std::optional<AlphaPlane> png_alpha(PngPixels png, const std::string& requested) {
  if (!png_transfer(png, requested)) return std::nullopt;
  return AlphaPlane{png.width, png.height, std::move(png.samples)};
}

std::optional<Image> read_exr_source(std::istream& in, const std::string& path,
                                     const std::string& requested,
                                     const std::atomic<bool>* cancel) {
  if (!exr_direct(requested)) return std::nullopt;
  return read_exr(in, path, cancel);
}

// write_png / write_exr into the staged output for `path` (a temp file beside it, or a stream
// itself for the sequential PNG encoder), committed unless cancelled.
template <typename Write>
bool write_staged(const std::string& path, bool sequential, const std::atomic<bool>* cancel,
                  Write&& write) {
  StagedOutput output(path, sequential);
  check_frame_output(output);
  const std::string& temp = output.write_path();
  try {
    write(temp);
  } catch (const Cancelled&) {  // the encoder polls `cancel`: the frame is not written
    output.abandon();
    return false;
  } catch (const ImageIoError& e) {
    output.abandon();
    // Name the frame's path rather than the temp file's, which is gone.
    std::string reason = e.what();
    const std::string prefix = "cannot write '" + temp + "': ";
    if (reason.starts_with(prefix)) reason.erase(0, prefix.size());
    throw ImageIoError("cannot write '" + path + "': " + reason);
  }
  return finish_frame_file(output, cancel);
}

void write_png_frame(const std::string& temp, const Image& image, const FrameWriteSettings& s,
                     const Compression& compression, const std::atomic<bool>* cancel) {
  if (image.pixels().size() != std::size_t(image.width()) * std::size_t(image.height()) * 4) {
    throw ImageIoError(temp + ": the RGBA frame does not match its size");
  }
  if (s.depth == OutputDepth::uint16) {
    const std::vector<std::uint16_t> pixels = to_display_srgb16(image, cancel);
    // The OIIO module's colour conversion tags the image before its own attributes are set.
    write_png(temp, image.width(), image.height(), 16, pixels.data(), compression, kDateTime,
              {{"oiio:ColorSpace", "sRGB"}, {"Software", kSoftware}}, cancel);
  } else {
    const std::vector<std::uint8_t> pixels = to_display_srgb8(image);
    write_png(temp, image.width(), image.height(), 8, pixels.data(), compression, kDateTime,
              {{"Software", kSoftware}, {"oiio:ColorSpace", "sRGB"}}, cancel);
  }
}

void write_exr_frame(const std::string& temp, const Image& image, const FrameWriteSettings& s,
                     const Compression& compression, std::span<const DataLayer> layers,
                     std::span<const HeaderAttribute> attributes, const std::atomic<bool>* cancel) {
  const std::size_t pixels = std::size_t(image.width()) * std::size_t(image.height());
  const bool rgba = !image.pixels().empty();
  if (rgba && image.pixels().size() != pixels * 4) {
    throw ImageIoError(temp + ": the RGBA frame does not match its size");
  }
  std::vector<ExrChannel> channels;
  if (rgba) {
    // RGBA at the requested depth (half unless float).
    const bool half = s.depth != OutputDepth::float32;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) channels.push_back({names[c], half, image.pixels().data() + c, 4});
  }
  for (const DataLayer& layer : layers) {
    if (layer.values.size() != pixels * layer.channels.size()) {
      throw ImageIoError(temp + ": data layer '" + layer.layer + "' does not match the frame size");
    }
    for (std::size_t c = 0; c < layer.channels.size(); ++c) {
      // Data always float: half would move a normalised st coordinate by up to 2^-11 of the
      // image (about 1 px at 2K). Colour as the RGBA.
      const bool half = layer.colour && s.depth != OutputDepth::float32;
      channels.push_back({layer.layer + "." + layer.channels[c], half, layer.values.data() + c,
                          layer.channels.size()});
    }
  }
  if (channels.empty()) throw ImageIoError(temp + ": nothing to write");
  ExrWriteHeader header;
  header.width = image.width();
  header.height = image.height();
  header.x = s.origin_x;
  header.y = s.origin_y;
  header.compression = compression;
  header.fps = s.fps;
  header.software = kSoftware;
  header.date_time = kDateTime;
  header.threads = s.encoder_threads;
  header.attributes = attributes;
  write_exr(temp, header, channels, cancel);
}

}  // namespace

std::optional<Image> read_source_image(std::istream& in, const std::string& path,
                                       const std::string& colour_space,
                                       const std::atomic<bool>* cancel) {
  switch (sniff(in)) {
    case FileKind::png:
      return read_png_source(in, path, colour_space, cancel);
    case FileKind::exr:
      return read_exr_source(in, path, colour_space, cancel);
    case FileKind::other:
      break;
  }
  return std::nullopt;
}

std::optional<AlphaPlane> read_source_alpha(std::istream& in, const std::string& path,
                                            const std::string& colour_space,
                                            const std::atomic<bool>* cancel) {
  switch (sniff(in)) {
    case FileKind::png:
      if (!png_direct(colour_space)) return std::nullopt;
      return png_alpha(read_png_alpha(in, path, cancel), colour_space);
    case FileKind::exr:
      if (!exr_direct(colour_space)) return std::nullopt;
      return read_exr_alpha(in, path, cancel);
    case FileKind::other:
      break;
  }
  return std::nullopt;
}

std::optional<Image> read_source_image(const std::string& path, const std::string& colour_space,
                                       const std::atomic<bool>* cancel) {
  std::ifstream in = open_source(path);
  return read_source_image(in, path, colour_space, cancel);
}

std::optional<AlphaPlane> read_source_alpha(const std::string& path,
                                            const std::string& colour_space,
                                            const std::atomic<bool>* cancel) {
  std::ifstream in = open_source(path);
  return read_source_alpha(in, path, colour_space, cancel);
}

std::optional<Image> read_png_bytes_source(std::string_view bytes, const std::string& name,
                                           const std::string& colour_space,
                                           const std::atomic<bool>* cancel) {
  if (!png_direct(colour_space)) return std::nullopt;
  std::istringstream in{std::string(bytes)};
  return png_source(read_png(in, name, cancel), colour_space, cancel);
}

std::optional<AlphaPlane> read_png_bytes_alpha(std::string_view bytes, const std::string& name,
                                               const std::string& colour_space,
                                               const std::atomic<bool>* cancel) {
  if (!png_direct(colour_space)) return std::nullopt;
  std::istringstream in{std::string(bytes)};
  return png_alpha(read_png_alpha(in, name, cancel), colour_space);
}

bool knows_colour_space(const std::string& name) {
  return !ocio_configured() && builtin_transfer_function(name).has_value();
}

bool writes(const std::string& path) {
  const std::string ext = output_extension(path);
  return ext == ".png" || ext == ".exr";
}

bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel, std::span<const DataLayer> layers,
                 std::span<const HeaderAttribute> attributes) {
  const std::string ext = output_extension(path);
  const bool exr = ext == ".exr";
  if (!layers.empty() && !exr) {
    throw ImageIoError(path + ": data passes need an .exr output, not '" + ext + "'");
  }
  if (!attributes.empty() && !exr) {
    throw ImageIoError(path + ": header attributes need an .exr output, not '" + ext + "'");
  }
  const std::optional<Compression> compression = compression_for_output(path, settings.compression);
  if (!compression) throw ImageIoError(path + ": no compression for '" + ext + "'");
  // libpng writes front to back; OpenEXR seeks back to its offset table.
  return write_staged(path, /*sequential=*/!exr, cancel, [&](const std::string& temp) {
    if (exr) {
      write_exr_frame(temp, image, settings, *compression, layers, attributes, cancel);
    } else {
      write_png_frame(temp, image, settings, *compression, cancel);
    }
  });
}

}  // namespace morphox::direct_io
