#include "renderer/image/exr_file.h"

#include <Iex.h>
#include <IlmThreadPool.h>
#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputPart.h>
#include <ImfMultiPartInputFile.h>
#include <ImfOutputFile.h>
#include <ImfPartType.h>
#include <ImfRationalAttribute.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include <Imath/half.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <vector>

#include "core/cancel.h"
#include "core/output_format.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_limits.h"

namespace morphox {
namespace {

// An OStream over a FILE* that remembers the first failure, so that an error OpenEXR meets
// while closing (and swallows) still fails the write.
class CheckedOutputStream : public Imf::OStream {
 public:
  CheckedOutputStream(const std::string& path, std::FILE* file)
      : Imf::OStream(path.c_str()), file_(file) {}

  void write(const char c[], int n) override {
    if (std::fwrite(c, 1, std::size_t(n), file_) != std::size_t(n)) fail();
  }
  std::uint64_t tellp() override { return std::uint64_t(::ftello(file_)); }
  void seekp(std::uint64_t pos) override {
    if (::fseeko(file_, off_t(pos), SEEK_SET) != 0) fail();
  }
  // errno of the first failure; 0 if none.
  int error() const { return error_; }

 private:
  [[noreturn]] void fail() {
    if (error_ == 0) error_ = errno ? errno : EIO;
    throw Iex::ErrnoExc(std::string(fileName()) + ": " + std::strerror(error_));
  }
  std::FILE* file_;
  int error_ = 0;
};

Imf::Compression imf_compression(ExrCompression c) {
  switch (c) {
    case ExrCompression::none:
      return Imf::NO_COMPRESSION;
    case ExrCompression::rle:
      return Imf::RLE_COMPRESSION;
    case ExrCompression::zips:
      return Imf::ZIPS_COMPRESSION;
    case ExrCompression::zip:
      return Imf::ZIP_COMPRESSION;
    case ExrCompression::piz:
      return Imf::PIZ_COMPRESSION;
    case ExrCompression::pxr24:
      return Imf::PXR24_COMPRESSION;
    case ExrCompression::b44:
      return Imf::B44_COMPRESSION;
    case ExrCompression::b44a:
      return Imf::B44A_COMPRESSION;
    case ExrCompression::dwaa:
      return Imf::DWAA_COMPRESSION;
    case ExrCompression::dwab:
      return Imf::DWAB_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

// OpenEXR compresses on its global pool, sized when a file opens (as OIIO's `exr_threads`);
// 0 = on the calling thread. Resized only when the count changes.
void use_global_threads(int threads) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const int wanted = threads > 1 ? threads : 0;
  if (Imf::globalThreadCount() != wanted) Imf::setGlobalThreadCount(wanted);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// OpenEXR's input from a std::istream, positions counted from where the stream stood when
// this was made, failing as OpenEXR's own file stream (Imf::StdIFStream) fails.
class StdInputStream : public Imf::IStream {
 public:
  StdInputStream(std::istream& in, const std::string& name)
      : Imf::IStream(name.c_str()), in_(in), start_(in.tellg()) {}

  bool read(char c[], int n) override {
    if (!in_) throw Iex::InputExc("Unexpected end of file.");
    in_.read(c, n);
    if (in_.gcount() < n) {
      throw Iex::InputExc("Early end of file: read " + std::to_string(in_.gcount()) + " out of " +
                          std::to_string(n) + " requested bytes.");
    }
    return true;
  }
  std::uint64_t tellg() override { return std::uint64_t(in_.tellg() - start_); }
  void seekg(std::uint64_t pos) override {
    // Offsets come from the file: one past what a stream can address is a failed seek, not an
    // overflow.
    if (pos > std::uint64_t(std::numeric_limits<std::streamoff>::max() - start_)) {
      throw Iex::InputExc("File input failed.");
    }
    if (!in_.seekg(start_ + std::streamoff(pos))) throw Iex::InputExc("File input failed.");
  }
  void clear() override { in_.clear(); }

 private:
  std::istream& in_;
  std::streamoff start_;
};

}  // namespace

void write_exr(const std::string& path, const ExrWriteHeader& h,
               std::span<const ExrChannel> channels, const std::atomic<bool>* cancel) {
  Imf::Header header(h.width, h.height);
  if (h.x != 0 || h.y != 0) {
    const Imath::Box2i window(Imath::V2i(h.x, h.y),
                              Imath::V2i(h.x + h.width - 1, h.y + h.height - 1));
    header.dataWindow() = window;
    header.displayWindow() = window;
  }
  header.compression() = imf_compression(h.compression.exr);
  if (exr_compression_has_level(h.compression.exr)) {
    // The attribute, as OIIO writes it, and the header field OpenEXR 3.1's compressor reads.
    header.insert("dwaCompressionLevel", Imf::FloatAttribute(float(h.compression.level)));
    header.dwaCompressionLevel() = float(h.compression.level);
  }
  header.insert("Software", Imf::StringAttribute(h.software));
  header.insert("capDate", Imf::StringAttribute(h.date_time));
  header.insert("framesPerSecond", Imf::RationalAttribute(Imf::Rational(
                                       h.fps.numerator, unsigned(h.fps.denominator))));
  // Frames are linear in the sRGB / Rec. 709 primaries with a D65 white (the source is
  // linearised into them), which OpenEXR's default chromaticities are; saying so lets
  // colour-managed readers (Nuke, Resolve, OCIO's file rules) interpret them without a guess.
  Imf::addChromaticities(header, Imf::Chromaticities());
  for (const HeaderAttribute& a : h.attributes) {
    if (a.name.empty() || header.find(a.name) != header.end()) {
      throw ImageIoError(path + ": header attribute '" + a.name + "' is not free to set");
    }
    header.insert(a.name, Imf::StringAttribute(a.value));
  }
  Imf::FrameBuffer frame;
  const std::size_t row = std::size_t(h.width), pixels = row * std::size_t(h.height);
  // OpenEXR addresses slices by data-window coordinates: Slice::Make places the first value
  // at the window's origin.
  const Imath::Box2i window = header.dataWindow();
  // OpenEXR converts types when reading only: half channels are converted here (Imath's
  // round-to-nearest-even, as OIIO converts them), one plane each.
  std::vector<std::vector<Imath::half>> planes;
  for (const ExrChannel& c : channels) {
    header.channels().insert(c.name, Imf::Channel(c.half ? Imf::HALF : Imf::FLOAT));
    if (c.half) {
      throw_if_cancelled(cancel);
      std::vector<Imath::half>& plane = planes.emplace_back(pixels);
      for (std::size_t i = 0; i < pixels; ++i) plane[i] = Imath::half(c.values[i * c.stride]);
      frame.insert(c.name, Imf::Slice::Make(Imf::HALF, plane.data(), window, sizeof(Imath::half),
                                            sizeof(Imath::half) * row));
    } else {
      frame.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values, window, sizeof(float) * c.stride,
                                            sizeof(float) * c.stride * row));
    }
  }
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) throw ImageIoError("cannot create '" + path + "': " + std::strerror(errno));
  CheckedOutputStream stream(path, file.get());
  try {
    use_global_threads(h.threads);
    Imf::OutputFile out(stream, header, Imf::globalThreadCount());
    out.setFrameBuffer(frame);
    for (int y = 0; y < h.height; y += kExrRowsPerPoll) {
      throw_if_cancelled(cancel);
      out.writePixels(std::min(kExrRowsPerPoll, h.height - y));
    }
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    throw ImageIoError("cannot write '" + path +
                       "': " + (stream.error() ? std::strerror(stream.error()) : e.what()));
  }
  if (stream.error()) {  // met while OpenEXR wrote the offset table on closing
    throw ImageIoError("cannot write '" + path + "': " + std::strerror(stream.error()));
  }
  errno = 0;
  if (std::fclose(file.release()) != 0) {
    throw ImageIoError("cannot write '" + path + "': " + std::strerror(errno ? errno : EIO));
  }
}

