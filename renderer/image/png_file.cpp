#include "renderer/image/png_file.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>

#include "core/cancel.h"
#include "core/memory_policy.h"
#include "morphox/detail/default_init_allocator.h"
#include "morphox/settings.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_io.h"
#include "renderer/image/image_limits.h"

// libpng reports errors by longjmp to the setjmp of the function calling it. Each function
// that calls libpng below therefore holds only trivially destructible locals between its
// setjmp and its last libpng call; C++ objects live in the caller.

namespace morphox {
namespace {

struct PngError {
  char message[256] = {};
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message ? message : "error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // as OIIO: libpng's warnings are not shown

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// The header and the transforms OIIO's reader asks for (expand palettes, low bit depths and
// tRNS; 16-bit samples in native byte order). False on a libpng error.
bool read_info(png_structp png, png_infop info, png_uint_32& width, png_uint_32& height,
               int& channels, int& bit_depth, int& interlace) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_set_expand(png);
  png_set_swap(png);  // PNG is big-endian; x86 and ARM are little-endian
  interlace = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  int colour_type = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &colour_type, nullptr, nullptr, nullptr);
  channels = png_get_channels(png, info);
  return true;
}

// The colour space OIIO 2.4's reader reports: sRGB chunk, else gAMA, else sRGB; a
// `oiio:ColorSpace` text chunk (read after them) overrides either.
bool read_colour_space(png_structp png, png_infop info, char* out, std::size_t size) {
  if (setjmp(png_jmpbuf(png))) return false;
  int intent = 0;
  double gamma = 0.0;
  if (png_get_sRGB(png, info, &intent)) {
    std::snprintf(out, size, "sRGB");
  } else if (png_get_gAMA(png, info, &gamma)) {
    const float g = float(1.0 / gamma);
    if (gamma == 1.0) {
      std::snprintf(out, size, "linear");
    } else {
      std::snprintf(out, size, "Gamma%.2g", double(g));
    }
  } else {
    std::snprintf(out, size, "sRGB");
  }
  png_textp text = nullptr;
  const int count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < count; ++i) {
    if (std::strcmp(text[i].key, "oiio:ColorSpace") == 0)
      std::snprintf(out, size, "%s", text[i].text);
  }
  return true;
}

// libpng's input: a stream and, when the stream can tell, how many bytes it has left.
struct PngInput {
  std::istream* in;
  std::optional<std::uint64_t> left;
};

std::optional<std::uint64_t> stream_left(std::istream& in) {
  const std::istream::pos_type here = in.tellg();
  if (here == std::istream::pos_type(-1) || !in.seekg(0, std::ios::end)) {
    in.clear();
    return std::nullopt;
  }
  const std::istream::pos_type end = in.tellg();
  in.seekg(here);
  return std::uint64_t(end - here);
}

// libpng's input from a std::istream, failing as its stdio reader does, and refusing a chunk
// that claims more bytes than the file has left: libpng allocates and zeroes a buffer of the
// claimed length for the chunks it keeps (text, ICC profile, Exif, unknown ones) before reading
// them, and Debian's build applies no limit to it (a 310-byte file claiming a 771 MB tEXt
// chunk cost 760 MB and 2.8 s).
void read_stream(png_structp png, png_bytep data, std::size_t length) {
  auto* input = static_cast<PngInput*>(png_get_io_ptr(png));
  if (!input->in->read(reinterpret_cast<char*>(data), std::streamsize(length))) {
    png_error(png, "Read Error");
  }
  if (!input->left) return;
  *input->left -= std::min<std::uint64_t>(*input->left, length);
  // libpng reads a chunk's length and type in one call: then its data and CRC must follow.
  if ((png_get_io_state(png) & PNG_IO_CHUNK_HDR) != 0 && length == 8) {
    const std::uint64_t claimed = std::uint64_t(data[0]) << 24 | std::uint64_t(data[1]) << 16 |
                                  std::uint64_t(data[2]) << 8 | std::uint64_t(data[3]);
    if (claimed + 4 > *input->left) png_error(png, "a chunk runs past the end of the file");
  }
}

