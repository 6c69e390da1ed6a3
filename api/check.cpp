#include "morphox/check.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "morphox/load.h"
#include "morphox/shot.h"
#include "renderer/image/image_io.h"
#include "renderer/render/preflight.h"
#include "scene/frame_spec.h"

namespace morphox {
namespace {

// Why frames cannot be written into `folder` (created as needed): its nearest existing ancestor
// must be a folder this process may write into. Checked before preparing, so that a typo
// fails in a millisecond, not after the mesh and coordinates are built.
std::string folder_problem(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path existing = folder.empty() ? fs::path(".") : folder;
  while (!fs::exists(existing, ec)) {
    if (!existing.has_relative_path() || existing.parent_path() == existing) break;
    existing = existing.parent_path();
    if (existing.empty()) existing = ".";
  }
  const std::string start =
      existing == folder || folder.empty()
          ? "writes into '" + existing.string() + "', which"
          : "needs folder '" + folder.string() + "', but '" + existing.string() + "'";
  if (!fs::is_directory(existing, ec)) return start + " is not a folder";
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    return start + " is not writable (" + std::strerror(errno) + ")";
  }
  return "";
}

MemoryForecast forecast_of(const RenderPlan& plan) {
  const MemoryEstimate& e = plan.estimate;
  MemoryForecast m;
  m.mesh_vertices = e.mesh_vertices;
  m.mesh_triangles = e.mesh_triangles;
  m.source_bytes = e.source;
  m.frame_bytes = e.frames;
  m.mesh_bytes = e.mesh;
  m.table_bytes = e.table;
  m.pose_basis_table = plan.coordinates.basis.has_value();
  m.basis_directions = plan.coordinates.basis ? plan.coordinates.basis->dimension() : 0;
  m.limit_bytes = plan.memory_limit;
  return m;
}

// The window `canvas: {size: fit}` chooses: it holds what every frame draws, so the scene
// is prepared (mesh and coordinates built) to find it.
Canvas fitted_canvas(const Scene& scene, const CheckOptions& options) {
  PrepareOptions preparing;
  preparing.memory_limit = options.memory_limit;
  return prepare(scene, preparing).canvas();
}

}  // namespace

std::string output_problem(const std::string& pattern, std::size_t frame_count, int first_frame) {
  if (!is_writable_image_path(pattern)) return "is not a .png, .exr, .tif or .jpg path";
  if (frame_count > 1 && !has_frame_placeholder(pattern)) {
    return "has no frame number placeholder (# or %04d), but " + std::to_string(frame_count) +
           " frames are rendered";
  }
  const std::string first = expand_frame_pattern(pattern, first_frame);
  return folder_problem(std::filesystem::path(first).parent_path());
}

CheckReport check_scene(const Scene& scene, const CheckOptions& options) {
  // What a render refuses before preparing: its frames cannot be written as the scene says.
  if (const std::string& pattern = scene.output.path; !pattern.empty()) {
    const std::vector<int>& frames = scene.timeline.frames;
    if (const std::string problem =
            output_problem(pattern, frames.size(), frames.empty() ? 0 : frames.front());
        !problem.empty()) {
      throw SceneError({Diagnostic{scene.file, location_of(scene, "output.path"),
                                   "output.path: '" + pattern + "' " + problem, "output.path"}});
    }
  }
  if (!scene.layers.empty()) {
    // Each layer's image and memory are checked when it is prepared; the canvas is the shot's.
    CheckReport report;
    if (scene.canvas.size) report.canvas = {(*scene.canvas.size)[0], (*scene.canvas.size)[1], {}};
    if (scene.canvas.fit) report.canvas = fitted_canvas(scene, options);
    report.depth = scene.output.depth;
    report.compression = scene.output.compression;
    return report;
  }
  Preflight preflight = preflight_scene(scene, SourceSize::any, options.memory_limit);
  if (preflight.problem) throw SceneError({std::move(*preflight.problem)});
  // SourceSize::any sizes every readable image, so the plan is there.
  const RenderPlan& plan = *preflight.plan;
  const RenderSettings& settings = plan.settings;
  CheckReport report;
  report.image_width = settings.source.width;
  report.image_height = settings.source.height;
  report.canvas = {settings.canvas_width, settings.canvas_height, settings.canvas_offset};
  if (scene.canvas.fit && !plan.memory_problem) report.canvas = fitted_canvas(scene, options);
  report.depth = settings.depth;
  report.compression = settings.compression;
  report.memory = forecast_of(plan);
  report.memory_problem = plan.memory_problem;
  return report;
}

}  // namespace morphox
