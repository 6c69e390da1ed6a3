#include "renderer/image/image_io.h"

#include <OpenImageIO/color.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/output_format.h"
#include "renderer/image/display_encoding.h"
#include "renderer/image/frame_file.h"
#include "renderer/image/gif_timing.h"
#include "renderer/image/image_module.h"

// The OpenImageIO side of image_io.h, built as the module libmorphox_image_oiio.so that
// image_module.cpp loads on first use: these are the functions of its table (image_module.h).

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;

bool is_linear_space(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return n.empty() || n == "linear" || n == "scene_linear" || n == "lin_srgb" || n == "raw" ||
         n == "gamma1.0" || n == "gamma1";
}

// The colour configuration colorconvert uses by default: $OCIO's config when it is set, else
// OIIO's built-in transforms. Read once; its const methods are safe from any thread.
const OIIO::ColorConfig& colour_config() {
  static const OIIO::ColorConfig config;
  return config;
}

// The colour space of a file without a tag: integer files are display-referred sRGB, float
// files scene-linear (docs/scene-format.md, "Source colour").
std::string default_colour_space(const OIIO::ImageSpec& spec) {
  const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
  const bool floating = base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::FLOAT ||
                        base == OIIO::TypeDesc::DOUBLE;
  return floating ? "linear" : "sRGB";
}

std::string format_name_for(const std::string& ext) {
  if (ext == ".png") return "png";
  if (ext == ".exr") return "openexr";
  if (ext == ".tif" || ext == ".tiff") return "tiff";
  if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
  return "";
}

// Linear premultiplied RGBA → straight-alpha sRGB floats, in place.
void to_display_srgb(OIIO::ImageBuf& buf, const std::string& path) {
  if (!OIIO::ImageBufAlgo::unpremult(buf, buf, {}, 1) ||
      !OIIO::ImageBufAlgo::colorconvert(buf, buf, "linear", "sRGB", /*unpremult=*/false, "", "",
                                        nullptr, {}, 1)) {
    throw ImageIoError(path + ": cannot convert to sRGB: " + buf.geterror());
  }
}

// RGBA (when the image has pixels) and every layer's channels in one float buffer that `buf`
// then wraps; the returned vector owns the memory.
std::vector<float> interleave_layers(const std::string& path, const Image& image,
                                     std::span<const DataLayer> layers, OIIO::ImageBuf& buf) {
  const int width = image.width(), height = image.height();
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  const bool rgba = !image.pixels().empty();
  if (rgba && image.pixels().size() != pixels * 4) {
    throw ImageIoError(path + ": the RGBA frame does not match its size");
  }
  std::vector<std::string> names;
  if (rgba) names = {"R", "G", "B", "A"};
  for (const DataLayer& layer : layers) {
    if (layer.values.size() != pixels * layer.channels.size()) {
      throw ImageIoError(path + ": data layer '" + layer.layer + "' does not match the frame size");
    }
    for (const std::string& c : layer.channels) names.push_back(layer.layer + "." + c);
  }
  const std::size_t channels = names.size();
  if (channels == 0) throw ImageIoError(path + ": nothing to write");
  std::vector<float> data(pixels * channels);
  std::size_t first = 0;
  if (rgba) {
    for (std::size_t i = 0; i < pixels; ++i) {
      std::copy_n(image.pixels().data() + 4 * i, 4, data.data() + i * channels);
    }
    first = 4;
  }
  for (const DataLayer& layer : layers) {
    const std::size_t k = layer.channels.size();
    for (std::size_t i = 0; i < pixels; ++i) {
      std::copy_n(layer.values.data() + k * i, k, data.data() + i * channels + first);
    }
    first += k;
  }
  OIIO::ImageSpec spec(width, height, int(channels), OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = rgba ? 3 : -1;
  buf.reset(spec, data.data());
  return data;
}

}  // namespace

namespace oiio_module {

void configure_image_library() {
  static std::once_flag once;
  std::call_once(once, [] {
    // morphox parallelises over frames and tiles with TBB; OIIO's own pools would fight it.
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", -1);
  });
}

ImageSize read_image_size(const std::string& path) {
  configure_image_library();
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    std::string err = OIIO::geterror();
    throw ImageIoError(err.empty() ? "cannot open image '" + path + "'" : err);
  }
  const OIIO::ImageSpec& spec = input->spec();
  ImageSize size{spec.width, spec.height};
  input->close();
  return size;
}

std::string colour_space_error(const std::string& name) {
  if (is_linear_space(name) && !name.empty()) return "";
  if (!name.empty() && colour_config().createColorProcessor(name, "linear")) return "";
  std::string names;
  for (const std::string& n : colour_config().getColorSpaceNames()) {
    names += (names.empty() ? "" : ", ") + n;
  }
  names += std::string(names.empty() ? "" : ", ") + "GammaX.Y (e.g. Gamma2.2)";
  return "unknown colour space '" + name + "' (expected one of: " + names +
         (std::getenv("OCIO") ? "" : "; set $OCIO to use an OpenColorIO config's names") + ")";
}

