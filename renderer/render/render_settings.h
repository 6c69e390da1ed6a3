#pragma once
/// The settings a render of a scene uses, resolved once from the scene, the size of its source
/// image and the output pattern (resolve_render_settings): the canvas, the rest cage, the
/// coordinate method and mapping, the mesh, the look (filter, feather, motion blur) and the
/// output (passes, and the depth and compression of the pattern's format). Frames are rendered
/// from these and the prepared data alone, so the two cannot disagree.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "morphox/coordinates.h"
#include "morphox/image_file.h"
#include "morphox/scene.h"
#include "morphox/vec2.h"
#include "renderer/image/image_io.h"

namespace morphox {

struct RenderSettings {
  ImageSize source;       ///< the source image's size, pixels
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
  /// The pattern the frames' depth and compression are resolved for.
  std::string output_pattern;
  /// output.depth, or the pattern format's default when the scene's is for another format.
  OutputDepth depth = OutputDepth::uint8;
  /// output.compression, or the pattern format's default when the scene's is for another
  /// format or unset; nothing for a format without the setting.
  std::optional<Compression> compression;
  Rational fps;

  /// Green with open edges: the mesh also covers, and frames draw, the regions beyond them.
  bool green_partial() const {
    return method == CoordinateMethod::green && !green_open_edges.empty();
  }
  /// The coordinate family: method, rest cage, Green open edges, mesh settings.
  CoordinateSpec coordinate_spec() const { return {method, rest_cage, green_open_edges, mesh}; }
  /// How the frames are written to output_pattern.
  FrameWriteSettings write_settings() const { return {depth, fps, compression}; }
};

/// The coordinate family of `scene` (coordinates.method, the rest cage, the Green open edges,
/// the mesh settings): the part of its settings that needs no image.
CoordinateSpec coordinate_spec_for(const Scene& scene);

/// How frames of `scene` are written to `pattern`: its output.depth and output.compression
/// when they are for the pattern's format, else that format's defaults (a PNG scene written to
/// .exr: half, zips; an empty or unknown pattern keeps the depth and has no compression), at the
/// timeline's frame rate. The output part of resolve_render_settings, for a sequence written to
/// another pattern than the one its settings were resolved for.
FrameWriteSettings frame_write_settings(const Scene& scene, const std::string& pattern);

/// The settings of `scene` for a source image of `source` size (which sizes the canvas when
/// canvas.size is unset) whose frames are written to `output_pattern` (the scene's own
/// output.path, or the pattern it is rendered to): the one place a scene's render settings are
/// read.
RenderSettings resolve_render_settings(const Scene& scene, ImageSize source,
                                       const std::string& output_pattern);

/// True when `passes` asks for anything besides rgba.
bool has_data_passes(const std::vector<Pass>& passes);

}  // namespace morphox
