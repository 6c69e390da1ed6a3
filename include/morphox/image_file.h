#pragma once
/// Reading images and writing frames.

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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
/// files and linear for float ones. Throws ImageIoError, and Cancelled once `cancel` is set
/// (PNG and EXR are decoded a few dozen rows at a time; other formats are read whole first).
MORPHOX_API Image read_image(const std::filesystem::path& path,
                             const std::string& colour_space = "",
                             const std::atomic<bool>* cancel = nullptr);

/// The alpha channel of read_image(path, colour_space) alone: the same values and the same
/// errors, in a quarter of the memory (4 bytes a pixel). PNG and EXR files are read without
/// their colour channels (a PNG a row at a time, so that an 8192² file needs its 256 MiB alpha
/// plane and a row); other formats are read whole and their alpha kept. Throws ImageIoError,
/// and Cancelled as read_image does.
MORPHOX_API AlphaPlane read_alpha(const std::filesystem::path& path,
                                  const std::string& colour_space = "",
                                  const std::atomic<bool>* cancel = nullptr);

/// One layer of a layered image file (read_image_layers).
struct ImageLayerInfo {
  /// As the file names it (UTF-8): what `layer:` in a scene picks it by.
  std::string name;
  int x = 0;  ///< where the layer's pixel (0, 0) lies on the file's canvas
  int y = 0;
  int width = 0;  ///< its own rectangle of pixels (0 × 0 for a layer without any)
  int height = 0;
  /// The layer's opacity in the file times those of the groups holding it, in [0, 1].
  double opacity = 1.0;
  /// Shown in the file: the layer and every group holding it are visible.
  bool visible = true;
  /// How the file blends it: "normal" (PSD `norm`, OpenRaster `svg:src-over`), or another
  /// mode's name ("multiply", "screen", …; an unknown mode by the file's own key).
  std::string blend = "normal";
  /// What else the file applies to the layer that reading it does not: "a layer mask", "a
  /// clipping mask (clipped to the layer below)", "group 'Hair' blends with 'multiply'".
  std::vector<std::string> notes;
};

/// The layers of a layered image file (read_image_layers).
struct LayeredImageInfo {
  std::string format;  ///< "PSD" or "OpenRaster"
  int width = 0;       ///< the file's canvas
  int height = 0;
  /// Back to front (the file's stacking order, bottom first); groups are not layers: their
  /// opacity and visibility are folded into their layers'.
  std::vector<ImageLayerInfo> layers;
};

/// The layers of `path` if it is a layered image file, recognised by its content: a
/// Photoshop document (.psd, .psb; the layers OpenImageIO 2.4 reads: those of 8-bit RGB and
/// greyscale documents) or an OpenRaster file (.ora: a zip with stack.xml and PNG layers).
/// Reads the file's structure, no pixels. Nothing for any other file. Throws ImageIoError if it
/// cannot be opened or its structure is damaged.
MORPHOX_API std::optional<LayeredImageInfo> read_image_layers(const std::filesystem::path& path);

/// read_image for one layer of a layered image file, by its name (ImageLayerInfo::name): the
/// layer's own rectangle of pixels, as stored (its offset, opacity, visibility, blend mode and
/// masks are not applied). Throws ImageIoError when `path` is not a layered file, has no layer
/// of that name (the message lists those it has) or two, or the layer has no pixels. An empty
/// `layer` is read_image(path, colour_space): a PSD's flattened composite; an OpenRaster file,
/// which has none to read, is refused. A layer is read whole, then `cancel` checked.
MORPHOX_API Image read_image(const std::filesystem::path& path, const std::string& colour_space,
                             const std::string& layer, const std::atomic<bool>* cancel = nullptr);

/// read_alpha for one layer of a layered image file, as read_image(path, colour_space, layer).
MORPHOX_API AlphaPlane read_alpha(const std::filesystem::path& path,
                                  const std::string& colour_space, const std::string& layer,
                                  const std::atomic<bool>* cancel = nullptr);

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
