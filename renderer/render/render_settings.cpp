#include "renderer/render/render_settings.h"

#include <utility>

#include "core/output_format.h"

namespace morphox {

CoordinateSpec coordinate_spec_for(const Scene& scene) {
  return {scene.coordinates.method, scene.cage, scene.coordinates.green.open_edges,
          scene.coordinates.mesh};
}

FrameWriteSettings frame_write_settings(const Scene& scene, const std::string& pattern) {
  FrameWriteSettings write;
  write.depth = depth_for_output(pattern, scene.output.depth);
  write.compression = compression_for_output(pattern, scene.output.compression);
  write.fps = scene.timeline.fps;
  return write;
}

RenderSettings resolve_render_settings(const Scene& scene, ImageSize source,
                                       const std::string& output_pattern) {
  RenderSettings s;
  s.source = source;
  s.canvas_width = scene.canvas.size ? (*scene.canvas.size)[0] : source.width;
  s.canvas_height = scene.canvas.size ? (*scene.canvas.size)[1] : source.height;
  s.canvas_offset = scene.canvas.offset;
  s.background = scene.canvas.background;
  CoordinateSpec coordinates = coordinate_spec_for(scene);
  s.rest_cage = std::move(coordinates.cage);
  s.method = coordinates.method;
  s.mesh = coordinates.mesh;
  s.green_open_edges = std::move(coordinates.green_open_edges);
  s.mapping = scene.coordinates.mapping;
  s.exterior = scene.coordinates.exterior;
  s.filter = scene.sampling.filter;
  s.feather = scene.sampling.feather;
  s.motion_blur = scene.output.motion_blur;
  s.passes = scene.output.passes;
  s.output_pattern = output_pattern;
  const FrameWriteSettings write = frame_write_settings(scene, output_pattern);
  s.depth = write.depth;
  s.compression = write.compression;
  s.fps = write.fps;
  return s;
}

bool has_data_passes(const std::vector<Pass>& passes) {
  for (Pass p : passes) {
    if (p != Pass::rgba) return true;
  }
  return false;
}

}  // namespace morphox
