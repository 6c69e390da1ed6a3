#include "renderer/inspect/exact_map.h"

#include <algorithm>
#include <stdexcept>

#include "renderer/coordinates/harmonic.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/mesh/triangle_locator.h"
#include "renderer/render/prepare.h"

namespace morphox {

struct CoordinateSampler::Impl {
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::vector<Vec2> cage;
  std::vector<int> open_edges;  // green
  // harmonic: the solved rest mesh and its locator.
  RestMesh mesh;
  std::vector<double> values;  // node × n
  std::unique_ptr<TriangleLocator> locator;

  bool evaluate(Vec2 p, std::span<double> out, bool raw_green) const;
};

CoordinateSampler::CoordinateSampler(const CoordinateSpec& spec) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.method = spec.method;
  s.cage = spec.cage;
  s.open_edges = spec.green_open_edges;
  switch (s.method) {
    case CoordinateMethod::mean_value:
      break;
    case CoordinateMethod::harmonic: {
      // The renderer's own mesh, so `coords` and `fields` show exactly what renders use.
      s.mesh = build_rest_mesh(s.cage, coordinate_mesh_options(spec));
      s.values = harmonic_coordinates(s.mesh, s.cage.size());
      s.locator = std::make_unique<TriangleLocator>(s.mesh);
      break;
    }
    case CoordinateMethod::green:
      break;  // evaluated in closed form per point
  }
}

CoordinateSampler::~CoordinateSampler() = default;
CoordinateSampler::CoordinateSampler(CoordinateSampler&&) noexcept = default;

std::size_t CoordinateSampler::size() const {
  const std::size_t n = impl_->cage.size();
  return impl_->method == CoordinateMethod::green ? 2 * n : n;
}

int CoordinateSampler::branch(Vec2 p) const {
  const Impl& s = *impl_;
  if (s.method != CoordinateMethod::green) return kGreenInterior;
  return green_branch(s.cage, s.open_edges, p);
}

bool CoordinateSampler::evaluate(Vec2 p, std::span<double> out) const {
  return impl_->evaluate(p, out, false);
}

bool CoordinateSampler::evaluate_or_raw(Vec2 p, std::span<double> out) const {
  return impl_->evaluate(p, out, true);
}

bool CoordinateSampler::Impl::evaluate(Vec2 p, std::span<double> out, bool raw_green) const {
  const std::size_t n = cage.size();
  if (out.size() != (method == CoordinateMethod::green ? 2 * n : n)) {
    throw std::invalid_argument("CoordinateSampler: out must hold size()");
  }
  if (method == CoordinateMethod::mean_value) {
    mean_value_coordinates(cage, p, out);
    return true;
  }
  std::fill(out.begin(), out.end(), 0.0);
  if (method == CoordinateMethod::green) {
    // The branch the renderer uses for this rest point (interior, or beyond an open edge).
    const int branch = green_branch(cage, open_edges, p);
    if (branch == kGreenNotDrawn && !raw_green) return false;
    green_branch_coordinates(cage, p, CageLocation{},
                             branch == kGreenNotDrawn ? kGreenInterior : branch, out.first(n),
                             out.subspan(n));
    return branch != kGreenNotDrawn;
  }
  const TriangleLocation location = locator->locate(p);
  if (location.triangle < 0) return false;
  const auto& tri = mesh.triangles[location.triangle];
  for (int k = 0; k < 3; ++k) {
    const double* row = values.data() + std::size_t(tri[k]) * n;
    for (std::size_t i = 0; i < n; ++i) out[i] += location.barycentric[k] * row[i];
  }
  return true;
}

ExactMap::ExactMap(const CoordinateSpec& spec)
    : method_(spec.method), cage_(spec.cage), coordinates_(spec) {}

std::optional<Vec2> ExactMap::operator()(Vec2 x, std::span<const Vec2> pose,
                                         std::vector<double>& scratch,
                                         std::optional<int> green_branch) const {
  if (pose.size() != cage_.size()) throw std::invalid_argument("ExactMap: pose size");
  if (method_ == CoordinateMethod::green) {
    const int branch = green_branch ? *green_branch : coordinates_.branch(x);
    if (branch == kGreenNotDrawn) return std::nullopt;
    return green_map(cage_, pose, branch, x);
  }
  scratch.resize(cage_.size());
  if (!coordinates_.evaluate(x, scratch)) return std::nullopt;
  Vec2 y{0.0, 0.0};
  for (std::size_t i = 0; i < cage_.size(); ++i) y += scratch[i] * pose[i];
  return y;
}

Jacobian2 ExactMap::jacobian(Vec2 x, std::span<const Vec2> pose) const {
  if (method_ != CoordinateMethod::green) {
    throw std::invalid_argument("ExactMap::jacobian: green only");
  }
  const int branch = coordinates_.branch(x);
  return green_jacobian(cage_, pose, branch == kGreenNotDrawn ? kGreenInterior : branch, x);
}

}  // namespace morphox
