#pragma once
/// What is decided about a render before anything large is read or built, in one place for
/// prepare_scene and `morphox check` (check_scene, morphox/check.h): the source's size and the
/// problems of the image, then the plan of the render for that size — its settings, timeline,
/// the options its mesh and table are built with, and the memory estimate they are checked
/// against.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/scene.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/deform/build_coordinates.h"
#include "renderer/deform/pose_basis.h"
#include "renderer/image/image_io.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/render/memory_estimate.h"
#include "renderer/render/render_settings.h"
#include "scene/timeline.h"

namespace morphox {

/// A render of a scene planned for a source of a known size: everything prepare_scene decides
/// before it reads pixels or builds a mesh, each decided once.
struct RenderPlan {
  RenderSettings settings;     ///< resolve_render_settings for the scene's own output.path
  TimelineEvaluator timeline;  ///< pose at any frame and the resolved key poses
  /// Forward mapping: the options the rest mesh is built with (mesh_options_for the settings
  /// and the refinement poses, MeshOptions::poses), but for what prepare adds when it builds:
  /// the far-field pose maps (add_pose_maps) and the vertex budget. Empty poses for inverse
  /// mapping, which builds no rest mesh.
  MeshOptions mesh;
  /// Forward mapping: what the table is built with (method, Green open edges, pose basis).
  CoordinateOptions coordinates;
  /// The estimate of the render's peak memory, one frame per thread.
  MemoryEstimate estimate;
  std::uint64_t memory_limit = 0;  ///< the budget: the one asked for, or default_memory_limit()
  /// Set when `estimate` exceeds `memory_limit`: prepare's refusal, on the responsible field.
  std::optional<Diagnostic> memory_problem;

  /// The coordinate cache key of the mesh and table built from this plan: `mesh` and
  /// `coordinates` as handed to build_rest_mesh and build_coordinates (views into the plan).
  CoordinateCacheKey cache_key() const;
};

/// Plans a render of `scene` (loaded, validated, its cage resolved) for a source of `source`
/// size under `memory_limit` bytes (0 = default_memory_limit()): resolve_render_settings, the
/// timeline, the refinement poses, the table's form and the estimate. `poses_beyond_keys`: the
/// frames will be drawn at poses that are no combinations of the scene's keys (a shot's layer
/// carried by its parent), so the table keeps its coordinate form (a pose basis spans only the
/// keys; any other pose would be evaluated directly, a harmonic solve per frame).
RenderPlan plan_render(const Scene& scene, ImageSize source, std::uint64_t memory_limit,
                       bool poses_beyond_keys = false);

/// How preflight_scene learns the source's size.
enum class SourceSize {
  /// From a PNG's or EXR's header only (or, for Scene::image_layer, the layered file's
  /// structure); other formats are sized when their pixels are read (prepare_scene, which reads
  /// them next).
  header,
  /// Also through the image module for other formats (check, which reads no pixels).
  any,
};

/// What preflight_scene found.
struct Preflight {
  std::optional<ImageSize> source;  ///< unset: SourceSize::header and no header to read it from
  std::optional<RenderPlan> plan;   ///< the plan for `source`, when it is known
  /// The first problem that leaves the scene unrenderable: an image that cannot be read
  /// (SourceSize::any), one larger than morphox reads (image_limits.h), an unknown
  /// image_colorspace. The plan's memory_problem is not one (check reports it as a figure).
  std::optional<Diagnostic> problem;
};

/// Why the single-image pipeline cannot render `scene` although it is valid: a scene with
/// `layers` (located at `layers`; prepare_layered_shot prepares it). Nothing when it can.
/// preflight_scene and prepare_scene call it. A `canvas: {size: fit}` scene is prepared with the
/// source's size and then fitted (canvas_fit.h).
std::optional<Diagnostic> not_yet_renderable(const Scene& scene);

/// The checks before a render reads its source's pixels, in order, stopping at the first
/// problem: not_yet_renderable, the source's size (as `size_from` says; with SourceSize::any an
/// unreadable image, or a header beyond the limits, is the problem), image_colorspace, the size's
/// limits (image_limits.h), then plan_render for that size. Throws ImageModuleError when a check
/// needs the image module (a format other than PNG and EXR with SourceSize::any, an OCIO colour
/// space) and it cannot be loaded. `poses_beyond_keys` as for plan_render.
Preflight preflight_scene(const Scene& scene, SourceSize size_from, std::uint64_t memory_limit,
                          bool poses_beyond_keys = false);

/// Why a render of `scene` whose memory `estimate` exceeds `limit` is refused, located at the
/// responsible field (MemoryEstimate::responsible_field); nothing when it fits.
std::optional<Diagnostic> memory_budget_problem(const Scene& scene, const MemoryEstimate& estimate,
                                                std::uint64_t limit);

/// The poses the forward mesh of `settings` is refined for (refinement_poses.h); empty for
/// harmonic scenes (coordinate criterion), Green partial cages and inverse mapping (no rest
/// mesh).
std::vector<Pose> refinement_poses_for(const Scene& scene, const RenderSettings& settings,
                                       const TimelineEvaluator& timeline);

/// The pose basis of the render's table (table_pose_basis of the timeline), or nullopt for a
/// coordinate table (and for inverse mapping, which has no table).
std::optional<PoseBasis> table_basis_for(const RenderSettings& settings,
                                         const TimelineEvaluator& timeline);

/// The coordinate cache entry's file name (coordinate_cache.h) that prepare_scene looks up for
/// `scene` with a source of source_width × source_height.
std::string cache_file_name_for(const Scene& scene, int source_width, int source_height);

/// Mesh options of the coordinate family `spec` with the pose-independent coordinate criterion
/// (spacing, tolerance, the refinement driver for the method), meshing the cage interior only:
/// the mesh CoordinateSampler solves harmonic coordinates on, and (with the pose's own
/// coordinates) each pose's mesh of harmonic inverse mapping.
MeshOptions coordinate_mesh_options(const CoordinateSpec& spec);

/// Same, with the domain the settings draw: the exterior too for exterior: deform and Green
/// partial cages, over the source rectangle grown to hold the cage.
MeshOptions mesh_options_for(const RenderSettings& settings);

/// Smallest edge the map criterion may create, pixels (the coordinate criterion stops at
/// MeshOptions' default, 0.05).
inline constexpr double kMapMinSpacing = 0.01;

/// Same, refined for the map of `poses` to settings.mesh.map_tolerance output pixels
/// (refinement_poses_for): the forward render's mesh, to be built with add_pose_maps. Harmonic
/// scenes ignore the poses.
MeshOptions mesh_options_for(const RenderSettings& settings, std::vector<Pose> poses);

/// Adds to `options` (with poses, from mesh_options_for) the evaluation of all its poses' mean
/// value maps at once that the map criterion checks every point with (MeanValueMaps: far edges
/// through an expansion, several times faster on large cages) and its error bound. The maps are
/// a function of `rest_cage`, the poses and the domain, so the options' key is unchanged.
void add_pose_maps(MeshOptions& options, std::span<const Vec2> rest_cage);

/// mesh_options_for the settings of `scene` with a source of the given size, without poses
/// (tests, benchmarks).
MeshOptions mesh_options_for(const Scene& scene, int source_width, int source_height);

}  // namespace morphox
