#pragma once
// Internal to renderer/mesh: the a-priori target edge length of the rest mesh and the
// spatial look-ups that make evaluating it (and distances to the cage) cheap.

#include <atomic>
#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox::mesh_detail {

struct RefinementCriterion;

/// Target edge length h(x) in pixels: at most options.spacing, graded down towards every cage
/// vertex (most at reflex ones with grade_singular_vertices) and, with a coordinate criterion,
/// wherever the coordinates' second derivatives need it. Away from the vertices h changes by
/// at most kGrade per pixel.
class SizeField {
 public:
  /// Growth of h per unit distance (≤ 0.5 keeps neighbouring triangles of similar size).
  static constexpr double kGrade = 0.4;
  /// With a coordinate criterion: h = kErrorScale·sqrt(tolerance·ℓ·d) at distance d from a
  /// cage vertex whose shorter edge has length ℓ (scale invariant). Mean value coordinates
  /// are C⁰ at the vertices: their second derivatives grow like 1/(ℓ·d), so an edge of
  /// length h at distance d interpolates them with an error ∝ h²/(ℓ·d).
  static constexpr double kErrorScale = 4.0;
  /// Away from the vertices, with a coordinate criterion: h = sqrt(8·tolerance / (kSafety·
  /// Σ_i ρ(∇²c_i))) from the coordinates' Hessians, estimated by second differences on a
  /// grid of spacing/2 (an edge e of a P1 triangle interpolates c with error eᵀ∇²c e / 8 at
  /// its midpoint). kSafety < 1: that bound assumes every coordinate's worst direction at
  /// once. Larger values seed more points, smaller ones leave more for the a-posteriori check
  /// to add; this one gives the fewest vertices in total.
  static constexpr double kSafety = 0.35;
  /// Harmonic FEM (grade_singular_vertices), vertex of interior angle θ > π/2: the solution
  /// has a c·r^λ term, λ = π/θ < 2, c ∝ ℓ^−λ (ℓ: the shorter edge at the vertex), which P1
  /// interpolates with error ∝ h²·c·λ|1 − λ|·r^(λ−2). Equidistributing it to the tolerance τ:
  /// h = kSingularScale·sqrt(τ / max(λ|1 − λ|, kStraightFloor))·ℓ·(r/ℓ)^(1 − λ/2) (scale
  /// invariant, like the mean value vertex term; docs/math.md §4.2, the size field). Calibrated
  /// together with kSmoothReach on the 2009 study's workload and the 1080p 64-vertex star:
  /// coarser scales miss the error targets next to reflex vertices, finer ones add many nodes
  /// for little gain.
  static constexpr double kSingularScale = 1.2;
  /// Near θ = π the factor λ|1 − λ| vanishes but the singularity does not: the hat functions
  /// kink there, and at θ = π itself that gives an r·log r term (second derivatives ∝ 1/(ℓ·r),
  /// the λ → 1 limit of c·λ|1 − λ| with c ∝ 1/|1 − λ|). The floor keeps that grading; without
  /// it the worst error sits next to nearly straight vertices, above the tolerance.
  static constexpr double kStraightFloor = 0.1;
  /// Harmonic FEM with a (mean value) coordinate criterion and !check_sharp_vertices:
  /// harmonic coordinates behave like
  /// r^(π/θ) at a vertex of interior angle θ, smooth where θ ≤ kSmoothAngle (λ ≥ 3), while mean
  /// value coordinates' second derivatives still grow like 1/(ℓ·d) there. Within
  /// kSmoothReach·ℓ of such a vertex the criterion is not applied (neither its a-priori sizes
  /// nor the a-posteriori check): the plain grading decides, which saves the nodes the mean
  /// value criterion would spend there; smaller reaches save fewer (docs/math.md §4.2).
  /// (Not at right angles: the r² term there is smooth too, but without the check rectangles
  /// keep clearly larger errors.)
  static constexpr double kSmoothAngle = 3.14159265358979323846 / 3.0;
  static constexpr double kSmoothReach = 1.0;

