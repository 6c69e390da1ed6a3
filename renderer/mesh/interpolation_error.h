#pragma once
// Internal to renderer/mesh: the evaluate step of the a-posteriori refinement. The
// interpolation error of the coordinates, Σ_i |c_i(p) − I_h c_i(p)| (docs/math.md §4.2), at the
// edge midpoints and centroids of triangles, in parallel, with every value computed once.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/element_key_map.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox::mesh_detail {

/// The interpolation errors of one triangle (vertex ids t): edge i joins t[(i + 1) % 3] and
/// t[(i + 2) % 3].
struct FaceErrors {
  std::array<double, 3> edge_midpoint{};
  double centroid = 0.0;
};

/// Evaluates interpolation errors of the coordinates on a growing set of vertices. Keeps the
/// coordinates at every vertex, and every error it computed by edge and triangle (a triangle
/// shares its edges with its neighbours, and refinement rounds re-check them).
class InterpolationErrors {
 public:
  /// coordinates: n values per point; must outlive this object. positions = false: a point's
  /// error is Σ_i |c_i − I_h c_i|; true: the values are (x, y) pairs (pose maps) and the error
  /// is the largest pair's |F − I_h F| (refinement_criterion.h).
  /// `cancel` (core/cancel.h): the evaluations stop with Cancelled once it is set.
  InterpolationErrors(const CoordinateFunction& coordinates, int n, bool positions = false,
                      const std::atomic<bool>* cancel = nullptr);

  /// Room for the coordinates of `count` vertices (address space: pages are touched as they
  /// fill).
  void reserve_vertices(std::size_t count);
  /// Room for the errors of a refinement that starts from `count` triangles.
  void reserve_faces(std::size_t count);

  /// Evaluates the coordinates at positions[evaluated(), positions.size()) (in parallel).
  void evaluate_vertices(std::span<const Vec2> positions);
  int evaluated() const { return evaluated_; }

  /// What evaluate checks of a face.
  enum Check : char { kNone = 0, kEdgeMidpoints = 1, kEdgeMidpointsAndCentroid = 2 };
  /// Per face: its errors where checked[k] != kNone, nullopt elsewhere (centroid 0 where only
  /// the edge midpoints are checked). Each edge midpoint is evaluated
  /// between its vertices in the order of its first appearance (face order, edge order); a
  /// value known from an earlier call is reused. Evaluates the coordinates at new vertices first.
  /// An edge with an end on the cage (locations[v].edge ≥ 0; empty `locations`: none) is
  /// evaluated at its quarter points too, and its error is the largest of the three: next to the
  /// cage the coordinates' third derivatives are large, the error along such an edge is no
  /// parabola, and its peak can sit near a quarter point at over 1.5× the midpoint's error
  /// (docs/math.md §4.2).
  std::vector<std::optional<FaceErrors>> evaluate(std::span<const Vec2> positions,
                                                  std::span<const std::array<int, 3>> faces,
                                                  std::span<const char> checked,
                                                  std::span<const CageLocation> locations = {});

 private:
  // An error by edge: known once evaluated; while an evaluation is queued, its index.
  struct EdgeError {
    double error = 0.0;
    std::optional<std::uint32_t> queued;
  };
  // A face's error before the round's evaluations ran: known, or an evaluation's index.
  struct PendingError {
    double known = 0.0;
    std::optional<std::uint32_t> job;
    double resolve(std::span<const double> results) const { return job ? results[*job] : known; }
  };
  // Σ_i |c_i(p) − Σ_k l_k c_i(v_k)| at p = Σ_k l_k position(v_k).
  double error_at(std::span<const Vec2> positions, const int* v, const double* l, int count,
                  std::span<double> scratch) const;

  const CoordinateFunction& coordinates_function_;
  std::size_t n_;
  bool positions_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
  std::vector<double> coordinates_;  // n per vertex of [0, evaluated_)
  int evaluated_ = 0;
  ElementKeyMap<EdgeError> edge_errors_;  // midpoint error per edge
  ElementKeyMap<double> face_errors_;     // centroid error per triangle
};

}  // namespace morphox::mesh_detail