// Rows decoded or encoded between two polls of the cancellation flag: milliseconds even for
// 16-bit rows 16384 pixels wide.
constexpr png_uint_32 kRowsPerPoll = 32;

// png_read_image, a row at a time over each of the `passes` (7 for an interlaced file), as
// libpng's own loop does, polling `cancel`: false on a libpng error, true with `cancelled` set
// when it stopped for the flag.
bool read_rows(png_structp png, png_infop info, png_bytep* rows, png_uint_32 height, int passes,
               const std::atomic<bool>* cancel, bool& cancelled) {
  if (setjmp(png_jmpbuf(png))) return false;
  for (int pass = 0; pass < passes; ++pass) {
    for (png_uint_32 y = 0; y < height; ++y) {
      if (y % kRowsPerPoll == 0 && is_cancelled(cancel)) {
        cancelled = true;
        return true;
      }
      png_read_row(png, rows[y], nullptr);
    }
  }
  png_read_end(png, info);
  return true;
}

// One row of a non-interlaced image (the next), for reading a row at a time.
bool read_one_row(png_structp png, png_bytep row) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_row(png, row, nullptr);
  return true;
}

bool read_end(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_end(png, info);
  return true;
}

struct WriteParams {
  int width, height, bit_depth;
  int level, filter, strategy;
  png_time time;
  png_text* texts;
  int text_count;
};

bool write_all(png_structp png, png_infop info, std::FILE* file, const WriteParams& p,
               png_bytep* rows, const std::atomic<bool>* cancel, bool& cancelled) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(p.width), png_uint_32(p.height), p.bit_depth,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_compression_strategy(png, p.strategy);
  png_set_compression_level(png, p.level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, p.filter);
  png_time time = p.time;
  png_set_tIME(png, info, &time);
  if (p.text_count > 0) png_set_text(png, info, p.texts, p.text_count);
  png_write_info(png, info);
  if (p.bit_depth == 16) png_set_swap(png);
  // png_write_image's loop (one pass: not interlaced), polling `cancel`.
  for (int y = 0; y < p.height; ++y) {
    if (png_uint_32(y) % kRowsPerPoll == 0 && is_cancelled(cancel)) {
      cancelled = true;
      return true;
    }
    png_write_row(png, rows[y]);
  }
  png_write_end(png, nullptr);
  return true;
}

int zlib_strategy(ZlibStrategy s) {
  switch (s) {
    case ZlibStrategy::standard:
      return Z_DEFAULT_STRATEGY;
    case ZlibStrategy::filtered:
      return Z_FILTERED;
    case ZlibStrategy::huffman:
      return Z_HUFFMAN_ONLY;
    case ZlibStrategy::rle:
      return Z_RLE;
    case ZlibStrategy::fixed:
      return Z_FIXED;
  }
  return Z_DEFAULT_STRATEGY;
}

int png_filter(PngFilter f) {
  switch (f) {
    case PngFilter::none:
      return PNG_FILTER_NONE;
    case PngFilter::sub:
      return PNG_FILTER_SUB;
    case PngFilter::up:
      return PNG_FILTER_UP;
    case PngFilter::average:
      return PNG_FILTER_AVG;
    case PngFilter::paeth:
      return PNG_FILTER_PAETH;
    case PngFilter::adaptive:
      return PNG_ALL_FILTERS;
  }
  return PNG_ALL_FILTERS;
}

