#pragma once
/// The frames of a layered shot (layered_shot.h): every layer placed at a time (its offset, its
/// parent's deformation), drawn alone on the output window, and composited back to front with
/// premultiplied `over` in linear light onto the background; motion blur averages composited
/// frames; the `layers` and `cryptomatte` outputs for compositors.

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "morphox/image.h"
#include "morphox/shot.h"
#include "renderer/image/image_io.h"
#include "renderer/render/layer_placement.h"
#include "renderer/render/layered_shot.h"

namespace morphox {

/// Every layer's placement at `time` on the shot's output window (layer_placement.h).
std::vector<LayerPlacement> place_layers(const PreparedShot& shot, double time);

/// Which layers a frame draws: all of them, or one alone (`render --layer`: on a transparent
/// background, its parents placing it but not drawn).
struct LayerSelection {
  std::optional<std::size_t> solo;
  bool draws(std::size_t layer) const { return !solo || *solo == layer; }
};

/// The frame's composite RGBA (motion blur included): linear, premultiplied float, the
/// window's size. `cancel` (core/cancel.h) is polled per band of rows: set, Cancelled.
Image render_shot_frame(const PreparedShot& shot, double frame, LayerSelection selection = {},
                        const std::atomic<bool>* cancel = nullptr);

/// A frame with the outputs `passes` asks for: the composite (rgba), each layer alone
/// (`layers`: `<name>.R/G/B/A`, after its opacity, unoccluded), each layer's data passes
/// (`<name>.st.s/t`, `<name>.coverage.A`, `<name>.forward.u/v`, of the pose at the frame) and
/// the Cryptomatte ID matte (`CryptoObject00…02.R/G/B/A`) with its header metadata.
struct ShotFrame {
  Image rgba;  ///< no pixels (width and height set) without rgba among the passes
  std::vector<PassPlane> planes;
  std::vector<HeaderAttribute> attributes;
  /// The EXR layers of `planes` (they refer to its memory).
  std::vector<DataLayer> exr_layers() const;
};

/// The frame with the outputs of `passes`. Layers a frame does not draw (invisible, or another
/// than the solo one) still get their channels, zero, so that every frame has the same ones.
ShotFrame render_shot_frame_with_passes(const PreparedShot& shot, double frame,
                                        const std::vector<Pass>& passes,
                                        LayerSelection selection = {},
                                        const std::atomic<bool>* cancel = nullptr);

/// The Cryptomatte layer name of a shot's ID matte.
inline constexpr const char* kCryptomatteLayer = "CryptoObject";

}  // namespace morphox
