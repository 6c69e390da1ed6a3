#pragma once
// Internal to renderer/mesh (included by rest_mesh.cpp only): the CGAL triangulation types
// and the refinement criterion of build_rest_mesh. Not part of the public interface.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/mesh/rest_mesh.h"
#include "scene/vec2.h"

namespace morphox::mesh_detail {

// ---- CGAL types --------------------------------------------------------------------------

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

struct VertexInfo {
  // Row of this vertex in the coordinate cache (-1: not evaluated yet). Mesher-inserted
  // vertices are default-constructed, so the default must mean "unknown".
  int coordinate_slot = -1;
  // Output index (-1: not part of the output).
  int index = -1;
};

struct FaceInfo {
  // Per edge i (opposite vertex i): the edge is a piece of a cage edge.
  std::array<bool, 3> on_cage{false, false, false};
  // -1 unvisited, 0 outside the cage, 1 inside.
  signed char inside_cage = -1;
};

using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using ConstrainedFaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel, ConstrainedFaceBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Triangulation = CGAL::Constrained_triangulation_plus_2<Cdt>;
using VertexHandle = Triangulation::Vertex_handle;
using FaceHandle = Triangulation::Face_handle;
using ConstraintId = Triangulation::Constraint_id;

// CGAL's default shape bound: squared sine of the smallest angle, ≈ 20.6° (MATH.md §2.3).
constexpr double kShapeBound = 0.125;

inline Vec2 to_vec2(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

// ---- Refinement state shared by the criterion objects --------------------------------------

// A cage vertex that attracts refinement: target edge length as a function of distance d.
struct GradedVertex {
  Vec2 position;
  double reach = 0.0;  // beyond this distance the vertex imposes nothing
  // 0 for convex vertices; 1 − π/θ for graded reflex vertices (MATH.md §2.1: ∇h ~ r^{π/θ−1}).
  double reflex_exponent = 0.0;
};

// Open-addressing map from an edge (pair of coordinate slots) to its midpoint error; -1 =
// not evaluated. Flat arrays so that lookups in the criterion do not allocate.
class EdgeErrorCache {
 public:
  // Pointer to the value for edge {a, b}, inserting -1 if absent. Valid until the next call.
  double* find_or_insert(int a, int b) {
    if (2 * (count_ + 1) > keys_.size()) grow();
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
    std::size_t i = slot_of(key);
    while (keys_[i] != 0 && keys_[i] != key) i = (i + 1) & (keys_.size() - 1);
    if (keys_[i] == 0) {
      keys_[i] = key;
      values_[i] = -1.0;
      ++count_;
    }
    return &values_[i];
  }

 private:
  std::size_t slot_of(std::uint64_t key) const {
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & (keys_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> keys(std::max<std::size_t>(1024, 2 * keys_.size()), 0);
    std::vector<double> values(keys.size(), -1.0);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      if (keys[j] == 0) continue;
      std::size_t i = slot_of(keys[j]);
      while (keys_[i] != 0) i = (i + 1) & (keys_.size() - 1);
      keys_[i] = keys[j];
      values_[i] = values[j];
    }
  }
  // Key 0 marks an empty slot: a real edge has two distinct slots, so its key is never 0.
  std::vector<std::uint64_t> keys_;
  std::vector<double> values_;
  std::size_t count_ = 0;
};

// Everything the criterion reads and caches. Owned by build_rest_mesh (never global); CGAL
// copies criteria and builds an Is_bad per test, so they only carry a pointer to this.
struct RefinementState {
  double spacing = 0.0;
  double min_spacing = 0.0;
  double near_size = 0.0;    // target edge length next to any cage vertex
  double near_radius = 0.0;  // ... held within this distance, then grown linearly
  double grade = 0.5;        // growth of the target per unit distance beyond near_radius
  double reflex_floor = 0.0;
  std::vector<GradedVertex> graded;

  // Coordinate-error refinement (phase 2 only).
  bool check_coordinates = false;
  const CoordinateFunction* coordinates = nullptr;
  double tolerance = 0.0;
  int n = 0;
  std::vector<double> vertex_coordinates;  // n per slot
  std::vector<double> scratch;             // n
  int slots = 0;
  EdgeErrorCache edge_errors;

  double size_at(const GradedVertex& g, double d) const {
    double h = near_size + grade * std::max(0.0, d - near_radius);
    if (g.reflex_exponent > 0.0 && d < near_radius) {
      h = std::min(
          h, std::max(reflex_floor, near_size * std::pow(d / near_radius, g.reflex_exponent)));
    }
    return h;
  }

  // Target edge length for a triangle: the graded size at its nearest corner.
  double size_target(Vec2 a, Vec2 b, Vec2 c) const {
    double h = spacing;
    for (const GradedVertex& g : graded) {
      const double d2 =
          std::min({dot(a - g.position, a - g.position), dot(b - g.position, b - g.position),
                    dot(c - g.position, c - g.position)});
      if (d2 >= g.reach * g.reach) continue;
      h = std::min(h, size_at(g, std::sqrt(d2)));
    }
    return std::max(h, min_spacing);
  }

  int coordinate_slot(const VertexHandle& v) {
    if (v->info().coordinate_slot < 0) {
      const int slot = slots++;
      vertex_coordinates.resize(static_cast<std::size_t>(slots) * n);
      (*coordinates)(to_vec2(v->point()),
                     std::span<double>(vertex_coordinates.data() + std::size_t(slot) * n, n));
      v->info().coordinate_slot = slot;
    }
    return v->info().coordinate_slot;
  }

  // Σ_i |c_i(p) − Σ_k λ_k c_i(p_k)| at p = Σ_k λ_k p_k (k over the given vertices).
  template <int K>
  double error_at(const std::array<Vec2, K>& p, const std::array<const double*, K>& c,
                  const std::array<double, K>& l) {
    Vec2 x{0.0, 0.0};
    for (int k = 0; k < K; ++k) x += l[k] * p[k];
    (*coordinates)(x, std::span<double>(scratch));
    double error = 0.0;
    for (int i = 0; i < n; ++i) {
      double interpolated = 0.0;
      for (int k = 0; k < K; ++k) interpolated += l[k] * c[k][i];
      error += std::abs(scratch[i] - interpolated);
    }
    return error;
  }

  // True while the error exceeds the tolerance at an edge midpoint or the centroid
  // (MATH.md §4.2).
  bool interpolation_error_exceeds(const FaceHandle& f) {
    // Slots first: evaluating a new vertex may reallocate the cache.
    const std::array<int, 3> s{coordinate_slot(f->vertex(0)), coordinate_slot(f->vertex(1)),
                               coordinate_slot(f->vertex(2))};
    std::array<const double*, 3> c{};
    std::array<Vec2, 3> p{};
    for (int k = 0; k < 3; ++k) {
      c[k] = vertex_coordinates.data() + std::size_t(s[k]) * n;
      p[k] = to_vec2(f->vertex(k)->point());
    }
    // A midpoint's error depends on its edge only, and most edges outlive the faces around
    // them (the boundary of every Delaunay cavity is reused), so midpoints are cached by edge.
    std::array<double, 3> cached{};
    for (int k = 0; k < 3; ++k) {
      cached[k] = *edge_errors.find_or_insert(s[(k + 1) % 3], s[(k + 2) % 3]);
      if (cached[k] > tolerance) return true;
    }
    for (int k = 0; k < 3; ++k) {
      if (cached[k] >= 0.0) continue;
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double error = error_at<2>({p[a], p[b]}, {c[a], c[b]}, {0.5, 0.5});
      *edge_errors.find_or_insert(s[a], s[b]) = error;
      if (error > tolerance) return true;
    }
    constexpr double kThird = 1.0 / 3.0;
    return error_at<3>(p, c, {kThird, kThird, kThird}) > tolerance;
  }
};

// ---- The criterion ----------------------------------------------------------------------

// Shape bound + graded size field + (optionally) coordinate interpolation error, in the style
// of CGAL::Delaunay_mesh_size_criteria_2. Size-type failures (edge too long for the local
// target, interpolation error too large) are IMPERATIVELY_BAD, like CGAL's own size bound:
// they must be honoured even at small input angles, and they terminate because the size
// target and the error test both stop at min_spacing.
class RestMeshCriteria : public CGAL::Delaunay_mesh_size_criteria_2<Triangulation> {
 public:
  using Base = CGAL::Delaunay_mesh_size_criteria_2<Triangulation>;
  using Quality = Base::Quality;

  explicit RestMeshCriteria(RefinementState* state)
      : CGAL::Delaunay_mesh_criteria_2<Triangulation>(kShapeBound),
        Base(kShapeBound, state->spacing),
        state_(state) {}

  class Is_bad : public Base::Is_bad {
   public:
    Is_bad(double bound, double size_bound, const Geom_traits& traits, RefinementState* state)
        : Base::Is_bad(bound, size_bound, traits), state_(state) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    CGAL::Mesh_2::Face_badness operator()(const FaceHandle& f, Quality& q) const {
      const Vec2 a = to_vec2(f->vertex(0)->point());
      const Vec2 b = to_vec2(f->vertex(1)->point());
      const Vec2 c = to_vec2(f->vertex(2)->point());
      double l[3] = {dot(b - c, b - c), dot(c - a, c - a), dot(a - b, a - b)};
      std::sort(l, l + 3);
      const double longest = l[2];

      const double h = state_->size_target(a, b, c);
      q.second = longest / (h * h);
      if (q.size() > 1) {
        q.first = 1;  // sine not needed, as in CGAL
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area2 = cross(b - a, c - a);
      q.first = area2 * area2 / (l[2] * l[1]);
      if (q.sine() < this->B) return CGAL::Mesh_2::BAD;

      // Only faces that are good otherwise: bad ones are about to be replaced anyway. The
      // circumcentre of a face with longest edge L is ≥ L/2 from every vertex, so requiring
      // L > 2·min_spacing keeps new edges above min_spacing.
      if (state_->check_coordinates && longest > 4.0 * state_->min_spacing * state_->min_spacing &&
          state_->interpolation_error_exceeds(f)) {
        q.second = 1.0 + longest / (h * h);  // > 1: imperative, larger faces first
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      return CGAL::Mesh_2::NOT_BAD;
    }

   private:
    RefinementState* state_;
  };

  Is_bad is_bad_object() const {
    return Is_bad(this->bound(), this->size_bound(), this->traits, state_);
  }

 private:
  RefinementState* state_;
};

using Mesher = CGAL::Delaunay_mesher_2<Triangulation, RestMeshCriteria>;

}  // namespace morphox::mesh_detail
