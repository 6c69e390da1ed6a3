#pragma once
/// Harmonic coordinates (Joshi et al. 2007) by P1 finite elements on the rest mesh
/// (docs/math.md §2.3): cotangent stiffness, piecewise-linear Dirichlet data read from each
/// boundary node's recorded cage location, one sparse Cholesky (LDLᵀ) factorization, then any
/// number of right-hand sides.
///
/// Conventions shared by everything here:
/// - The mesh is a RestMesh (renderer/mesh/rest_mesh.h) in pixel space. Only triangles with
///   inside_cage = true take part; nodes of other triangles only get values if they are
///   boundary nodes (0 otherwise). Boundary nodes are those with cage_location.edge ≥ 0:
///   on edge j = v_j → v_{j+1} at parameter t their value is (1 − t)·g_j + t·g_{j+1}.
/// - "Vertex values" g are cage_size × k, row-major (g[j * k + c] = component c at cage
///   vertex j, user order). Node values are node_count × k, row-major, node order of the mesh.
/// - With the identity as vertex values (k = cage_size) the node values are the harmonic
///   coordinates h_j(node): 0 ≤ h ≤ 1 (discrete maximum principle: the rest mesh is locally
///   Delaunay), Σ_j h_j = 1 and Σ_j h_j v_j = node to solver round-off.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

/// The factorized Dirichlet problem of one mesh, reusable for many boundary data
/// (e.g. the n coordinates at once, or the 2 components of a deformed position).
class HarmonicSolver {
 public:
  /// Assembles K_II and K_IB and factorizes K_II.
  /// - mesh: a cage-interior mesh as above; cage_size: number of cage vertices n ≥ 3.
  /// - cancel (core/cancel.h): polled while assembling, between the factorization's symbolic
  ///   and numeric steps (Eigen's, which cannot be stopped), and by every solve, per block of
  ///   rows; set, they throw Cancelled.
  /// - on_step: told "harmonic ordering" as the assembly and the fill-reducing ordering start,
  ///   then "harmonic factorization" as the numeric factorization does (progress display).
  /// Throws std::invalid_argument on inconsistent input (cage_location sizes, edges ≥ n) and
  /// std::runtime_error if the factorization fails (a node with no interior triangle).
  HarmonicSolver(const RestMesh& mesh, std::size_t cage_size,
                 const std::atomic<bool>* cancel = nullptr,
                 const std::function<void(std::string_view)>& on_step = {});
  ~HarmonicSolver();
  HarmonicSolver(HarmonicSolver&&) noexcept;
  HarmonicSolver& operator=(HarmonicSolver&&) noexcept;

  /// Node values of the discrete harmonic extension of the piecewise-linear boundary data
  /// given by `vertex_values` (cage_size × k, row-major). Returns node_count × k, row-major.
  /// Thread-safe (const); the k columns are solved in parallel.
  std::vector<double> solve(std::span<const double> vertex_values, std::size_t k) const;
  /// Same, each value rounded to float once at the end (solved in double): half the memory of
  /// the result, for coordinate tables (coordinate_table.h).
  std::vector<float> solve_float(std::span<const double> vertex_values, std::size_t k) const;

  std::size_t node_count() const;
  std::size_t cage_size() const;
  /// Number of unknowns (interior nodes of the cage-interior triangles).
  std::size_t interior_count() const;

 private:
  template <typename T>
  std::vector<T> solve_as(std::span<const double> vertex_values, std::size_t k) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Harmonic coordinates at every node of `mesh`: node_count × cage_size, row-major
/// (see the conventions above). Equivalent to HarmonicSolver(mesh, n).solve(identity, n).
std::vector<double> harmonic_coordinates(const RestMesh& mesh, std::size_t cage_size);

/// Same, rounded to float (HarmonicSolver::solve_float).
std::vector<float> harmonic_coordinates_float(const RestMesh& mesh, std::size_t cage_size);

/// The same from a solver already factorized (its cancellation flag applies).
std::vector<float> harmonic_coordinates_float(const HarmonicSolver& solver);

}  // namespace morphox
