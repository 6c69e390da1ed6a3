#include "renderer/render/prepare.h"

#include <algorithm>
#include <new>
#include <stdexcept>

#include "core/geometry.h"
#include "core/parallel.h"
#include "morphox/load.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_maps.h"
#include "renderer/deform/build_coordinates.h"
#include "renderer/deform/green_map.h"
#include "renderer/deform/pose_basis.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_io.h"
#include "renderer/image/image_limits.h"
#include "renderer/render/refinement_poses.h"
#include "renderer/render/stopwatch.h"
#include "scene/scene_io.h"

namespace morphox {
namespace {

// Boundary edges of the triangles the frames draw from the prepared mesh (drawn_triangles, or
// the cage interior with exterior: clear, or all).
std::vector<MeshBoundaryEdge> drawn_boundary_edges(const PreparedScene& prepared) {
  const RestMesh& mesh = prepared.mesh;
  if (!prepared.drawn_triangles.empty()) {
    return mesh_boundary_edges(mesh.triangles, prepared.drawn_triangles);
  }
  if (prepared.settings.exterior == Exterior::deform) {
    return mesh_boundary_edges(mesh.triangles, {});
  }
  return mesh_boundary_edges(mesh.triangles, mesh.inside_cage);
}

}  // namespace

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

namespace {

// What a forward render's mesh and table are built from, decided once per prepare: the poses
// the mesh is refined for and the table's options; with the settings, the cache key.
struct TablePlan {
  std::vector<Pose> refinement_poses;
  CoordinateOptions coordinates;

  CoordinateCacheKey cache_key(const RenderSettings& settings, int width, int height) const {
    return {
        width,         height,           settings.rest_cage, settings.mapping, settings.exterior,
        settings.mesh, refinement_poses, &coordinates};
  }
};

TablePlan table_plan(const Scene& scene, const RenderSettings& settings,
                     const TimelineEvaluator& timeline) {
  return {refinement_poses_for(scene, settings, timeline),
          {settings.method, settings.green_open_edges, table_basis_for(settings, timeline)}};
}

}  // namespace

std::string cache_file_name_for(const Scene& scene, int source_width, int source_height) {
  const RenderSettings settings =
      resolve_render_settings(scene, {source_width, source_height}, scene.output.path);
  const TablePlan plan = table_plan(scene, settings, TimelineEvaluator(scene));
  return coordinate_cache_file_name(plan.cache_key(settings, source_width, source_height));
}

MemoryEstimate estimate_scene_memory(const Scene& scene, const RenderSettings& settings,
                                     const TimelineEvaluator& timeline) {
  const std::optional<PoseBasis> basis = table_basis_for(settings, timeline);
  return estimate_memory(settings, refinement_poses_for(scene, settings, timeline),
                         current_concurrency(), basis ? &*basis : nullptr);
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
  // The map criterion evaluates the poses' mean value maps at every checked point: all poses at
  // once, far edges through MeanValueMaps' expansion (several times faster on large cages).
  if (!options.poses.empty()) {
    options.min_spacing = kMapMinSpacing;
    const Box2 box = options.include_exterior ? Box2{options.domain_min, options.domain_max}
                                              : bounding_box(settings.rest_cage);
    const auto maps =
        std::make_shared<const MeanValueMaps>(settings.rest_cage, options.poses, box.lo, box.hi);
    options.pose_maps = [maps](Vec2 p, std::span<double> out) { maps->evaluate(p, out); };
    options.pose_map_error = maps->error_bound();
  }
  return options;
}

MeshOptions mesh_options_for(const Scene& scene, int source_width, int source_height) {
  return mesh_options_for(
      resolve_render_settings(scene, {source_width, source_height}, scene.output.path));
}

PreparedScene prepare_scene(const Scene& scene) {
  return prepare_scene(scene, nullptr);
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
                        " (--memory-limit)"};
}

void check_memory_budget(const Scene& scene, const MemoryEstimate& estimate, std::uint64_t limit) {
  if (std::optional<Diagnostic> problem = memory_budget_problem(scene, estimate, limit)) {
    throw SceneError({std::move(*problem)});
  }
}

namespace {

void enter(const PrepareControl& control, PreparePhase phase) {
  if (control.cancel && control.cancel->load()) throw Cancelled();
  if (control.on_phase) control.on_phase(phase);
}

}  // namespace

