#pragma once
/// Reading sources and writing frames. PNG and EXR go through libpng and OpenEXR directly
/// (direct_io.h), with the bytes and values OpenImageIO would produce; every other format
/// through OpenImageIO (image_io.cpp, built as a module loaded on first use: image_module.h).
/// Every call is checked; errors are raised as ImageIoError with the file named,
/// ImageModuleError if the module is needed and missing.

#include <atomic>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/image.h"
#include "morphox/image_file.h"
#include "morphox/settings.h"

namespace morphox {

/// Loads the image module if needed, which applies the process-wide OIIO settings for running
/// inside the TBB pool (OIIO's own pools off). Idempotent; every function here that needs OIIO
/// does it itself.
void configure_image_library();

/// Reads any OIIO-readable image (PNG and EXR recognised by content, whatever the extension),
/// refusing one whose header claims more pixels than image_limits.h allows, converts it from its
/// colour space to linear light, and returns premultiplied RGBA (grey expanded, missing alpha = 1).
/// Colour is linearised on straight (unassociated) values, then premultiplied.
/// - colour_space: the space of the file's pixel values (scene `image_colorspace:`), any name
///   colour_space_error accepts; empty = the file's own tag (PNG sRGB/gAMA chunks, JPEG Exif,
///   EXR always linear), and for an untagged file sRGB if it stores integers (8/16-bit),
///   linear if it stores floats.
/// - layer: one layer of a layered file by its name (Scene::image_layer; layered_image.h):
///   its own rectangle of pixels; empty = the file's single image (a PSD's composite; an
///   OpenRaster file, which has none, is refused).
/// - cancel (core/cancel.h): PNG and EXR files are decoded a few dozen rows at a time and
///   Cancelled is thrown once it is set; other formats and layers are read whole, then checked.
Image read_source_image(const std::string& path, const std::string& colour_space = "",
                        const std::string& layer = "", const std::atomic<bool>* cancel = nullptr);

/// The alpha channel of read_source_image(path, colour_space), the same values and the same
/// errors, reading no more of the file than it needs: a PNG or EXR without its colour
/// channels (4 bytes a pixel instead of 16; a PNG a row at a time), other formats whole
/// through the module.
AlphaPlane read_source_alpha(const std::string& path, const std::string& colour_space = "",
                             const std::string& layer = "",
                             const std::atomic<bool>* cancel = nullptr);

/// Empty if read_source_image can convert from colour space `name`: OIIO's built-in names
/// (linear, sRGB, Rec709, GammaX.Y such as Gamma2.2; case-insensitive) and, when $OCIO names a
/// config, that config's colour spaces. Otherwise a message naming the valid names.
std::string colour_space_error(const std::string& name);

struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Reads only the header of an image: PNG and OpenEXR without OIIO (image_header.h), other
/// formats through the module; a layer of a layered file (`layer`, as read_source_image) from
/// the file's structure, without OIIO. Throws ImageIoError if it cannot be opened or claims
/// more pixels than image_limits.h allows, and for a layer as read_source_image does.
ImageSize read_image_size(const std::string& path, const std::string& layer = "");

/// A data layer written after RGBA into the same (single-part) EXR, as float channels named
/// `layer.channel` (docs/passes.md): e.g. layer "st", channels {"s", "t"} → st.s, st.t.
struct DataLayer {
  std::string layer;
  std::vector<std::string> channels;
  /// width × height × channels.size() floats, pixel-interleaved, row-major, top row first.
  std::span<const float> values;
  /// Colour (a shot's layer alone, `<name>.R/G/B/A`): written at the frame's depth like its RGBA
  /// (half unless float). Otherwise data, always float.
  bool colour = false;
};

/// A string attribute written into an EXR frame's header (e.g. Cryptomatte's
/// `cryptomatte/<key>/manifest`), beside the ones every frame carries.
struct HeaderAttribute {
  std::string name;
  std::string value;
};

/// Writes `image` (linear, premultiplied) to `path`, whose extension picks the format:
/// .png/.tif/.jpg are written sRGB with straight alpha (un-premultiplied before the transfer
/// function); .exr linear premultiplied half or float RGBA with `framesPerSecond` and a fixed
/// `DateTime` (byte-identical reruns), followed by the float channels of `layers`, with the
/// string `attributes` in its header (layers and attributes: .exr only; other formats throw
/// ImageIoError; an attribute may not replace one the frame writes itself). An image with no pixels
/// (width and height still set) writes the layers alone. Written as core/output_target.h says:
/// a regular file (or a link's final target) through a temp name beside it renamed into place, a
/// FIFO or character device in place; on any failure the temp file is removed and ImageIoError is
/// thrown. If `cancel` becomes true before the rename, the temp file is removed and the frame is
/// not written (returns false); PNG and EXR encoders poll it every few dozen rows (and the
/// 16-bit sRGB conversion every 65536 pixels), so that a cancelled 8K frame stops within
/// milliseconds, not after its encode.
bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel = nullptr, std::span<const DataLayer> layers = {},
                 std::span<const HeaderAttribute> attributes = {});

/// Writes an animated GIF of `count` frames of `width` × `height` at `fps` (OIIO writes each
/// subimage as a frame, 8-bit sRGB with a palette per frame, looping), asking `frame_at(i)`
/// for frame i in order: linear premultiplied, composited opaque (GIF transparency is 1-bit).
/// Temp name and rename as write_frame; throws ImageIoError.
void write_animated_gif(const std::string& path, int width, int height, int count, Rational fps,
                        const std::function<Image(int)>& frame_at);

// is_writable_image_path is declared in morphox/image_file.h.

}  // namespace morphox
