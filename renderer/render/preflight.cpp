#include "renderer/render/preflight.h"

#include <memory>
#include <utility>

#include "core/geometry.h"
#include "core/parallel.h"
#include "morphox/load.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_maps.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_limits.h"
#include "renderer/render/refinement_poses.h"
#include "scene/scene_io.h"

namespace morphox {

std::vector<Pose> refinement_poses_for(const Scene& scene, const RenderSettings& settings,
                                       const TimelineEvaluator& timeline) {
  // Harmonic: see mesh_options_for. Green partial cages: beyond the open edges the map is the
  // continuation, which the mean value map of the poses does not predict (measured 0.29 px).
  if (settings.mapping != Mapping::forward || settings.method == CoordinateMethod::harmonic ||
      settings.green_partial()) {
    return {};
  }
  return refinement_poses(scene, timeline);
}

std::optional<PoseBasis> table_basis_for(const RenderSettings& settings,
                                         const TimelineEvaluator& timeline) {
  // An ARAP segment's frames are no combinations of the keys.
  if (settings.mapping != Mapping::forward || !timeline.poses_are_key_combinations()) {
    return std::nullopt;
  }
  return table_pose_basis(settings.method, settings.rest_cage, timeline.key_poses());
}

MeshOptions coordinate_mesh_options(const CoordinateSpec& spec) {
  MeshOptions options;
  static_cast<MeshSettings&>(options) = spec.mesh;
  std::vector<Vec2> cage = spec.cage;
  // Mesh sizes are driven by mean value coordinates for every method: they share the
  // singular behaviour at cage vertices that makes the mesh fine there.
  options.coordinates = [cage](Vec2 p, std::span<double> out) {
    mean_value_coordinates(cage, p, out);
  };
  const bool harmonic = spec.method == CoordinateMethod::harmonic;
  options.grade_singular_vertices = harmonic;
  options.check_sharp_vertices = !harmonic;
  // The mean value check would refine for the wrong function: harmonic meshes use the
  // a-priori sizes (the mean value ones away from the vertices, the singular grading at them).
  options.refine_a_posteriori = !harmonic;
  return options;
}

MeshOptions mesh_options_for(const RenderSettings& settings) {
  MeshOptions options = coordinate_mesh_options(settings.coordinate_spec());
  // Green partial cages draw the regions beyond their open edges too (docs/math.md §3.5).
  options.include_exterior = settings.exterior == Exterior::deform || settings.green_partial();
  // The exterior domain is the source rectangle, grown to hold the whole cage.
  const Box2 domain = bounding_box(
      settings.rest_cage,
      Box2{{0.0, 0.0}, {double(settings.source.width), double(settings.source.height)}});
  options.domain_min = domain.lo;
  options.domain_max = domain.hi;
  return options;
}

MeshOptions mesh_options_for(const RenderSettings& settings, std::vector<Pose> poses) {
  MeshOptions options = mesh_options_for(settings);
  // Harmonic meshes are FEM meshes: their error is the solve's, which the mean value map of
  // the poses does not predict (measured: 0.2 px on examples/05 with pose-driven sizes), so
  // they keep the coordinate criterion's a-priori sizes.
  if (settings.method == CoordinateMethod::harmonic) return options;
  options.poses = std::move(poses);
  // Next to a reflex vertex of interior angle θ the map's interpolation error falls only as
  // h^(π/θ) (h^0.51 at the 354° valleys of a zig-zag ring), so the check may need edges far
  // below the coordinate criterion's floor to meet the tolerance: at 0.05 px the 1080p/512 ring
  // kept 0.13 px errors there (docs/math.md §4.2).
  if (!options.poses.empty()) options.min_spacing = kMapMinSpacing;
  return options;
}

void add_pose_maps(MeshOptions& options, std::span<const Vec2> rest_cage) {
  if (options.poses.empty()) return;
  const Box2 box = options.include_exterior ? Box2{options.domain_min, options.domain_max}
                                            : bounding_box(rest_cage);
  const auto maps = std::make_shared<const MeanValueMaps>(rest_cage, options.poses, box.lo, box.hi);
  options.pose_maps = [maps](Vec2 p, std::span<double> out) { maps->evaluate(p, out); };
  options.pose_map_error = maps->error_bound();
}

MeshOptions mesh_options_for(const Scene& scene, int source_width, int source_height) {
  return mesh_options_for(
      resolve_render_settings(scene, {source_width, source_height}, scene.output.path));
}

std::optional<Diagnostic> memory_budget_problem(const Scene& scene, const MemoryEstimate& estimate,
                                                std::uint64_t limit) {
  if (estimate.total() <= limit) return std::nullopt;
  const std::string field = estimate.responsible_field(scene.canvas.size.has_value());
  std::string detail;
  if (field == "canvas.size" || field == "image") {
    detail = format_bytes(estimate.frames) + " for the frames in flight and " +
             format_bytes(estimate.source) + " for the source";
  } else {
    detail = format_bytes(estimate.mesh + estimate.table) + " for a mesh of about " +
             std::to_string(estimate.mesh_vertices) + " vertices with its " +
             format_bytes(estimate.table) + " table, for a cage of " +
             std::to_string(scene.cage.size()) + " vertices";
  }
  const SourceLocation location = field == "image"  ? scene.image_location
                                  : field == "cage" ? scene.cage_location
                                                    : location_of(scene, field);
  return Diagnostic{scene.file, location,
                    field + ": the render would need about " + format_bytes(estimate.total()) +
                        " (" + detail + "), more than the memory limit of " + format_bytes(limit) +
                        " (--memory-limit)",
                    field};
}

CoordinateCacheKey RenderPlan::cache_key() const {
  return {settings.rest_cage, &mesh, &coordinates};
}

RenderPlan plan_render(const Scene& scene, ImageSize source, std::uint64_t memory_limit,
                       bool poses_beyond_keys) {
  RenderPlan plan;
  plan.settings = resolve_render_settings(scene, source, scene.output.path);
  const RenderSettings& settings = plan.settings;
  plan.timeline = TimelineEvaluator(scene);
  if (settings.mapping == Mapping::forward) {
    plan.mesh = mesh_options_for(settings, refinement_poses_for(scene, settings, plan.timeline));
  }
  plan.coordinates = {settings.method, settings.green_open_edges,
                      poses_beyond_keys ? std::nullopt : table_basis_for(settings, plan.timeline)};
  const std::optional<PoseBasis>& basis = plan.coordinates.basis;
  plan.estimate =
      estimate_memory(settings, plan.mesh.poses, current_concurrency(), basis ? &*basis : nullptr);
  plan.memory_limit = memory_limit > 0 ? memory_limit : default_memory_limit();
  plan.memory_problem = memory_budget_problem(scene, plan.estimate, plan.memory_limit);
  return plan;
}

namespace {

Diagnostic image_problem(const Scene& scene, const std::string& why) {
  return {scene.file, scene.image_location, "cannot read image '" + scene.image + "': " + why,
          "image"};
}

}  // namespace

std::optional<Diagnostic> not_yet_renderable(const Scene& scene) {
  // The single-image pipeline would render it wrong (a layered scene has no top-level image or
  // cage): a shot is prepared layer by layer (prepare_layered_shot), and the commands that read
  // one image's cage refuse it here.
  if (!scene.layers.empty()) {
    return Diagnostic{scene.file, location_of(scene, "layers"),
                      "layers: a scene with layers is prepared as a shot, layer by layer, not "
                      "as one image",
                      "layers"};
  }
  return std::nullopt;
}

Preflight preflight_scene(const Scene& scene, SourceSize size_from, std::uint64_t memory_limit,
                          bool poses_beyond_keys) {
  Preflight result;
  if (std::optional<Diagnostic> problem = not_yet_renderable(scene)) {
    result.problem = std::move(problem);
    return result;
  }
  // An unreadable image is the scene's problem, located at `image:` (the size readers say
  // why only by throwing; the header reader for a header no reader should be given).
  try {
    result.source = size_from == SourceSize::any ? read_image_size(scene.image, scene.image_layer)
                                                 : read_header_size(scene.image, scene.image_layer);
  } catch (const ImageIoError& e) {
    result.problem = image_problem(scene, e.what());
    return result;
  }
  if (!scene.image_colorspace.empty()) {
    if (std::string problem = colour_space_error(scene.image_colorspace); !problem.empty()) {
      result.problem = Diagnostic{scene.file, location_of(scene, "image_colorspace"),
                                  "image_colorspace: " + problem, "image_colorspace"};
      return result;
    }
  }
  // A size beyond what morphox reads at all is named as such, not as a memory estimate.
  if (result.source) {
    if (const std::string problem = source_size_error(result.source->width, result.source->height);
        !problem.empty()) {
      result.problem = image_problem(scene, problem);
      return result;
    }
  }
  if (result.source) {
    result.plan = plan_render(scene, *result.source, memory_limit, poses_beyond_keys);
  }
  return result;
}

std::string cache_file_name_for(const Scene& scene, int source_width, int source_height) {
  const RenderPlan plan = plan_render(scene, {source_width, source_height}, 0);
  return coordinate_cache_file_name(plan.cache_key());
}

}  // namespace morphox
