#pragma once
// Internal to renderer/mesh: the CGAL triangulation types of build_rest_mesh and the seed
// points it starts from. Not part of the public interface.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/mesh/size_field.h"

namespace morphox::mesh_detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

struct VertexInfo {
  // Sequence number of the vertex (seed points first, then refinement points in insertion
  // order); indexes the per-vertex arrays of the build.
  int id = -1;
};

struct FaceInfo {
  // -1 unvisited, 0 outside the cage, 1 inside.
  signed char inside_cage = -1;
  // Last refinement round that listed this face.
  int round = -1;
};

using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// The only constraints are the edges of a simple polygon: they never cross.
using Triangulation =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using VertexHandle = Triangulation::Vertex_handle;
using FaceHandle = Triangulation::Face_handle;

inline Vec2 to_vec2(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

/// Parameters of points on cage edges. Where both ends of an edge lie on the rasterizer's
/// 1/256 px grid (integer pixel coordinates, say), t is rounded to the points of that grid on
/// the edge: the points are then exactly on the edge before and after snapping, so a pixel
/// centre on a cage edge is on a mesh edge too and the fill rule alone decides it. Elsewhere t
/// is rounded to a multiple of 2⁻³⁰ (exact on axis-aligned and dyadic edges).
class EdgeParameters {
 public:
  EdgeParameters(std::span<const Vec2> cage, double resolution);
  /// t rounded as above; may return 0 or 1.
  double round(int edge, double t) const;

 private:
  std::vector<double> steps_;  // per edge: grid points on it, or 2³⁰
};

/// The points the triangulation starts from.
struct Seeds {
  /// The n cage vertices first (user order, exact), then the points on cage edge 0, edge 1, …
  /// (each edge's in increasing t), then everything else.
  std::vector<Vec2> points;
  std::vector<CageLocation> locations;  ///< per point; edge −1 off the cage
  /// Points of cage edge j (excluding its end vertices): [edge_start[j], edge_start[j + 1]).
  std::vector<int> edge_start;
};

/// Deterministic seed points from the size field: points along every cage edge (and the
/// sides of the domain rectangle with include_exterior), and a nested equilateral lattice
/// refined where the field asks for it, kept half a local size away from every constraint.
Seeds make_seeds(std::span<const Vec2> cage, const MeshOptions& options, Vec2 lo, Vec2 hi,
                 const SizeField& size);

}  // namespace morphox::mesh_detail
