#include "renderer/render/prepare.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <utility>

#include "core/cancel.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/deform/build_coordinates.h"
#include "renderer/deform/green_map.h"
#include "renderer/image/image_io.h"
#include "renderer/render/stopwatch.h"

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

PreparedScene prepare_scene(const Scene& scene) {
  return prepare_scene(scene, nullptr);
}

namespace {

void enter(const PrepareControl& control, PreparePhase phase) {
  throw_if_cancelled(control.cancel);
  if (control.on_phase) control.on_phase(phase);
}

// A step of a phase (PrepareOptions::on_step), after a poll.
void step(const PrepareControl& control, std::string_view name) {
  throw_if_cancelled(control.cancel);
  if (control.on_step) control.on_step(name);
}

// What the steps of `control` become inside the mesher and the coordinate builders: their
// names under `prefix` ("mesh: triangulation").
std::function<void(std::string_view)> steps_under(const PrepareControl& control,
                                                  std::string prefix) {
  if (!control.on_step) return {};
  return [&control, prefix = std::move(prefix)](std::string_view name) {
    control.on_step(prefix + std::string(name));
  };
}

}  // namespace

PreparedScene prepare_scene(const Scene& scene, CoordinateCache* cache, PrepareTimes* times,
                            std::uint64_t memory_limit) {
  return prepare_scene(scene, PrepareControl{cache, times, memory_limit, {}, nullptr, {}});
}

namespace {

// Builds what `plan` describes for `source` (its size planned for): the budget check, the mip
// pyramid, the mesh and table (or the cache's), the drawn triangles and their boundary.
PreparedScene prepare_planned(const Scene& scene, Image source, RenderPlan plan,
                              const PrepareControl& control) {
  if (plan.memory_problem) throw SceneError({std::move(*plan.memory_problem)});
  CoordinateCache* const cache = control.cache;
  PrepareTimes local;
  PrepareTimes& spent = control.times ? *control.times : local;
  PreparedScene prepared;
  prepared.source = std::move(source);
  prepared.settings = plan.settings;
  prepared.timeline = std::move(plan.timeline);
  prepared.estimate = plan.estimate;
  prepared.memory_limit = plan.memory_limit;
  const RenderSettings& settings = prepared.settings;
  if (filter_uses_pyramid(settings.filter)) {
    step(control, "mip pyramid");
    prepared.pyramid = build_mip_pyramid(prepared.source);
  }
  const bool forward = settings.mapping == Mapping::forward;
  const std::optional<PoseBasis>& basis = plan.coordinates.basis;
  const CoordinateCacheKey cache_key = plan.cache_key();
  bool loaded = false;
  if (forward && cache) {
    step(control, "coordinate cache load");
    Stopwatch load;
    loaded =
        load_cached_coordinates(*cache, cache_key, prepared.mesh, prepared.table, control.cancel);
    spent.cache_load += load.seconds();
  }
  if (forward && !loaded) {
    enter(control, PreparePhase::building_mesh);
    Stopwatch phase;
    MeshOptions options = plan.mesh;
    add_pose_maps(options, settings.rest_cage);
    options.cancel = control.cancel;
    options.on_step = steps_under(control, "mesh: ");
    // What is left of the budget once the source and the frames are counted bounds the
    // mesh (and so its table): refining past it stops before the memory is spent.
    const MemoryEstimate& e = prepared.estimate;
    const std::uint64_t fixed = e.source + e.frames;
    const std::uint64_t per_vertex =
        bytes_per_mesh_vertex(settings.method, settings.rest_cage.size(),
                              criterion_values(settings, options.poses), basis ? &*basis : nullptr);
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
    CoordinateOptions coordinates = plan.coordinates;
    coordinates.cancel = control.cancel;
    coordinates.on_step = steps_under(control, "");
    prepared.table = build_coordinates(settings.rest_cage, prepared.mesh, coordinates, branches);
    spent.coordinates += phase.lap();
    if (cache) {
      step(control, "coordinate cache store");
      store_cached_coordinates(*cache, cache_key, prepared.mesh, prepared.table, control.cancel);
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

}  // namespace

PreparedScene prepare_scene(const Scene& scene, const PrepareControl& control) {
  // Refused before the source is even read when its header gives the size.
  Preflight preflight =
      preflight_scene(scene, SourceSize::header, control.memory_limit, control.poses_beyond_keys);
  if (preflight.problem) throw SceneError({std::move(*preflight.problem)});
  if (preflight.plan && preflight.plan->memory_problem) {
    throw SceneError({std::move(*preflight.plan->memory_problem)});
  }
  enter(control, PreparePhase::reading_image);
  step(control, "reading image");
  Image source;
  const Stopwatch reading;
  try {
    source =
        read_source_image(scene.image, scene.image_colorspace, scene.image_layer, control.cancel);
  } catch (const ImageIoError& e) {  // the reader says why only by throwing
    throw SceneError({Diagnostic{scene.file, scene.image_location,
                                 "cannot read image '" + scene.image + "': " + e.what(), "image"}});
  }
  if (control.times) control.times->read += reading.seconds();
  // The header's plan, unless the pixels read have another size than it said.
  const ImageSize size{source.width(), source.height()};
  RenderPlan plan = preflight.plan && preflight.source->width == size.width &&
                            preflight.source->height == size.height
                        ? std::move(*preflight.plan)
                        : plan_render(scene, size, control.memory_limit, control.poses_beyond_keys);
  return prepare_planned(scene, std::move(source), std::move(plan), control);
}

PreparedScene prepare_scene(const Scene& scene, Image source) {
  return prepare_scene(scene, std::move(source), nullptr);
}

PreparedScene prepare_scene(const Scene& scene, Image source, CoordinateCache* cache,
                            PrepareTimes* times, std::uint64_t memory_limit) {
  return prepare_scene(scene, std::move(source),
                       PrepareControl{cache, times, memory_limit, {}, nullptr, {}});
}

PreparedScene prepare_scene(const Scene& scene, Image source, const PrepareControl& control) {
  if (std::optional<Diagnostic> problem = not_yet_renderable(scene)) throw SceneError({*problem});
  RenderPlan plan = plan_render(scene, {source.width(), source.height()}, control.memory_limit,
                                control.poses_beyond_keys);
  return prepare_planned(scene, std::move(source), std::move(plan), control);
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