Image read_source_subimage(const std::string& path, const std::string& requested_colour_space,
                           int subimage) {
  configure_image_library();
  // Keep straight alpha as stored so we linearise colour before premultiplying.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf buf(path, subimage, 0, nullptr, &config);
  buf.threads(1);
  if (!buf.read(subimage, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
    std::string err = buf.geterror();
    throw ImageIoError(err.empty() ? "cannot read image '" + path + "'" : err);
  }
  const OIIO::ImageSpec& spec = buf.spec();
  const int channels = spec.nchannels;
  if (channels < 1 || spec.width <= 0 || spec.height <= 0) {
    throw ImageIoError("image '" + path + "' has no pixels");
  }
  // OIIO 2.4's PSD reader keeps a layer's straight alpha as asked but tags only the last
  // layer so: every PSD layer (subimages 1…) is straight.
  const bool psd_layer = subimage > 0 && std::string(buf.file_format_name()) == "psd";
  const bool straight_alpha = psd_layer || spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  std::string colour_space = requested_colour_space;
  if (colour_space.empty()) colour_space = spec.get_string_attribute("oiio:ColorSpace", "");
  if (colour_space.empty()) colour_space = default_colour_space(buf.nativespec());
  int alpha = spec.alpha_channel;
  if (alpha < 0 && (channels == 2 || channels == 4)) alpha = channels - 1;

  // Expand to RGBA (grey → RGB, missing alpha = 1).
  OIIO::ImageBuf rgba;
  {
    int order[4];
    float fill[4] = {0, 0, 0, 1};
    const bool grey = channels <= 2;
    order[0] = 0;
    order[1] = grey ? 0 : 1;
    order[2] = grey ? 0 : 2;
    order[3] = alpha >= 0 ? alpha : -1;
    if (!OIIO::ImageBufAlgo::channels(rgba, buf, 4, order, fill, {}, false, 1)) {
      throw ImageIoError(path + ": " + rgba.geterror());
    }
    rgba.specmod().alpha_channel = 3;
  }
  if (!is_linear_space(colour_space)) {
    // Associated files (e.g. a non-linear EXR) must be unpremultiplied around the transform.
    if (!OIIO::ImageBufAlgo::colorconvert(rgba, rgba, colour_space, "linear",
                                          /*unpremult=*/!straight_alpha, "", "", nullptr, {}, 1)) {
      throw ImageIoError(path + ": cannot convert from colour space '" + colour_space +
                         "': " + rgba.geterror());
    }
  }
  if (straight_alpha && !OIIO::ImageBufAlgo::premult(rgba, rgba, {}, 1)) {
    throw ImageIoError(path + ": " + rgba.geterror());
  }

  Image image(spec.width, spec.height);
  OIIO::ROI roi(spec.x, spec.x + spec.width, spec.y, spec.y + spec.height, 0, 1, 0, 4);
  if (!rgba.get_pixels(roi, OIIO::TypeDesc::FLOAT, image.pixels().data())) {
    throw ImageIoError(path + ": " + rgba.geterror());
  }
  return image;
}

Image read_source_image(const std::string& path, const std::string& requested_colour_space) {
  return read_source_subimage(path, requested_colour_space, 0);
}

bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel, std::span<const DataLayer> layers) {
  configure_image_library();
  const std::string ext = output_extension(path);
  const std::string format = format_name_for(ext);
  if (format.empty()) throw ImageIoError(path + ": unsupported output format '" + ext + "'");
  const bool exr = format == "openexr";
  const bool eight_bit = !exr && settings.depth != OutputDepth::uint16;
  if (!layers.empty() && !exr) {
    throw ImageIoError(path + ": data passes need an .exr output, not '" + ext + "'");
  }

  OIIO::ImageBuf buf;
  std::vector<std::uint8_t> display8;
  std::vector<float> interleaved;
  if (!layers.empty()) {
    interleaved = interleave_layers(path, image, layers, buf);
  } else if (eight_bit) {
    // The common case (PNG sequences) goes straight from linear float to 8-bit sRGB through a
    // table, so the encoder gets bytes and no float copy of the frame is made.
    display8 = to_display_srgb8(image);
    OIIO::ImageSpec spec(image.width(), image.height(), 4, OIIO::TypeDesc::UINT8);
    buf.reset(spec, display8.data());
  } else {
    OIIO::ImageSpec spec(image.width(), image.height(), 4, OIIO::TypeDesc::FLOAT);
    // Wrap the frame's own memory: it is only read from here on (EXR) or copied (16-bit).
    buf.reset(spec, const_cast<float*>(image.pixels().data()));
    if (!exr) {
      OIIO::ImageBuf copy;
      copy.copy(buf);
      buf.swap(copy);
      to_display_srgb(buf, path);
    }
  }
  OIIO::ImageSpec& out = buf.specmod();
  if (layers.empty()) {
    out.channelnames = {"R", "G", "B", "A"};
    out.alpha_channel = 3;
  }
  out.attribute("Software", "morphox " MORPHOX_VERSION);
  // A fixed stamp: OIIO's EXR writer would otherwise stamp "now" and reruns would differ.
  out.attribute("DateTime", "2000:01:01 00:00:00");
  const std::optional<Compression> compression = compression_for_output(path, settings.compression);
  if (exr) {
    int fps[2] = {settings.fps.numerator, settings.fps.denominator};
    out.attribute("framesPerSecond", OIIO::TypeRational, fps);
    // Rec. 709 / sRGB primaries, D65 white: as the direct writer (exr_file.cpp) writes them.
    const float chromaticities[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    out.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chromaticities);
    if (compression) out.attribute("compression", compression_name(*compression));
    const OIIO::TypeDesc colour =
        settings.depth == OutputDepth::float32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
    if (layers.empty()) {
      buf.set_write_format(colour);
    } else {
      // RGBA at the requested depth, data always float: half would move a normalised st
      // coordinate by up to 2^-11 of the image (about 1 px at 2K).
      std::vector<OIIO::TypeDesc> formats(std::size_t(out.nchannels), OIIO::TypeDesc::FLOAT);
      if (!image.pixels().empty()) std::fill(formats.begin(), formats.begin() + 4, colour);
      buf.set_write_format(formats);
    }
  } else {
    out.attribute("oiio:ColorSpace", "sRGB");
    // We hand the writer straight alpha already; stop it from un-premultiplying again.
    out.attribute("oiio:UnassociatedAlpha", 1);
    if (compression && compression->format == Compression::Format::png) {
      // libpng's PNG_FILTER_NONE … PNG_FILTER_PAETH, and PNG_ALL_FILTERS for adaptive.
      constexpr int png_filters[] = {0x08, 0x10, 0x20, 0x40, 0x80, 0xf8};
      out.attribute("png:compressionLevel", compression->level);
      out.attribute("png:filter", png_filters[int(compression->filter)]);
      // OIIO's PNG writer takes the zlib strategy as `compression`, by our names.
      out.attribute("compression", std::string(enum_name(compression->strategy)));
    }
    buf.set_write_format(eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
  }

  // OIIO's writers may seek (TIFF, OpenEXR): a stream gets the file once it is whole.
  StagedOutput output(path, /*sequential=*/false);
  check_frame_output(output);
  const std::string& temp = output.write_path();
  buf.threads(std::max(1, settings.encoder_threads));
  // OpenEXR compresses on its own pool, sized when the writer opens; -1 = the calling thread.
  if (exr) {
    OIIO::attribute("exr_threads", settings.encoder_threads > 1 ? settings.encoder_threads : -1);
  }
  if (!buf.write(temp, OIIO::TypeUnknown, format)) {
    throw ImageIoError("cannot write '" + path + "': " + buf.geterror());
  }
  return finish_frame_file(output, cancel);
}

void write_animated_gif(const std::string& path, int width, int height, int count, Rational fps,
                        const std::function<Image(int)>& frame_at) {
  configure_image_library();
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("gif");
  if (!out) throw ImageIoError("cannot write '" + path + "': OpenImageIO has no GIF writer");
  OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  spec.alpha_channel = 3;
  const int rate[2] = {fps.numerator, fps.denominator};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("oiio:Movie", 1);
  // The frame delays are patched into the finished file: a stream gets it once it is whole.
  StagedOutput output(path, /*sequential=*/false);
  check_frame_output(output);
  const std::string& temp = output.write_path();
  auto fail = [&](const std::string& why) {
    out.reset();
    output.abandon();
    throw ImageIoError("cannot write '" + path + "': " + why);
  };
  for (int i = 0; i < count; ++i) {
    Image frame;
    try {
      frame = frame_at(i);
    } catch (...) {  // e.g. cancelled: no partial GIF may stay behind
      out.reset();
      output.abandon();
      throw;
    }
    if (frame.width() != width || frame.height() != height) fail("frames differ in size");
    const std::vector<std::uint8_t> display8 = to_display_srgb8(frame);
    const bool opened =
        i == 0 ? out->open(temp, spec) : out->open(temp, spec, OIIO::ImageOutput::AppendSubimage);
    if (!opened || !out->write_image(OIIO::TypeDesc::UINT8, display8.data())) {
      fail(out->geterror());
    }
  }
  if (!out->close()) fail(out->geterror());
  // OIIO writes one delay, ⌊100 / fps⌋, for every frame; each frame gets its own instead.
  if (const std::string problem = set_gif_file_delays(temp, gif_frame_delays(count, fps));
      !problem.empty()) {
    fail("frame delays: " + problem);
  }
  finish_frame_file(output, nullptr);
}

}  // namespace oiio_module
}  // namespace morphox

extern "C" const morphox::image_module::Table* morphox_image_module_table() {
  using namespace morphox::oiio_module;
  static const morphox::image_module::Table table{morphox::image_module::kAbiVersion,
                                                  configure_image_library,
                                                  read_source_image,
                                                  read_source_subimage,
                                                  colour_space_error,
                                                  read_image_size,
                                                  write_frame,
                                                  write_animated_gif,
                                                  morphox::forward_temp_registry};
  return &table;
}
