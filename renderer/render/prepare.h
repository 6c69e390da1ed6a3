#pragma once
/// Everything a render computes once and shares read-only between frames: the linearised
/// source, the rest-domain mesh, the coordinate table and the resolved key poses.

#include <string>
#include <vector>

#include "renderer/deform/coordinate_table.h"
#include "renderer/image/image.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/mip_pyramid.h"
#include "renderer/raster/silhouette.h"
#include "scene/scene.h"
#include "scene/timeline.h"

namespace morphox {

struct PreparedScene {
  Image source;        ///< linear, premultiplied RGBA
  MipPyramid pyramid;  ///< levels 1… of `source`; built when sampling.filter is ewa
  int canvas_width = 0;
  int canvas_height = 0;
  RestMesh mesh;                ///< empty for mapping: inverse
  CoordinateTable table;        ///< coordinates of the mesh vertices against the rest cage
  std::vector<Pose> key_poses;  ///< resolved key poses (scene.timeline.keys order)
  TimelineEvaluator timeline;   ///< pose at any frame (ARAP and spline setup done once)
  /// Per mesh triangle, whether it is drawn when that is not just inside_cage / exterior:
  /// Green partial cages (the cage interior and the regions beyond the open edges). Empty
  /// otherwise.
  std::vector<bool> drawn_triangles;
  /// The edges of the drawn triangles that bound the drawn region (antialiased silhouettes),
  /// for the scene's exterior setting `boundary_exterior` (forward mapping).
  std::vector<MeshBoundaryEdge> boundary_edges;
  Exterior boundary_exterior = Exterior::deform;
};

/// Boundary edges of the triangles `scene` draws from `prepared`'s mesh (drawn_triangles, or
/// the cage interior with exterior: clear, or all).
std::vector<MeshBoundaryEdge> drawn_boundary_edges(const PreparedScene& prepared,
                                                   const Scene& scene);

/// Mesh options the scene asks for (domain, spacing, tolerance, refinement driver).
MeshOptions mesh_options_for(const Scene& scene, int source_width, int source_height);

/// Reads the source and builds the mesh and table. A missing or unreadable image throws
/// SceneError pointing at `image:`; other failures throw std::runtime_error.
PreparedScene prepare_scene(const Scene& scene);

/// Same, for an already-loaded source (tests, benchmarks).
PreparedScene prepare_scene(const Scene& scene, Image source);

struct CoordinateCache;

/// Same, taking the mesh and table from `cache` (coordinate_cache.h) when it holds a valid
/// entry and storing them there otherwise; cache = nullptr builds them as above.
PreparedScene prepare_scene(const Scene& scene, CoordinateCache* cache);
PreparedScene prepare_scene(const Scene& scene, Image source, CoordinateCache* cache);

}  // namespace morphox
