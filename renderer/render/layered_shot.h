#pragma once
/// A shot of several layers (docs/scene-format.md "Layers") prepared for rendering: each layer
/// prepared as its own single-image scene (layer_scene) on the shot's output window, the
/// parents resolved, and the window itself (the canvas, or what `canvas: {size: fit}` chose).
/// The frames are shot_frame.h's.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "morphox/scene.h"
#include "morphox/vec2.h"
#include "renderer/render/layer_placement.h"
#include "renderer/render/prepare.h"

namespace morphox {

/// One layer of a prepared shot.
struct PreparedLayer {
  std::string name;
  /// The layer's own source, mesh, table and timeline (its keys), with the window's size and
  /// canvas offset 0: the shot places it per frame (shot_frame.h). A layer without a cage has
  /// its image's rectangle as its cage (mean value coordinates, no keys), so that a parent can
  /// carry it like any other.
  PreparedScene prepared;
};

/// The output window on the shot's canvas: output pixel (0, 0) is canvas pixel `origin`
/// (whole pixels; [0, 0] unless the canvas is fitted).
struct ShotWindow {
  int width = 0;
  int height = 0;
  Vec2 origin{0.0, 0.0};
};

/// A layered scene ready to render.
struct PreparedShot {
  Scene scene;                        ///< the shot as loaded
  std::vector<PreparedLayer> layers;  ///< scene.layers' order
  ShotMotion motion;  ///< what places the layers per frame (their prepared timelines)
  ShotWindow window;
  std::array<float, 4> background{0.0f, 0.0f, 0.0f, 0.0f};  ///< canvas.background
};

/// Prepares every layer of `shot` (a loaded scene with layers, cages traced) with `control`
/// (the cache, the phases' times and the cancel flag are shared; the memory budget covers all
/// layers together), then fits the window when the canvas asks for it (canvas_fit.h). Throws
/// SceneError located at the layer's fields, Cancelled, and std::runtime_error naming the layer.
PreparedShot prepare_layered_shot(const Scene& shot, const PrepareControl& control);

/// The index of the layer called `name`, or nullopt.
std::optional<std::size_t> find_layer(const PreparedShot& shot, const std::string& name);

}  // namespace morphox
