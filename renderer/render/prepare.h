#pragma once
/// Everything a render computes once and shares read-only between frames: the scene's render
/// settings, the linearised source, the rest-domain mesh, the coordinate table and the
/// timeline.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/image.h"
#include "morphox/report.h"
#include "morphox/scene.h"
#include "morphox/shot.h"
#include "renderer/deform/coordinate_table.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/mip_pyramid.h"
#include "renderer/raster/silhouette.h"
#include "renderer/render/memory_estimate.h"
#include "renderer/render/preflight.h"
#include "renderer/render/render_settings.h"
#include "scene/timeline.h"

namespace morphox {

/// Built for its `settings`: frames rendered from it use those and nothing else.
struct PreparedScene {
  RenderSettings settings;
  Image source;        ///< linear, premultiplied RGBA
  MipPyramid pyramid;  ///< levels 1… of `source`; built when the filter reads it (ewa, adaptive)
  RestMesh mesh;       ///< empty for mapping: inverse
  CoordinateTable table;       ///< the mesh vertices' coordinates, or their pose-basis maps
  TimelineEvaluator timeline;  ///< pose at any frame and the resolved key poses
  /// Per mesh triangle, whether it is drawn when that is not just inside_cage / exterior:
  /// Green partial cages (the cage interior and the regions beyond the open edges). Empty
  /// otherwise.
  std::vector<bool> drawn_triangles;
  /// The edges of the drawn triangles that bound the drawn region (antialiased silhouettes;
  /// forward mapping).
  std::vector<MeshBoundaryEdge> boundary_edges;
  /// The memory estimate the scene was checked against before the mesh and table were built,
  /// and the budget it was checked against.
  MemoryEstimate estimate;
  std::uint64_t memory_limit = 0;
};

/// Reads the source and builds the mesh and table. A missing or unreadable image throws
/// SceneError pointing at `image:`; other failures throw std::runtime_error.
PreparedScene prepare_scene(const Scene& scene);

/// Same, for an already-loaded source (tests, benchmarks).
PreparedScene prepare_scene(const Scene& scene, Image source);

struct CoordinateCache;

/// How prepare_scene runs, for the callers that need more than the scene.
struct PrepareControl {
  /// The mesh and table come from this cache when it holds a valid entry, and are stored
  /// there otherwise; nullptr = no cache.
  CoordinateCache* cache = nullptr;
  /// When given, the phases' wall times are added to it.
  PrepareTimes* times = nullptr;
  /// Bytes the render may use (0 = default_memory_limit()).
  std::uint64_t memory_limit = 0;
  /// Called as each phase starts.
  std::function<void(PreparePhase)> on_phase;
  /// Polled between the phases and within each (core/cancel.h): set, prepare_scene throws
  /// Cancelled within milliseconds, but for CGAL's insertion of the mesh's seeds and Eigen's
  /// numeric factorization, which run to their end first.
  const std::atomic<bool>* cancel = nullptr;
  /// Called as each step starts (PrepareOptions::on_step).
  std::function<void(std::string_view)> on_step;
  /// The scene will be drawn at poses beyond its keys' combinations (a shot's layer carried by
  /// its parent): its table is kept in coordinate form (plan_render).
  bool poses_beyond_keys = false;
};

/// prepare_scene, with every failure but a SceneError or Cancelled rethrown as a
/// std::runtime_error naming the scene ("preparing 'a.yaml' (image 'a.png', 12-vertex cage):
/// …"): the libraries below (CGAL, Eigen, the coordinate routines) say only what went wrong.
PreparedScene prepare_scene_explained(const Scene& scene, const PrepareControl& control);

/// The report of a preparation that took `seconds` with the phase `times`: what `prepared`
/// holds and what happened to `cache` (used when `cache_used`).
PrepareReport prepare_report(const PreparedScene& prepared, const CoordinateCache& cache,
                             bool cache_used, double seconds, const PrepareTimes& times);

/// prepare_scene as `control` says (the overloads below are shorthands for it).
PreparedScene prepare_scene(const Scene& scene, const PrepareControl& control);
PreparedScene prepare_scene(const Scene& scene, Image source, const PrepareControl& control);

/// Same, taking the mesh and table from `cache` (coordinate_cache.h) when it holds a valid
/// entry and storing them there otherwise; cache = nullptr builds them as above. When `times`
/// is given, the phases' wall times are added to it. memory_limit: bytes the render may use
/// (0 = default_memory_limit()); a scene whose estimate (memory_estimate.h) exceeds it, or
/// whose mesh outgrows it while refining, throws SceneError on the responsible field before
/// the memory is allocated.
PreparedScene prepare_scene(const Scene& scene, CoordinateCache* cache,
                            PrepareTimes* times = nullptr, std::uint64_t memory_limit = 0);
PreparedScene prepare_scene(const Scene& scene, Image source, CoordinateCache* cache,
                            PrepareTimes* times = nullptr, std::uint64_t memory_limit = 0);

}  // namespace morphox
