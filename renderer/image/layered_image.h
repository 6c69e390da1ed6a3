#pragma once
/// Layered image files — Photoshop documents (psd_file.h) and OpenRaster files (ora_file.h),
/// recognised by content — and reading one layer of them by name (`layer:` in a scene,
/// Scene::image_layer): a PSD layer's pixels through OpenImageIO (its subimage), an OpenRaster
/// layer's PNG through the direct path. A layer is its own rectangle of pixels as stored: its
/// offset, opacity, visibility, blend mode and masks are reported (read_image_layers) but
/// not applied.

#include <cstddef>
#include <optional>
#include <string>

#include "morphox/image_file.h"
#include "renderer/image/image_io.h"

namespace morphox {

enum class LayeredFormat { none, psd, ora };

/// What `path` is, by its first bytes ("8BPS"; a zip whose `mimetype` is image/openraster).
/// `none` for every other file, and for one that cannot be opened (its reader says why).
LayeredFormat layered_format(const std::string& path);

// read_image_layers (morphox/image_file.h), the structure of a layered file, is defined in
// layered_image.cpp.

/// A problem with picking `layer` of `path` (an empty `layer`: the file's single image), for
/// reporting at a scene's `layer:` (at_layer) or `image:`; found from the file's structure
/// without reading pixels. Nothing when the pick is fine or the file cannot be opened (its
/// reader reports that).
struct LayerPickProblem {
  bool at_layer = false;
  std::string message;
};
std::optional<LayerPickProblem> layer_pick_problem(const std::string& path,
                                                   const std::string& layer);

/// Throws ImageIoError when `path` is layered and has no single image to read without a
/// `layer:` (an OpenRaster file; a PSD's composite is its image).
void refuse_unpicked_layers(const std::string& path);

/// read_source_image and read_image_size for layer `layer` (not empty) of `path`.
/// ImageIoError when the file is not layered, has no layer of that name, or two, or the layer
/// has no pixels or more than image_limits.h allows; the size is read from the file's
/// structure, no pixels.
Image read_layer_image(const std::string& path, const std::string& colour_space,
                       const std::string& layer);
ImageSize read_layer_size(const std::string& path, const std::string& layer);

/// The layer's alpha alone where it can be read so (an OpenRaster layer's PNG on the direct
/// path); nothing where the layer must be read whole (read_layer_image). The same errors.
std::optional<AlphaPlane> read_layer_alpha(const std::string& path, const std::string& colour_space,
                                           const std::string& layer);

}  // namespace morphox