PreparedScene prepare_scene(const Scene& scene, CoordinateCache* cache, PrepareTimes* times,
                            std::uint64_t memory_limit) {
  return prepare_scene(scene, PrepareControl{cache, times, memory_limit, {}, nullptr});
}

PreparedScene prepare_scene(const Scene& scene, const PrepareControl& control) {
  const std::uint64_t memory_limit = control.memory_limit;
  if (!scene.image_colorspace.empty()) {
    if (std::string problem = colour_space_error(scene.image_colorspace); !problem.empty()) {
      throw SceneError({Diagnostic{scene.file, location_of(scene, "image_colorspace"),
                                   "image_colorspace: " + problem}});
    }
  }
  // Refused before the source is even read when its header gives the size.
  const std::uint64_t limit = memory_limit > 0 ? memory_limit : default_memory_limit();
  if (const std::optional<ImageSize> size = read_header_size(scene.image)) {
    // A header beyond what morphox reads at all is named as such, not as a memory estimate.
    if (const std::string problem = source_size_error(size->width, size->height);
        !problem.empty()) {
      throw SceneError({Diagnostic{scene.file, scene.image_location,
                                   "cannot read image '" + scene.image + "': " + problem}});
    }
    const RenderSettings settings = resolve_render_settings(scene, *size, scene.output.path);
    check_memory_budget(scene, estimate_scene_memory(scene, settings, TimelineEvaluator(scene)),
                        limit);
  }
  enter(control, PreparePhase::reading_image);
  Image source;
  const Stopwatch reading;
  try {
    source = read_source_image(scene.image, scene.image_colorspace);
  } catch (const ImageIoError& e) {
    throw SceneError({Diagnostic{scene.file, scene.image_location,
                                 "cannot read image '" + scene.image + "': " + e.what()}});
  }
  if (control.times) control.times->read += reading.seconds();
  PrepareControl rest = control;
  rest.memory_limit = limit;
  return prepare_scene(scene, std::move(source), rest);
}

PreparedScene prepare_scene(const Scene& scene, Image source) {
  return prepare_scene(scene, std::move(source), nullptr);
}

PreparedScene prepare_scene(const Scene& scene, Image source, CoordinateCache* cache,
                            PrepareTimes* times, std::uint64_t memory_limit) {
  return prepare_scene(scene, std::move(source),
                       PrepareControl{cache, times, memory_limit, {}, nullptr});
}

