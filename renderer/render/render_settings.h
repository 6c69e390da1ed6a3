#pragma once
/// What rendering a frame needs from the scene, read once when the scene is prepared: the
/// canvas, the rest cage, the coordinate method and mapping, the look (filter, feather, motion
/// blur) and the output (passes, depth, compression, frame rate). Frames are rendered from these
/// and the prepared data alone, so the two cannot disagree.

#include <array>
#include <optional>
#include <vector>

#include "morphox/vec2.h"
#include "morphox/scene.h"

namespace morphox {

struct RenderSettings {
  int canvas_width = 0;   ///< canvas.size, else the source's width
  int canvas_height = 0;  ///< canvas.size, else the source's height
  Vec2 canvas_offset{0.0, 0.0};
  std::array<float, 4> background{0.0f, 0.0f, 0.0f, 0.0f};  ///< linear, premultiplied RGBA
  std::vector<Vec2> rest_cage;                              ///< user vertex order
  CoordinateMethod method = CoordinateMethod::mean_value;
  Mapping mapping = Mapping::forward;
  Exterior exterior = Exterior::deform;
  MeshSettings mesh;                  ///< also meshes each pose for harmonic inverse mapping
  std::vector<int> green_open_edges;  ///< coordinates.green.open_edges
  Filter filter = Filter::adaptive;
  double feather = 0.0;
  MotionBlurSettings motion_blur;
  std::vector<Pass> passes{Pass::rgba};
  OutputDepth depth = OutputDepth::uint8;
  /// output.compression; unset = the written format's default (compression_for_output).
  std::optional<Compression> compression;
  Rational fps;

  /// Green with open edges: the mesh also covers, and frames draw, the regions beyond them.
  bool green_partial() const {
    return method == CoordinateMethod::green && !green_open_edges.empty();
  }
};

/// The settings of `scene` for a source image of the given size (which sizes the canvas when
/// canvas.size is unset).
RenderSettings render_settings_for(const Scene& scene, int source_width, int source_height);

/// True when `passes` asks for anything besides rgba.
bool has_data_passes(const std::vector<Pass>& passes);

}  // namespace morphox
