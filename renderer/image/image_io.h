#pragma once
/// Reading sources and writing frames. The only place that includes OpenImageIO.
/// Every OIIO call is checked; errors are raised as ImageIoError with the file named.

#include <atomic>
#include <stdexcept>
#include <string>

#include "renderer/image/image.h"
#include "scene/scene.h"

namespace morphox {

struct ImageIoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Process-wide OIIO settings for running inside the TBB pool: OIIO's own pools off.
/// Idempotent; called by every entry point that touches images.
void configure_image_library();

/// Reads any OIIO-readable image, converts it from its colour space (the file's tag; PNG/JPEG
/// default sRGB, EXR linear) to linear light, and returns premultiplied RGBA
/// (grey expanded, missing alpha = 1).
Image read_source_image(const std::string& path);

struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Reads only the header of an image. Throws ImageIoError if it cannot be opened.
ImageSize read_image_size(const std::string& path);

struct FrameWriteSettings {
  OutputDepth depth = OutputDepth::uint8;
  Rational fps;
};

/// Writes `image` (linear, premultiplied) to `path`, whose extension picks the format:
/// .png/.tif/.jpg are written sRGB with straight alpha; .exr linear premultiplied half or
/// float RGBA with `framesPerSecond` and a fixed `DateTime` (byte-identical reruns).
/// Writes to a unique temp name in the same folder and renames it into place; on any
/// failure the temp file is removed and ImageIoError is thrown. If `cancel` becomes true
/// before the rename, the temp file is removed and the frame is not written (returns false).
bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel = nullptr);

/// True for extensions morphox can write (.png .exr .tif .tiff .jpg .jpeg), any case.
bool is_writable_image_path(const std::string& path);

}  // namespace morphox
