#include "renderer/render/render_settings.h"

namespace morphox {

RenderSettings render_settings_for(const Scene& scene, int source_width, int source_height) {
  RenderSettings s;
  s.canvas_width = scene.canvas.size ? (*scene.canvas.size)[0] : source_width;
  s.canvas_height = scene.canvas.size ? (*scene.canvas.size)[1] : source_height;
  s.canvas_offset = scene.canvas.offset;
  s.background = scene.canvas.background;
  s.rest_cage = scene.cage;
  s.method = scene.coordinates.method;
  s.mapping = scene.coordinates.mapping;
  s.exterior = scene.coordinates.exterior;
  s.mesh = scene.coordinates.mesh;
  s.green_open_edges = scene.coordinates.green.open_edges;
  s.filter = scene.sampling.filter;
  s.feather = scene.sampling.feather;
  s.motion_blur = scene.output.motion_blur;
  s.passes = scene.output.passes;
  s.depth = scene.output.depth;
  s.compression = scene.output.compression;
  s.fps = scene.timeline.fps;
  return s;
}

bool has_data_passes(const std::vector<Pass>& passes) {
  for (Pass p : passes) {
    if (p != Pass::rgba) return true;
  }
  return false;
}

}  // namespace morphox