  /// With pose maps (refinement_criterion.h): h = sqrt(8·map_tolerance / (kMapSafety·
  /// max_p (ρ(∇²F_p,x) + ρ(∇²F_p,y)))) away from the vertices. That bound is nearly tight for a
  /// single vector-valued map (|eᵀ∇²F e| ≤ (ρ_x + ρ_y)|e|²), so no extra safety.
  static constexpr double kMapSafety = 1.0;

  /// cage: validated simple polygon (user order); criterion: what the coordinate criterion
  /// measures (unused without options.coordinates); domain: the box every query lies in.
  SizeField(std::span<const Vec2> cage, const MeshOptions& options,
            const RefinementCriterion& criterion, Vec2 domain_lo, Vec2 domain_hi);

  double at(Vec2 p) const;
  /// False where the coordinate criterion is not applied (see kSmoothReach).
  bool coordinate_check_at(Vec2 p) const;
  double spacing() const { return spacing_; }
  double smallest() const { return floor_; }

 private:
  struct Source {
    Vec2 position;
    double reach = 0.0;              // beyond this distance the source imposes nothing
    double reflex_exponent = 0.0;    // 1 − π/θ at graded reflex vertices, else 0
    double singular_exponent = 0.0;  // 1 − λ/2 at graded reflex vertices, else 0
    double singular_scale = 0.0;     // h = singular_scale · r^singular_exponent
    double singular_reach = 0.0;     // ℓ
    double error_scale = 0.0;        // kErrorScale·sqrt(tolerance·ℓ), coordinate criterion only
    // Pose maps: the vertex's 1/(ℓ·d) term reaches only about ℓ (beyond it the neighbours'
    // bends average out and the Hessian sizes take over); h grows by kGrade from there.
    // Infinite for the coordinate criterion, where each coordinate's own term persists.
    double error_reach = 0.0;
  };
  double size_from(const Source& s, double d) const;

  double spacing_ = 16.0;
  double floor_ = 0.05;
  // Grading without a coordinate criterion: h = near_ within near_radius_, then growing.
  double near_ = 4.0;
  double near_radius_ = 32.0;
  double reflex_floor_ = 1.0;
  bool error_driven_ = false;
  bool graded_ = false;         // grade_singular_vertices
  bool interior_only_ = false;  // !include_exterior
  // Hessian-based sizes on a grid (coordinate criterion only); empty otherwise.
  // Polls `cancel` (MeshOptions::cancel) per block of nodes.
  void build_hessian_grid(std::span<const Vec2> cage, const RefinementCriterion& criterion,
                          const std::atomic<bool>* cancel, Vec2 lo, Vec2 hi);
  double hessian_size(Vec2 p) const;
  Vec2 hessian_origin_{};
  double hessian_cell_ = 1.0;
  int hessian_columns_ = 0, hessian_rows_ = 0;
  std::vector<double> hessian_h_;
  std::vector<Source> sources_;
  struct Disk {
    Vec2 centre;
    double radius = 0.0;
  };
  std::vector<Disk> unchecked_;  // no coordinate criterion inside (few: one per sharp vertex)
  // Uniform grid: per cell the sources whose reach meets it.
  Vec2 origin_{};
  double cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<int> cell_start_, cell_items_;
};

/// Distance from points to the nearest cage edge (or, with Sites::vertices, the nearest cage
/// vertex), for distances up to `range` (beyond it, returns ≥ range). Bucket grid over the edges.
class EdgeDistance {
 public:
  enum class Sites { edges, vertices };
  EdgeDistance(std::span<const Vec2> cage, double range, Sites sites = Sites::edges);
  double at(Vec2 p) const;

 private:
  std::vector<Vec2> cage_;
  double range_ = 0.0;
  bool vertices_ = false;
  Vec2 origin_{};
  double cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<int> cell_start_, cell_items_;
};

}  // namespace morphox::mesh_detail