// read_png, or with `alpha_only` only the alpha samples (channels 1; all 1 when the file has
// no alpha), a row at a time for a non-interlaced file so that no more than a row of the
// other samples is ever held.
PngPixels read_png_samples(std::istream& in, const std::string& path, bool alpha_only,
                           const std::atomic<bool>* cancel) {
  // The claimed size first, in our words: libpng refuses sides over 1,000,000 itself, but only
  // as "Invalid IHDR data".
  const std::istream::pos_type start = in.tellg();
  if (const std::optional<ImageSize> size = read_header_size(in, path)) {
    if (const std::string problem = source_size_error(size->width, size->height);
        !problem.empty()) {
      throw ImageIoError(path + ": " + problem);
    }
  }
  in.clear();
  in.seekg(start);
  PngError error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageIoError(path + ": cannot set up libpng");
  }
  struct Destroy {
    png_structp& png;
    png_infop& info;
    ~Destroy() { png_destroy_read_struct(&png, &info, nullptr); }
  } destroy{png, info};
  auto fail = [&](const char* doing) {
    return ImageIoError(path + ": not a readable PNG file (" + doing + ": " + error.message + ")");
  };
  PngInput input{&in, stream_left(in)};
  png_set_read_fn(png, &input, read_stream);
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0, interlace = 0;
  if (!read_info(png, info, width, height, channels, bit_depth, interlace)) {
    throw fail("reading its header");
  }
  if (const std::string problem = source_size_error(width, height); !problem.empty()) {
    throw ImageIoError(path + ": " + problem);
  }
  char colour_space[64] = {};
  if (!read_colour_space(png, info, colour_space, sizeof colour_space)) throw fail("reading tags");
  const std::size_t row_samples = std::size_t(width) * std::size_t(channels);
  const std::size_t sample_bytes = bit_depth == 16 ? 2 : 1;
  const float scale = bit_depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
  // Samples as OIIO converts them: v · (1 / (2^depth − 1)).
  auto convert = [&](const unsigned char* bytes, std::size_t i) {
    if (bit_depth == 16) {
      std::uint16_t v;
      std::memcpy(&v, bytes + 2 * i, 2);
      return float(v) * scale;
    }
    return float(bytes[i]) * scale;
  };
  PngPixels out;
  out.width = int(width);
  out.height = int(height);
  out.channels = alpha_only ? 1 : channels;
  out.bit_depth = bit_depth;
  out.colour_space = colour_space;
  // Without an alpha channel every alpha is 1; the pixels are still read, so that a damaged
  // file fails as it does when read whole.
  const bool has_alpha = channels == 2 || channels == 4;
  auto alpha_at = [&](const unsigned char* row_bytes, std::size_t i) {
    return has_alpha ? convert(row_bytes, i * std::size_t(channels) + std::size_t(channels) - 1)
                     : 1.0f;
  };
  const bool by_row = alpha_only && interlace == 1;
  // Not zeroed: libpng writes every byte before a read succeeds (a failed read throws), so
  // that a file whose header claims far more pixels than it holds touches no more memory than
  // the rows it has (a zeroed buffer cost a 90-byte file 150 MB and 0.9 s; up to 2 GiB at the
  // size limit), and an 8K image costs no pass over hundreds of megabytes between two polls of
  // `cancel`.
  std::vector<unsigned char, detail::DefaultInitAllocator<unsigned char>> bytes(
      row_samples * sample_bytes * (by_row ? 1 : height));
  if (by_row) {
    // Appended row by row into storage advised for huge pages: no zeroing, few page faults.
    out.samples.reserve(std::size_t(width) * height);
    advise_huge_pages(out.samples.data(), std::size_t(width) * height * sizeof(float));
    std::vector<float> alpha(width);
    for (png_uint_32 y = 0; y < height; ++y) {
      if (y % kRowsPerPoll == 0) throw_if_cancelled(cancel);
      if (!read_one_row(png, bytes.data())) throw fail("reading its pixels");
      for (png_uint_32 x = 0; x < width; ++x) alpha[x] = alpha_at(bytes.data(), x);
      out.samples.insert(out.samples.end(), alpha.begin(), alpha.end());
    }
    if (!read_end(png, info)) throw fail("reading its pixels");
    return out;
  }
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = bytes.data() + y * row_samples * sample_bytes;
  bool cancelled = false;
  if (!read_rows(png, info, rows.data(), height, interlace, cancel, cancelled)) {
    throw fail("reading its pixels");
  }
  if (cancelled) throw Cancelled();
  // The conversions below, a million samples at a time between polls of `cancel`.
  auto convert_all = [&](std::size_t count, auto&& convert_one) {
    constexpr std::size_t kSamplesPerPoll = std::size_t(1) << 20;
    out.samples.reserve(count);  // grown (its pages touched) a piece at a time
    for (std::size_t start = 0; start < count; start += kSamplesPerPoll) {
      throw_if_cancelled(cancel);
      const std::size_t end = std::min(count, start + kSamplesPerPoll);
      out.samples.resize(end);
      for (std::size_t i = start; i < end; ++i) out.samples[i] = convert_one(i);
    }
  };
  if (alpha_only) {
    convert_all(std::size_t(width) * height,
                [&](std::size_t i) { return alpha_at(bytes.data(), i); });
    return out;
  }
  if (bit_depth == 16) {
    const auto* s = reinterpret_cast<const std::uint16_t*>(bytes.data());
    convert_all(row_samples * height,
                [s](std::size_t i) { return float(s[i]) * (1.0f / 65535.0f); });
  } else {
    const unsigned char* b = bytes.data();
    convert_all(row_samples * height, [b](std::size_t i) { return float(b[i]) * (1.0f / 255.0f); });
  }
  return out;
}