namespace {

// Reads a linear EXR whose layout the direct path takes (read_exr) into `base`, each pixel
// `stride` floats apart: R, G, B, A at offsets 0-3 (a lone Y at 0), or with `alpha_only`
// only A at offset 0 (1 where the file has none). `allocate(width, height)` gives `base`
// once the size is known. False for a layout left to OIIO.
template <typename Allocate>
bool read_exr_into(std::istream& in, const std::string& path, bool alpha_only, std::size_t stride,
                   Allocate&& allocate, bool& grey, const std::atomic<bool>* cancel) {
  // The size from our own header reader first: OpenEXR allocates its offset table from the
  // data window before reading a pixel.
  const std::istream::pos_type start = in.tellg();
  if (start == std::istream::pos_type(-1)) return false;  // cannot seek: left to OIIO
  const std::optional<ImageSize> size = read_header_size(in, path);
  if (!size) return false;  // malformed: OIIO says how, in its words
  if (const std::string problem = source_size_error(size->width, size->height); !problem.empty()) {
    throw ImageIoError(path + ": " + problem);
  }
  in.clear();
  in.seekg(start);
  try {
    // One reader over the stream, at most 1 thread (the global pool's) decoding its chunks.
    StdInputStream stream(in, path);
    Imf::MultiPartInputFile parts(stream, 1);
    if (parts.parts() != 1) return false;
    const Imf::Header& header = parts.header(0);
    if (header.hasType() && Imf::isDeepData(header.type())) return false;
    if (header.find("oiio:ColorSpace") != header.end()) return false;
    const Imf::ChannelList& list = header.channels();
    auto usable = [&](const char* name) {
      const Imf::Channel* c = list.findChannel(name);
      return c && (c->type == Imf::HALF || c->type == Imf::FLOAT) && c->xSampling == 1 &&
             c->ySampling == 1;
    };
    // OIIO moves R, G, B, A to the front and takes A as alpha; with RGB and no A it would
    // take a fourth channel as alpha, and a lone Y is grey. Other layouts are left to it.
    int count = 0;
    for (auto it = list.begin(); it != list.end(); ++it) ++count;
    const bool rgb = usable("R") && usable("G") && usable("B");
    const bool alpha = usable("A");
    grey = count == 1 && usable("Y");
    if (!((rgb && (alpha || count == 3)) || grey)) return false;

    const Imath::Box2i window = header.dataWindow();
    const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
    float* base = allocate(width, height);
    const std::size_t xs = stride * sizeof(float), ys = xs * std::size_t(width);
    Imf::FrameBuffer frame;
    auto slice = [&](int offset, double fill = 0.0) {
      return Imf::Slice::Make(Imf::FLOAT, base + offset, window, xs, ys, 1, 1, fill);
    };
    if (alpha_only) {
      frame.insert("A", slice(0, 1.0));  // absent from the file: filled with 1
    } else {
      if (grey) {
        frame.insert("Y", slice(0));
      } else {
        frame.insert("R", slice(0));
        frame.insert("G", slice(1));
        frame.insert("B", slice(2));
      }
      frame.insert("A", slice(3, 1.0));
    }
    Imf::InputPart part(parts, 0);
    part.setFrameBuffer(frame);
    for (int y = window.min.y; y <= window.max.y; y += kExrRowsPerPoll) {
      throw_if_cancelled(cancel);
      part.readPixels(y, std::min(window.max.y, y + kExrRowsPerPoll - 1));
    }
    return true;
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    throw ImageIoError(path + ": not a readable OpenEXR file (" + e.what() + ")");
  }
}

}  // namespace