PreparedScene prepare_scene(const Scene& scene, Image source, const PrepareControl& control) {
  CoordinateCache* const cache = control.cache;
  const std::uint64_t memory_limit = control.memory_limit;
  PrepareTimes local;
  PrepareTimes& spent = control.times ? *control.times : local;
  PreparedScene prepared;
  prepared.source = std::move(source);
  const int source_width = prepared.source.width(), source_height = prepared.source.height();
  prepared.settings =
      resolve_render_settings(scene, {source_width, source_height}, scene.output.path);
  const RenderSettings& settings = prepared.settings;
  if (filter_uses_pyramid(settings.filter)) prepared.pyramid = build_mip_pyramid(prepared.source);
  prepared.timeline = TimelineEvaluator(scene);
  const bool forward = settings.mapping == Mapping::forward;
  const TablePlan plan = table_plan(scene, settings, prepared.timeline);
  const std::vector<Pose>& poses = plan.refinement_poses;
  const std::optional<PoseBasis>& basis = plan.coordinates.basis;
  prepared.memory_limit = memory_limit > 0 ? memory_limit : default_memory_limit();
  prepared.estimate =
      estimate_memory(settings, poses, current_concurrency(), basis ? &*basis : nullptr);
  check_memory_budget(scene, prepared.estimate, prepared.memory_limit);
  const CoordinateCacheKey cache_key = plan.cache_key(settings, source_width, source_height);
  bool loaded = false;
  if (forward && cache) {
    Stopwatch load;
    loaded = load_cached_coordinates(*cache, cache_key, prepared.mesh, prepared.table);
    spent.cache_load += load.seconds();
  }
  if (forward && !loaded) {
    enter(control, PreparePhase::building_mesh);
    Stopwatch phase;
    MeshOptions options = mesh_options_for(settings, poses);
    // What is left of the budget once the source and the frames are counted bounds the
    // mesh (and so its table): refining past it stops before the memory is spent.
    const MemoryEstimate& e = prepared.estimate;
    const std::uint64_t fixed = e.source + e.frames;
    const std::uint64_t per_vertex =
        bytes_per_mesh_vertex(settings.method, settings.rest_cage.size(),
                              criterion_values(settings, poses), basis ? &*basis : nullptr);
    options.max_vertices = std::max<std::uint64_t>(
        1, (prepared.memory_limit - std::min(fixed, prepared.memory_limit)) / per_vertex);
    RestMeshBuild built = build_rest_mesh_within(settings.rest_cage, options);
    if (!built.mesh) {
      // Refused on the field responsible, with what the mesh needed when it stopped.
      MemoryEstimate grown = e;
      grown.mesh_vertices = built.vertices_needed;
      grown.mesh = std::uint64_t(built.vertices_needed) * per_vertex;
      grown.table = 0;
      // The mesh stopped at the budget's share, so this exceeds the limit: the mesher's own
      // message is only a guard.
      if (std::optional<Diagnostic> problem =
              memory_budget_problem(scene, grown, prepared.memory_limit)) {
        throw SceneError({std::move(*problem)});
      }
      throw MeshTooLarge(built.vertices_needed, options.max_vertices);
    }
    prepared.mesh = std::move(*built.mesh);
    spent.mesh += phase.lap();
    enter(control, PreparePhase::computing_coordinates);
    phase.lap();
    // Green: each branch of the partial-cage map gets its own vertices first (green_map.h).
    const std::vector<int> branches =
        settings.method == CoordinateMethod::green
            ? split_green_branches(prepared.mesh, settings.rest_cage, settings.green_open_edges)
            : std::vector<int>{};
    prepared.table =
        build_coordinates(settings.rest_cage, prepared.mesh, plan.coordinates, branches);
    spent.coordinates += phase.lap();
    if (cache) {
      store_cached_coordinates(*cache, cache_key, prepared.mesh, prepared.table);
      spent.cache_store += phase.lap();
    }
  }
  if (forward && settings.green_partial()) {
    // Derived from the mesh geometry, so a cached mesh gives the same mask.
    const std::vector<int> branches =
        green_triangle_branches(prepared.mesh, settings.rest_cage, settings.green_open_edges);
    prepared.drawn_triangles.resize(branches.size());
    for (std::size_t t = 0; t < branches.size(); ++t) {
      prepared.drawn_triangles[t] = branches[t] != kGreenNotDrawn;
    }
  }
  if (forward) {
    prepared.boundary_edges = drawn_boundary_edges(prepared);
  }
  enter(control, PreparePhase::done);
  return prepared;
}

}  // namespace morphox

namespace morphox {

PreparedScene prepare_scene_explained(const Scene& scene, const PrepareControl& control) {
  const std::string doing = "preparing '" + scene.file + "' (image '" + scene.image + "', " +
                            std::to_string(scene.cage.size()) + "-vertex cage)";
  try {
    return prepare_scene(scene, control);
  } catch (const SceneError&) {
    throw;  // already located in the scene file
  } catch (const Cancelled&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw std::runtime_error(doing + ": out of memory");
  } catch (const std::exception& e) {
    throw std::runtime_error(doing + ": " + e.what());
  }
}

PrepareReport prepare_report(const PreparedScene& prepared, const CoordinateCache& cache,
                             bool cache_used, double seconds, const PrepareTimes& times) {
  PrepareReport report;
  report.seconds = seconds;
  report.times = times;
  report.cache_used = cache_used;
  report.cache_lookup = cache.lookup;
  report.cache_stored = cache.stored;
  report.cache_store_error = cache.store_error;
  report.mesh_vertices = prepared.mesh.vertices.size();
  report.mesh_triangles = prepared.mesh.triangles.size();
  report.table_bytes = prepared.table.bytes();
  report.pose_basis_table = prepared.table.basis.has_value();
  report.basis_directions = prepared.table.basis ? prepared.table.basis->dimension() : 0;
  report.estimated_bytes = prepared.estimate.total();
  report.memory_limit = prepared.memory_limit;
  return report;
}

}  // namespace morphox
