#include "renderer/render/frame_passes.h"

#include <algorithm>
#include <stdexcept>

#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_internal.h"

namespace morphox {
bool wants_pass(const std::vector<Pass>& passes, Pass pass) {
  return std::find(passes.begin(), passes.end(), pass) != passes.end();
}

std::vector<DataLayer> exr_layers(const FramePasses& passes) {
  std::vector<DataLayer> layers;
  // coverage.A: Nuke reads it as coverage.alpha, a mask; DWA compression keeps A lossless.
  if (!passes.st.empty()) layers.push_back({"st", {"s", "t"}, passes.st});
  if (!passes.coverage.empty()) layers.push_back({"coverage", {"A"}, passes.coverage});
  if (!passes.motion.empty()) layers.push_back({"forward", {"u", "v"}, passes.motion});
  return layers;
}

FramePasses render_data_passes(const PreparedScene& prepared, DeformedMesh& deformed, double frame,
                               const std::vector<Pass>& passes, Image* rgba) {
  std::vector<Vec2> next;
  if (wants_pass(passes, Pass::motion)) {
    next = deformed_canvas_vertices(prepared, prepared.timeline.pose_at(frame + 1));
  }
  return render_data_passes(prepared, deformed, next, passes, rgba);
}

FramePasses render_data_passes(const PreparedScene& prepared, DeformedMesh& deformed,
                               std::span<const Vec2> next, const std::vector<Pass>& passes,
                               Image* rgba) {
  using render_detail::MeshPassTargets;
  FramePasses planes;
  planes.width = deformed.width;
  planes.height = deformed.height;
  const std::size_t pixels = std::size_t(deformed.width) * std::size_t(deformed.height);
  // Written band by band by the drawing that finds the owners.
  MeshPassTargets targets;
  if (wants_pass(passes, Pass::st)) {
    planes.st.resize(2 * pixels);
    targets.st = planes.st.data();
    targets.inv_width = 1.0 / prepared.source.width();
    targets.inv_height = 1.0 / prepared.source.height();
  }
  if (wants_pass(passes, Pass::motion)) {
    planes.motion.resize(2 * pixels);
    targets.motion = planes.motion.data();
    targets.next = next;
  }
  if (wants_pass(passes, Pass::coverage)) {
    planes.coverage.resize(pixels);
    targets.coverage = planes.coverage.data();
    targets.coverage_segments = bin_segments(deformed.boundary, deformed.height, kBandRows);
  }
  if (rgba) {
    *rgba = render_detail::draw_mesh(prepared, deformed, prepared.mesh.vertices, &targets);
  } else {
    render_detail::draw_mesh_passes(deformed, prepared.mesh.vertices, targets);
  }
  return planes;
}

RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame,
                                       const std::atomic<bool>* cancel) {
  return render_frame_with_passes(prepared, frame, prepared.settings.passes, cancel);
}

RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame,
                                       const std::vector<Pass>& passes,
                                       const std::atomic<bool>* cancel) {
  const RenderSettings& settings = prepared.settings;
  RenderedFrame result;
  const bool want_rgba = wants_pass(passes, Pass::rgba);
  if (!want_rgba) {
    result.rgba = Image::size_only(settings.canvas_width, settings.canvas_height);
  }
  if (!has_data_passes(passes)) {
    if (want_rgba) result.rgba = render_frame(prepared, frame, cancel);
    return result;
  }
  if (settings.mapping != Mapping::forward) {
    throw std::invalid_argument("data passes need coordinates.mapping: forward");
  }
  DeformedMesh deformed = deformed_mesh(prepared, prepared.timeline.pose_at(frame), {}, cancel);
  // Unless motion blurred, the RGBA is this mesh drawn: in the same pass as st and motion.
  const bool same_pass = want_rgba && !settings.motion_blur.enabled();
  if (want_rgba && !same_pass) result.rgba = render_frame(prepared, frame, cancel);
  result.passes =
      render_data_passes(prepared, deformed, frame, passes, same_pass ? &result.rgba : nullptr);
  return result;
}

}  // namespace morphox
