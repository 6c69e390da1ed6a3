#include "renderer/coordinates/harmonic.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/cancel.h"
#include "core/memory_policy.h"
#include "core/parallel.h"

namespace morphox {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Most right-hand sides solved together (see solve(), docs/math.md §2.3 step 4): wide enough
// that each entry of L is reused across many columns while a block's rows stay in cache (widths
// 8 and 64 measured slower than 32).
constexpr std::size_t kMaxBlockWidth = 32;

struct HarmonicSolver::Impl {
  std::size_t node_count = 0;
  std::size_t cage_size = 0;
  // Per node: index among the unknowns (interior nodes), or −1.
  std::vector<int> interior_index;
  // Per node: index among the boundary nodes, or −1.
  std::vector<int> boundary_index;
  std::vector<int> boundary_nodes;
  std::vector<CageLocation> boundary_location;
  std::vector<int> interior_nodes;
  SparseMatrix k_ib;  // interior × boundary block of the stiffness matrix
  // LDLᵀ with AMD ordering (docs/math.md §2.3 step 4). Measured against SimplicialLLT on the
  // benchmark meshes: the same to within noise; LDLᵀ avoids square roots.
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> cholesky;
  const std::atomic<bool>* cancel = nullptr;
};

// Rows of a triangular solve (or triangles of the assembly) between two polls of the
// cancellation flag: well under a millisecond of work.
constexpr std::size_t kRowsPerPoll = 4096;

HarmonicSolver::HarmonicSolver(const RestMesh& mesh, std::size_t cage_size,
                               const std::atomic<bool>* cancel,
                               const std::function<void(std::string_view)>& on_step)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.cancel = cancel;
  if (on_step) on_step("harmonic ordering");
  const std::size_t nodes = mesh.vertices.size();
  if (cage_size < 3) throw std::invalid_argument("HarmonicSolver: the cage needs ≥ 3 vertices");
  if (mesh.cage_location.size() != nodes || mesh.inside_cage.size() != mesh.triangles.size()) {
    throw std::invalid_argument("HarmonicSolver: mesh arrays have inconsistent sizes");
  }
  s.node_count = nodes;
  s.cage_size = cage_size;

  // Nodes touched by the cage interior; of those, the boundary ones carry Dirichlet data.
  std::vector<char> active(nodes, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!mesh.inside_cage[t]) continue;
    for (int v : mesh.triangles[t]) {
      if (v < 0 || std::size_t(v) >= nodes) {
        throw std::invalid_argument("HarmonicSolver: triangle refers to a missing vertex");
      }
      active[v] = 1;
    }
  }
  s.interior_index.assign(nodes, -1);
  s.boundary_index.assign(nodes, -1);
  for (std::size_t v = 0; v < nodes; ++v) {
    const CageLocation& location = mesh.cage_location[v];
    if (location.edge >= 0) {
      if (std::size_t(location.edge) >= cage_size) {
        throw std::invalid_argument("HarmonicSolver: cage_location edge " +
                                    std::to_string(location.edge) + " ≥ cage size");
      }
      s.boundary_index[v] = int(s.boundary_nodes.size());
      s.boundary_nodes.push_back(int(v));
      s.boundary_location.push_back(location);
    } else if (active[v]) {
      s.interior_index[v] = int(s.interior_nodes.size());
      s.interior_nodes.push_back(int(v));
    }
  }

  // Cotangent stiffness: K_T[a][b] = (e_a · e_b) / (4|T|), e_a the edge opposite a, taken
  // cyclically so that the off-diagonal entries are −½ cot of the opposite angle.
  std::vector<Eigen::Triplet<double>> ii, ib;
  ii.reserve(mesh.triangles.size() * 6);
  ib.reserve(s.boundary_nodes.size() * 6);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (t % kRowsPerPoll == 0) throw_if_cancelled(cancel);
    if (!mesh.inside_cage[t]) continue;
    const auto& tri = mesh.triangles[t];
    const Vec2 x[3] = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    const Vec2 e[3] = {x[2] - x[1], x[0] - x[2], x[1] - x[0]};
    const double twice_area = cross(e[2], -e[1]);
    if (!(twice_area > 0.0)) continue;  // degenerate sliver: contributes nothing
    const double scale = 1.0 / (2.0 * twice_area);
    for (int a = 0; a < 3; ++a) {
      const int row = s.interior_index[tri[a]];
      if (row < 0) continue;  // boundary rows are not part of the system
      for (int b = 0; b < 3; ++b) {
        const double k = dot(e[a], e[b]) * scale;
        const int column = s.interior_index[tri[b]];
        if (column >= 0) {
          if (column <= row) ii.emplace_back(row, column, k);  // lower triangle only
        } else {
          ib.emplace_back(row, s.boundary_index[tri[b]], k);
        }
      }
    }
  }
  const auto interior = Eigen::Index(s.interior_nodes.size());
  SparseMatrix k_ii(interior, interior);
  k_ii.setFromTriplets(ii.begin(), ii.end());
  s.k_ib.resize(interior, Eigen::Index(s.boundary_nodes.size()));
  s.k_ib.setFromTriplets(ib.begin(), ib.end());
  if (interior > 0) {
    // compute() in its two steps, to poll in between.
    throw_if_cancelled(cancel);
    s.cholesky.analyzePattern(k_ii);
    throw_if_cancelled(cancel);
    if (on_step) on_step("harmonic factorization");
    s.cholesky.factorize(k_ii);
    throw_if_cancelled(cancel);
    if (s.cholesky.info() != Eigen::Success) {
      throw std::runtime_error("HarmonicSolver: the stiffness matrix could not be factorized");
    }
  }
}