std::optional<Image> read_exr(std::istream& in, const std::string& path,
                              const std::atomic<bool>* cancel) {
  Image image;
  bool grey = false;
  const bool read = read_exr_into(
      in, path, false, 4,
      [&](int width, int height) {
        image = Image::uninitialised(width, height);
        return image.pixels().data();
      },
      grey, cancel);
  if (!read) return std::nullopt;
  if (grey) {
    for (std::size_t i = 0; i < image.pixels().size(); i += 4) {
      image.pixels()[i + 1] = image.pixels()[i + 2] = image.pixels()[i];
    }
  }
  return image;
}

std::optional<AlphaPlane> read_exr_alpha(std::istream& in, const std::string& path,
                                         const std::atomic<bool>* cancel) {
  AlphaPlane plane;
  bool grey = false;
  const bool read = read_exr_into(
      in, path, true, 1,
      [&](int width, int height) {
        plane.width = width;
        plane.height = height;
        plane.alpha.resize(std::size_t(width) * std::size_t(height));
        return plane.alpha.data();
      },
      grey, cancel);
  if (!read) return std::nullopt;
  return plane;
}

// A file that cannot be opened is left to OIIO, which says why.
std::optional<Image> read_exr(const std::string& path, const std::atomic<bool>* cancel) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return read_exr(in, path, cancel);
}

std::optional<AlphaPlane> read_exr_alpha(const std::string& path, const std::atomic<bool>* cancel) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return read_exr_alpha(in, path, cancel);
}

}  // namespace morphox