PngPixels read_png_file(const std::string& path, bool alpha_only, const std::atomic<bool>* cancel) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageIoError("cannot open '" + path + "': " + std::strerror(errno));
  return read_png_samples(in, path, alpha_only, cancel);
}

}  // namespace

PngPixels read_png(const std::string& path, const std::atomic<bool>* cancel) {
  return read_png_file(path, false, cancel);
}

PngPixels read_png_alpha(const std::string& path, const std::atomic<bool>* cancel) {
  return read_png_file(path, true, cancel);
}

PngPixels read_png(std::istream& in, const std::string& name, const std::atomic<bool>* cancel) {
  return read_png_samples(in, name, false, cancel);
}

PngPixels read_png_alpha(std::istream& in, const std::string& name,
                         const std::atomic<bool>* cancel) {
  return read_png_samples(in, name, true, cancel);
}

void write_png(const std::string& path, int width, int height, int bit_depth, const void* pixels,
               const Compression& compression, const std::string& date_time,
               const std::vector<PngTextChunk>& texts, const std::atomic<bool>* cancel) {
  WriteParams p{};
  p.width = width;
  p.height = height;
  p.bit_depth = bit_depth;
  p.level = compression.level;
  p.filter = png_filter(compression.filter);
  p.strategy = zlib_strategy(compression.strategy);
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (std::sscanf(date_time.c_str(), "%4d:%02d:%02d %02d:%02d:%02d", &year, &month, &day, &hour,
                  &minute, &second) != 6) {
    throw ImageIoError(path + ": bad time stamp '" + date_time + "'");
  }
  p.time = png_time{png_uint_16(year), png_byte(month),  png_byte(day),
                    png_byte(hour),    png_byte(minute), png_byte(second)};
  std::vector<png_text> text(texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(texts[i].key.c_str());
    text[i].text = const_cast<char*>(texts[i].text.c_str());
  }
  p.texts = text.data();
  p.text_count = int(text.size());
  const std::size_t row_bytes = std::size_t(width) * 4 * std::size_t(bit_depth / 8);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[std::size_t(y)] = const_cast<png_bytep>(static_cast<const unsigned char*>(pixels) +
                                                 std::size_t(y) * row_bytes);
  }

  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw ImageIoError("cannot create '" + path + "': " + std::strerror(errno));
  PngError error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw ImageIoError(path + ": cannot set up libpng");
  }
  errno = 0;
  bool cancelled = false;
  const bool ok = write_all(png, info, file.get(), p, rows.data(), cancel, cancelled);
  png_destroy_write_struct(&png, &info);
  const int write_errno = errno;
  if (ok && cancelled) throw Cancelled();  // the file closes; the caller removes it
  if (!ok) {
    throw ImageIoError("cannot write '" + path +
                       "': " + (write_errno ? std::strerror(write_errno) : error.message));
  }
  // fclose flushes the last buffer: a full disk may only show here.
  errno = 0;
  if (std::fclose(file.release()) != 0) {
    throw ImageIoError("cannot write '" + path + "': " + std::strerror(errno));
  }
}

}  // namespace morphox
