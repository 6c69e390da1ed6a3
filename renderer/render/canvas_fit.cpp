#include "renderer/render/canvas_fit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/load.h"
#include "renderer/image/image_limits.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/motion_blur.h"
#include "renderer/render/shot_frame.h"
#include "scene/layers.h"

namespace morphox {

void DrawnBounds::add(Vec2 p) {
  x0 = std::min(x0, p.x);
  y0 = std::min(y0, p.y);
  x1 = std::max(x1, p.x);
  y1 = std::max(y1, p.y);
}

namespace {

// Whether triangle t of the prepared mesh is drawn (what place_mesh snaps).
bool triangle_drawn(const PreparedScene& prepared, std::size_t t) {
  if (!prepared.drawn_triangles.empty()) return prepared.drawn_triangles[t];
  if (prepared.settings.exterior == Exterior::deform) return true;
  return prepared.mesh.inside_cage[t];
}

Diagnostic canvas_problem(const Scene& scene, const std::string& message) {
  return Diagnostic{scene.file, location_of(scene, "canvas.size"), "canvas.size: " + message,
                    "canvas.size"};
}

}  // namespace

void add_drawn_bounds(const PreparedScene& prepared, const Scene& scene, const Pose& pose,
                      Vec2 shift, DrawnBounds& bounds) {
  const RenderSettings& settings = prepared.settings;
  if (settings.mapping != Mapping::forward) {
    if (settings.exterior == Exterior::deform) {
      throw SceneError({canvas_problem(
          scene,
          "'fit' needs a bounded drawing, but mapping: inverse with exterior: deform "
          "draws wherever the map lands in the source; give the size as [width, height] "
          "or use exterior: clear")});
    }
    for (Vec2 v : pose) bounds.add(v + settings.canvas_offset + shift);
    return;
  }
  add_drawn_vertices(prepared, deformed_canvas_vertices(prepared, pose, shift), bounds);
}

void add_drawn_vertices(const PreparedScene& prepared, std::span<const Vec2> vertices,
                        DrawnBounds& bounds) {
  const RestMesh& mesh = prepared.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!triangle_drawn(prepared, t)) continue;
    for (int corner : mesh.triangles[t]) bounds.add(vertices[std::size_t(corner)]);
  }
}

ShotWindow window_around(const DrawnBounds& bounds, double margin, const Scene& scene) {
  if (bounds.empty()) return {1, 1, {0.0, 0.0}};
  const double x0 = std::floor(bounds.x0 - margin);
  const double y0 = std::floor(bounds.y0 - margin);
  const double x1 = std::ceil(bounds.x1 + margin);
  const double y1 = std::ceil(bounds.y1 + margin);
  const double width = std::max(1.0, x1 - x0);
  const double height = std::max(1.0, y1 - y0);
  // Checked in double: a pose flung far away must not overflow an int.
  const double side = double(kMaxSourceSide);
  const std::string problem =
      width > side || height > side
          ? "is larger than " + std::to_string(kMaxSourceSide) + " pixels on a side"
          : source_size_error(std::int64_t(width), std::int64_t(height));
  if (!problem.empty()) {
    throw SceneError({canvas_problem(
        scene, "'fit' would make a " + std::to_string(std::llround(width)) + " × " +
                   std::to_string(std::llround(height)) + " canvas, which " + problem +
                   " (the animation leaves the image far behind); give the size as [width, "
                   "height]")});
  }
  return {int(width), int(height), {x0, y0}};
}

ShotWindow fit_window(const PreparedScene& prepared, const Scene& scene) {
  DrawnBounds bounds;
  for (int frame : scene.timeline.frames) {
    for (double t : motion_blur_sample_times(prepared.settings.motion_blur, double(frame))) {
      add_drawn_bounds(prepared, scene, prepared.timeline.pose_at(t), {0.0, 0.0}, bounds);
    }
  }
  return window_around(bounds, scene.canvas.margin, scene);
}

ShotWindow fit_window(const PreparedShot& shot) {
  const Scene& scene = shot.scene;
  DrawnBounds bounds;
  for (int frame : scene.timeline.frames) {
    for (double t : motion_blur_sample_times(scene.output.motion_blur, double(frame))) {
      const std::vector<LayerPlacement> placed = place_layers(shot, t);
      for (std::size_t i = 0; i < shot.layers.size(); ++i) {
        const Layer& layer = scene.layers[i];
        if (!value_at(layer.visible, t) || opacity_at(layer, t) <= 0.0) continue;
        add_drawn_bounds(shot.layers[i].prepared, scene, placed[i].pose, placed[i].shift, bounds);
      }
    }
  }
  return window_around(bounds, scene.canvas.margin, scene);
}

void apply_window(PreparedScene& prepared, const Scene& scene, const ShotWindow& window) {
  prepared.settings.canvas_width = window.width;
  prepared.settings.canvas_height = window.height;
  prepared.settings.canvas_offset = scene.canvas.offset - window.origin;
}

}  // namespace morphox
