#pragma once
/// The mean value maps of a set of poses, F_p(x) = Σ_i λ_i(x) pose_p,i (λ: mean value
/// coordinates of the rest cage), evaluated at many points much faster than through the n
/// coordinates: the rest mesh's map criterion needs them at millions of points
/// (docs/math.md §4.2).
///
/// How (docs/math.md §1.7): with the weights written edge by edge, W = Σ_i w_i and
/// N_p = Σ_i w_i (pose_p,i − v_i) are sums of one term per cage edge, and F_p = x + N_p / W. A
/// uniform grid covers the domain; per cell, the edges within one cell size of it are "near" and
/// summed exactly at every query, and the sum of all the other ("far") terms — smooth over the
/// cell, its singularities lying on edges at least a cell size away — is interpolated from its
/// values at an 8 × 8 Chebyshev grid of the cell. A cell with more than 24 near edges (next
/// to the cage) is split once into 2 × 2 children with their own near edges and far sums. A
/// cell's far sums are computed the first time a query falls in it. Queries outside the grid, on
/// the boundary or next to a vertex, and cages under kFarFieldFrom vertices use the exact sum over
/// all edges.

#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {

class MeanValueMaps {
 public:
  /// Cages under this many vertices are evaluated exactly (the grid would not pay).
  static constexpr std::size_t kFarFieldFrom = 64;
  /// Chebyshev nodes per axis of a cell.
  static constexpr int kNodes = 8;

  /// cage: the rest cage (simple polygon, n ≥ 3, user order); poses: each n positions;
  /// [lo, hi]: the box the queries lie in (queries elsewhere are exact, only slower). Throws
  /// std::invalid_argument on mismatched sizes or non-finite input.
  MeanValueMaps(std::span<const Vec2> cage, std::span<const std::vector<Vec2>> poses, Vec2 lo,
                Vec2 hi);
  ~MeanValueMaps();

  /// Bound on |evaluate − evaluate_exact| in pixels, stated as kRelativeError × the largest
  /// displacement |pose_p,i − v_i| (0 for exactly evaluated cages). The Chebyshev remainder
  /// decays like ρ^−kNodes with ρ ≈ 7.9 for far edges kNearReach = 1.5 cell sizes away; measured
  /// ≤ 5e-8 × (tests/renderer/coordinates/mean_value_maps_test.cpp, the 4K zig-zag scene).
  static constexpr double kRelativeError = 1e-6;
  double error_bound() const { return error_bound_; }

  /// 2 values per pose: out[2p], out[2p + 1] = (x, y) of F_p(x). out.size() == values().
  /// Deterministic (the result depends on x alone, not on which queries came first or on
  /// threads). Safe to call concurrently.
  void evaluate(Vec2 x, std::span<double> out) const;
  /// The same maps through all n mean value coordinates (the reference).
  void evaluate_exact(Vec2 x, std::span<double> out) const;
  std::size_t values() const { return 2 * poses_; }

 private:
  struct Run;
  struct Cell;
  // Fills a cell of lower corner lo and side `size` (near edges, far values, or children).
  void fill(Cell& c, Vec2 lo, double size, bool may_split) const;
  // The cell (child where split) holding grid position (gx, gy), built on first use, and the
  // position in it, (u, v) ∈ [0, 1]².
  const Cell& leaf(double gx, double gy, double& u, double& v) const;
  std::size_t edges() const { return cage_.size() - 1; }
  // Adds the terms of the edges of `runs` at x into sums (W, then N_p per value); false where
  // x is on the boundary or at a vertex (sums unspecified).
  bool add_edge_terms(Vec2 x, std::span<const Run> runs, std::span<double> sums) const;

  std::vector<Vec2> cage_;  // n + 1: vertex 0 again at the end
  std::size_t poses_ = 0;
  std::vector<double> positions_;     // per value (x, y of each pose): n positions
  std::vector<double> displacement_;  // per value: n + 1 displacements pose − rest
  bool far_field_ = false;
  double error_bound_ = 0.0;
  Vec2 origin_{};
  double cell_size_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::unique_ptr<Cell[]> cells_;
};

}  // namespace morphox
