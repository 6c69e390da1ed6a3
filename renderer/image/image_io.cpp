#include "renderer/image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool is_linear_space(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return n.empty() || n == "linear" || n == "scene_linear" || n == "lin_srgb" || n == "raw" ||
         n == "gamma1.0" || n == "gamma1";
}

// A temp name that no other thread or process uses: pid, thread and a counter, with the
// real extension last so the format is still recognised.
std::string temp_path_for(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  std::filesystem::path p(path);
  std::ostringstream name;
  name << p.stem().string() << ".tmp-" << ::getpid() << "-"
       << std::hash<std::thread::id>{}(std::this_thread::get_id()) % 100000 << "-"
       << counter.fetch_add(1) << p.extension().string();
  return (p.parent_path() / name.str()).string();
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

}  // namespace

void configure_image_library() {
  static std::once_flag once;
  std::call_once(once, [] {
    // morphox parallelises over frames and tiles with TBB; OIIO's own pools would fight it.
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", -1);
  });
}

bool is_writable_image_path(const std::string& path) {
  return !format_name_for(lower_extension(path)).empty();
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

Image read_source_image(const std::string& path) {
  configure_image_library();
  // Keep straight alpha as stored so we linearise colour before premultiplying.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf buf(path, 0, 0, nullptr, &config);
  buf.threads(1);
  if (!buf.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
    std::string err = buf.geterror();
    throw ImageIoError(err.empty() ? "cannot read image '" + path + "'" : err);
  }
  const OIIO::ImageSpec& spec = buf.spec();
  const int channels = spec.nchannels;
  if (channels < 1 || spec.width <= 0 || spec.height <= 0) {
    throw ImageIoError("image '" + path + "' has no pixels");
  }
  const bool straight_alpha = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  const std::string colour_space = spec.get_string_attribute("oiio:ColorSpace", "");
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
  if (!rgba.get_pixels(roi, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw ImageIoError(path + ": " + rgba.geterror());
  }
  return image;
}

bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel) {
  configure_image_library();
  const std::string ext = lower_extension(path);
  const std::string format = format_name_for(ext);
  if (format.empty()) throw ImageIoError(path + ": unsupported output format '" + ext + "'");
  const bool exr = format == "openexr";

  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A"};
  spec.alpha_channel = 3;
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());

  OIIO::ImageSpec& out = buf.specmod();
  out.attribute("Software", "morphox " MORPHOX_VERSION);
  // A fixed stamp: OIIO's EXR writer would otherwise stamp "now" and reruns would differ.
  out.attribute("DateTime", "2000:01:01 00:00:00");
  if (exr) {
    int fps[2] = {settings.fps.numerator, settings.fps.denominator};
    out.attribute("framesPerSecond", OIIO::TypeRational, fps);
    out.attribute("compression", "zip");
    buf.set_write_format(settings.depth == OutputDepth::float32 ? OIIO::TypeDesc::FLOAT
                                                                : OIIO::TypeDesc::HALF);
  } else {
    to_display_srgb(buf, path);
    buf.specmod().attribute("oiio:ColorSpace", "sRGB");
    // We hand the writer straight alpha already; stop it from un-premultiplying again.
    buf.specmod().attribute("oiio:UnassociatedAlpha", 1);
    buf.set_write_format(settings.depth == OutputDepth::uint16 ? OIIO::TypeDesc::UINT16
                                                               : OIIO::TypeDesc::UINT8);
  }

  const std::string temp = temp_path_for(path);
  buf.threads(1);
  if (!buf.write(temp, OIIO::TypeUnknown, format)) {
    std::string err = buf.geterror();
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw ImageIoError("cannot write '" + path + "': " + err);
  }
  std::error_code ec;
  if (cancel && cancel->load()) {
    std::filesystem::remove(temp, ec);
    return false;
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw ImageIoError("cannot rename '" + temp + "' to '" + path + "': " + ec.message());
  }
  return true;
}

}  // namespace morphox