HarmonicSolver::~HarmonicSolver() = default;
HarmonicSolver::HarmonicSolver(HarmonicSolver&&) noexcept = default;
HarmonicSolver& HarmonicSolver::operator=(HarmonicSolver&&) noexcept = default;

std::size_t HarmonicSolver::node_count() const {
  return impl_->node_count;
}
std::size_t HarmonicSolver::cage_size() const {
  return impl_->cage_size;
}
std::size_t HarmonicSolver::interior_count() const {
  return impl_->interior_nodes.size();
}

std::vector<double> HarmonicSolver::solve(std::span<const double> vertex_values,
                                          std::size_t k) const {
  return solve_as<double>(vertex_values, k);
}

std::vector<float> HarmonicSolver::solve_float(std::span<const double> vertex_values,
                                               std::size_t k) const {
  return solve_as<float>(vertex_values, k);
}

template <typename T>
std::vector<T> HarmonicSolver::solve_as(std::span<const double> vertex_values,
                                        std::size_t k) const {
  const Impl& s = *impl_;
  const std::size_t n = s.cage_size;
  if (vertex_values.size() != n * k) {
    throw std::invalid_argument("HarmonicSolver::solve: vertex_values must be cage_size × k");
  }
  std::vector<T> out = huge_page_vector<T>(s.node_count * k, T(0), s.cancel);
  if (k == 0) return out;

  // Dirichlet data at the boundary nodes: linear along the edge they were inserted on.
  const auto boundary = Eigen::Index(s.boundary_nodes.size());
  auto dirichlet = [&](Eigen::Index b, std::size_t c) {
    const CageLocation& location = s.boundary_location[b];
    const std::size_t j0 = std::size_t(location.edge), j1 = (j0 + 1) % n;
    return (1.0 - location.t) * vertex_values[j0 * k + c] + location.t * vertex_values[j1 * k + c];
  };
  for (Eigen::Index b = 0; b < boundary; ++b) {
    T* row = out.data() + std::size_t(s.boundary_nodes[b]) * k;
    for (std::size_t c = 0; c < k; ++c) row[c] = T(dirichlet(b, c));
  }
  const auto interior = Eigen::Index(s.interior_nodes.size());
  if (interior == 0) return out;

  // K_II U = −K_IB G. The k right-hand sides go through the factors in row-major blocks of
  // up to kMaxBlockWidth: every entry of L is read once per block instead of once per column
  // (Eigen's dense solve), and the inner loops run over contiguous values. At least one block
  // per thread; blocks run in parallel. Each block forms its own part of −K_IB G, already
  // permuted, so no interior × k dense right-hand side is ever allocated.
  const SparseMatrix& l = s.cholesky.matrixL().nestedExpression();  // strictly lower, CSC
  const auto& d = s.cholesky.vectorD();
  const auto& p = s.cholesky.permutationP().indices();  // P K Pᵀ = L D Lᵀ
  const int* starts = l.outerIndexPtr();
  const int* rows = l.innerIndexPtr();
  const double* values = l.valuePtr();
  const int* ib_starts = s.k_ib.outerIndexPtr();
  const int* ib_rows = s.k_ib.innerIndexPtr();
  const double* ib_values = s.k_ib.valuePtr();
  const std::size_t threads = std::size_t(std::max(1, current_concurrency()));
  const std::size_t width = std::clamp<std::size_t>((k + threads - 1) / threads, 1, kMaxBlockWidth);
  const std::size_t blocks = (k + width - 1) / width;
  const std::atomic<bool>* const cancel = s.cancel;
  auto poll = [cancel](Eigen::Index row) {
    if (std::size_t(row) % kRowsPerPoll == 0) throw_if_cancelled(cancel);
  };
  parallel_for(
      0, blocks,
      [&](std::size_t block) {
        const std::size_t c0 = block * width, w = std::min(k, c0 + width) - c0;
        // −K_IB G, subtracted over the boundary columns in order: the same values as Eigen's
        // −(K_IB G), signed zeros included.
        std::vector<double> x = huge_page_vector<double>(std::size_t(interior) * w, 0.0);
        std::vector<double> gb(w);
        for (Eigen::Index b = 0; b < boundary; ++b) {
          for (std::size_t c = 0; c < w; ++c) gb[c] = dirichlet(b, c0 + c);
          for (int q = ib_starts[b]; q < ib_starts[b + 1]; ++q) {
            double* xi = x.data() + std::size_t(p[ib_rows[q]]) * w;
            const double kib = ib_values[q];
            for (std::size_t c = 0; c < w; ++c) xi[c] -= gb[c] * kib;
          }
        }
        for (Eigen::Index j = 0; j < interior; ++j) {  // L y = P b, then y /= D
          poll(j);
          const double* xj = x.data() + std::size_t(j) * w;
          for (int q = starts[j]; q < starts[j + 1]; ++q) {
            double* xr = x.data() + std::size_t(rows[q]) * w;
            const double lij = values[q];
            for (std::size_t c = 0; c < w; ++c) xr[c] -= lij * xj[c];
          }
        }
        for (Eigen::Index j = 0; j < interior; ++j) {
          double* xj = x.data() + std::size_t(j) * w;
          const double inverse = 1.0 / d[j];
          for (std::size_t c = 0; c < w; ++c) xj[c] *= inverse;
        }
        for (Eigen::Index j = interior - 1; j >= 0; --j) {  // Lᵀ z = y
          poll(j);
          double* xj = x.data() + std::size_t(j) * w;
          for (int q = starts[j]; q < starts[j + 1]; ++q) {
            const double* xr = x.data() + std::size_t(rows[q]) * w;
            const double lij = values[q];
            for (std::size_t c = 0; c < w; ++c) xj[c] -= lij * xr[c];
          }
        }
        for (Eigen::Index i = 0; i < interior; ++i) {  // u = Pᵀ z
          const double* xi = x.data() + std::size_t(p[i]) * w;
          T* row = out.data() + std::size_t(s.interior_nodes[i]) * k + c0;
          for (std::size_t c = 0; c < w; ++c) row[c] = T(xi[c]);
        }
      },
      cancel);
  return out;
}

namespace {

std::vector<double> identity_values(std::size_t cage_size) {
  std::vector<double> identity(cage_size * cage_size, 0.0);
  for (std::size_t j = 0; j < cage_size; ++j) identity[j * cage_size + j] = 1.0;
  return identity;
}

}  // namespace

std::vector<double> harmonic_coordinates(const RestMesh& mesh, std::size_t cage_size) {
  const HarmonicSolver solver(mesh, cage_size);
  return solver.solve(identity_values(cage_size), cage_size);
}

std::vector<float> harmonic_coordinates_float(const RestMesh& mesh, std::size_t cage_size) {
  return harmonic_coordinates_float(HarmonicSolver(mesh, cage_size));
}

std::vector<float> harmonic_coordinates_float(const HarmonicSolver& solver) {
  const std::size_t n = solver.cage_size();
  return solver.solve_float(identity_values(n), n);
}

}  // namespace morphox
