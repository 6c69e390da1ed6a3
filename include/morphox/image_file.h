#pragma once
/// Reading images and writing frames.

#include <filesystem>
#include <optional>
#include <string>

#include "morphox/export.h"
#include "morphox/image.h"
#include "morphox/settings.h"

namespace morphox {

/// How a frame is encoded.
struct FrameWriteSettings {
  OutputDepth depth = OutputDepth::uint8;
  Rational fps;
  /// Unset, or for another format than the path's: that format's default
  /// (docs/scene-format.md, `output.compression`). Ignored by formats without the setting.
  std::optional<Compression> compression;
  /// Threads the encoder may use (OIIO's and OpenEXR's; PNG encodes on one); bytes unchanged.
  int encoder_threads = 1;
  /// EXR: where the frame lies on a larger canvas, written as its data window's (and display
  /// window's) origin: a `canvas: {size: fit}` window's origin. Other formats ignore it.
  int origin_x = 0;
  int origin_y = 0;
};

/// Reads any image OpenImageIO reads (PNG and EXR without it), converted from its colour space
/// to linear light and premultiplied RGBA (grey expanded, missing alpha = 1). colour_space: the
/// space of the file's values (an OIIO built-in name such as sRGB, linear, Rec709, Gamma2.2, or
/// with $OCIO set a name of that config); empty = the file's own tag, else sRGB for integer
/// files and linear for float ones. Throws ImageIoError.
MORPHOX_API Image read_image(const std::filesystem::path& path,
                             const std::string& colour_space = "");

/// The alpha channel of read_image(path, colour_space) alone: the same values and the same
/// errors, in a quarter of the memory (4 bytes a pixel). PNG and EXR files are read without
/// their colour channels (a PNG a row at a time, so that an 8192² file needs its 256 MiB alpha
/// plane and a row); other formats are read whole and their alpha kept. Throws ImageIoError.
MORPHOX_API AlphaPlane read_alpha(const std::filesystem::path& path,
                                  const std::string& colour_space = "");

/// Writes `image` (linear, premultiplied) to `path`, whose extension picks the format: .png,
/// .tif and .jpg sRGB with straight alpha at settings.depth (8 or 16 bits; .jpg 8), .exr linear
/// premultiplied half or float RGBA with the `framesPerSecond` attribute and `chromaticities`
/// (Rec. 709 / sRGB primaries, D65 white: the linear space frames are rendered in).
/// Bytes are the same for the same image and settings. Written to a temp name in the same folder
/// and renamed into place: on failure nothing is left and ImageIoError is thrown (naming the
/// file); ImageModuleError when a format other than PNG and EXR needs the missing module.
MORPHOX_API void write_frame(const Image& image, const std::filesystem::path& path,
                             const FrameWriteSettings& settings = {});

/// True when write_frame can write `path`: its extension is .png, .exr, .tif, .tiff, .jpg or
/// .jpeg, in any case.
MORPHOX_API bool is_writable_image_path(const std::string& path);

}  // namespace morphox
