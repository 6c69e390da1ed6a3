#include "morphox/coordinates.h"

#include <stdexcept>

#include "core/polygon.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/inspect/exact_map.h"

namespace morphox {
namespace {

void check_cage(std::span<const Vec2> cage) {
  if (cage.size() < 3) throw std::invalid_argument("a cage needs at least 3 vertices");
  if (!is_simple_polygon(cage)) throw std::invalid_argument("the cage is not a simple polygon");
}

}  // namespace

std::vector<double> mean_value_coordinates(std::span<const Vec2> cage, Vec2 point) {
  check_cage(cage);
  std::vector<double> out(cage.size());
  mean_value_coordinates(cage, point, out);
  return out;
}

struct CoordinateField::Impl {
  CoordinateSampler sampler;
};

namespace {

RenderSettings settings_of(const CoordinateSpec& spec) {
  check_cage(spec.cage);
  RenderSettings settings;
  settings.method = spec.method;
  settings.rest_cage = spec.cage;
  settings.green_open_edges = spec.green_open_edges;
  settings.mesh = spec.mesh;
  return settings;
}

}  // namespace

CoordinateField::CoordinateField(const CoordinateSpec& spec)
    : impl_(std::make_unique<Impl>(Impl{CoordinateSampler(settings_of(spec))})) {}
CoordinateField::~CoordinateField() = default;
CoordinateField::CoordinateField(CoordinateField&&) noexcept = default;
CoordinateField& CoordinateField::operator=(CoordinateField&&) noexcept = default;

std::size_t CoordinateField::size() const {
  return impl_->sampler.size();
}

bool CoordinateField::evaluate(Vec2 point, std::span<double> out) const {
  if (out.size() != size()) throw std::invalid_argument("evaluate: out must hold size() values");
  return impl_->sampler.evaluate_or_raw(point, out);
}

}  // namespace morphox
