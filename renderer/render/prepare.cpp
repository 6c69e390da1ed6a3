#include "renderer/render/prepare.h"

#include <algorithm>

#include "core/geometry.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/deform/build_coordinates.h"
#include "renderer/deform/green_map.h"
#include "renderer/image/image_io.h"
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

MeshOptions mesh_options_for(const RenderSettings& settings, int source_width, int source_height) {
  MeshOptions options;
  options.spacing = settings.mesh.spacing;
  options.tolerance = settings.mesh.tolerance;
  // Green partial cages draw the regions beyond their open edges too (docs/math.md §3.5).
  options.include_exterior = settings.exterior == Exterior::deform || settings.green_partial();
  // The exterior domain is the source rectangle, grown to hold the whole cage.
  const Box2 domain = bounding_box(settings.rest_cage,
                                   Box2{{0.0, 0.0}, {double(source_width), double(source_height)}});
  options.domain_min = domain.lo;
  options.domain_max = domain.hi;
  std::vector<Vec2> cage = settings.rest_cage;
  // Mesh sizes are driven by mean value coordinates for every method: they share the
  // singular behaviour at cage vertices that makes the mesh fine there.
  options.coordinates = [cage](Vec2 p, std::span<double> out) {
    mean_value_coordinates(cage, p, out);
  };
  const bool harmonic = settings.method == CoordinateMethod::harmonic;
  options.grade_singular_vertices = harmonic;
  options.check_sharp_vertices = !harmonic;
  // The mean value check would refine for the wrong function: harmonic meshes use the
  // a-priori sizes (the mean value ones away from the vertices, the singular grading at them).
  options.refine_a_posteriori = !harmonic;
  return options;
}

MeshOptions mesh_options_for(const Scene& scene, int source_width, int source_height) {
  return mesh_options_for(render_settings_for(scene, source_width, source_height), source_width,
                          source_height);
}

PreparedScene prepare_scene(const Scene& scene) {
  return prepare_scene(scene, nullptr);
}

PreparedScene prepare_scene(const Scene& scene, CoordinateCache* cache, PrepareTimes* times) {
  if (!scene.image_colorspace.empty()) {
    if (std::string problem = colour_space_error(scene.image_colorspace); !problem.empty()) {
      throw SceneError{{Diagnostic{scene.file, location_of(scene, "image_colorspace"),
                                   "image_colorspace: " + problem}}};
    }
  }
  Image source;
  const Stopwatch reading;
  try {
    source = read_source_image(scene.image, scene.image_colorspace);
  } catch (const ImageIoError& e) {
    throw SceneError{{Diagnostic{scene.file, scene.image_location,
                                 "cannot read image '" + scene.image + "': " + e.what()}}};
  }
  if (times) times->read += reading.seconds();
  return prepare_scene(scene, std::move(source), cache, times);
}

PreparedScene prepare_scene(const Scene& scene, Image source) {
  return prepare_scene(scene, std::move(source), nullptr);
}

PreparedScene prepare_scene(const Scene& scene, Image source, CoordinateCache* cache,
                            PrepareTimes* times) {
  PrepareTimes local;
  PrepareTimes& spent = times ? *times : local;
  PreparedScene prepared;
  prepared.source = std::move(source);
  const int source_width = prepared.source.width, source_height = prepared.source.height;
  prepared.settings = render_settings_for(scene, source_width, source_height);
  const RenderSettings& settings = prepared.settings;
  if (filter_uses_pyramid(settings.filter)) prepared.pyramid = build_mip_pyramid(prepared.source);
  prepared.timeline = TimelineEvaluator(scene);
  const bool forward = settings.mapping == Mapping::forward;
  bool loaded = false;
  if (forward && cache) {
    Stopwatch load;
    loaded = load_cached_coordinates(*cache, scene, source_width, source_height, prepared.mesh,
                                     prepared.table);
    spent.cache_load += load.seconds();
  }
  if (forward && !loaded) {
    Stopwatch phase;
    prepared.mesh = build_rest_mesh(settings.rest_cage,
                                    mesh_options_for(settings, source_width, source_height));
    spent.mesh += phase.lap();
    prepared.table = build_coordinates(settings.rest_cage, prepared.mesh,
                                       {settings.method, settings.green_open_edges});
    spent.coordinates += phase.lap();
    if (cache) {
      store_cached_coordinates(*cache, scene, source_width, source_height, prepared.mesh,
                               prepared.table);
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
  return prepared;
}

}  // namespace morphox
