#include "morphox/coordinates.h"

#include <stdexcept>

#include "core/polygon.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/inspect/exact_map.h"
#include "scene/enum_names.h"

namespace morphox {
namespace {

void check_cage(std::span<const Vec2> cage) {
  if (cage.size() < 3) throw std::invalid_argument("a cage needs at least 3 vertices");
  if (!is_simple_polygon(cage)) throw std::invalid_argument("the cage is not a simple polygon");
}

}  // namespace

bool is_simple_cage(std::span<const Vec2> cage) {
  return cage.size() >= 3 && is_simple_polygon(cage);
}

std::vector<double> mean_value_coordinates(std::span<const Vec2> cage, Vec2 point) {
  check_cage(cage);
  std::vector<double> out(cage.size());
  mean_value_coordinates(cage, point, out);
  return out;
}

std::vector<std::string_view> coordinate_method_spellings() {
  std::vector<std::string_view> names;
  for (const EnumName<CoordinateMethod>& m : enum_names<CoordinateMethod>()) {
    names.push_back(m.name);
  }
  return names;
}

std::optional<CoordinateMethod> coordinate_method_named(std::string_view name) {
  return enum_from_name<CoordinateMethod>(name);
}

struct CoordinateField::Impl {
  CoordinateMethod method;
  std::size_t cage_size;
  ExactMap map;  // its coordinates are the field's
};

namespace {

const CoordinateSpec& checked(const CoordinateSpec& spec) {
  check_cage(spec.cage);
  return spec;
}

}  // namespace

CoordinateField::CoordinateField(const CoordinateSpec& spec)
    : impl_(std::make_unique<Impl>(Impl{spec.method, spec.cage.size(), ExactMap(checked(spec))})) {}
CoordinateField::~CoordinateField() = default;
CoordinateField::CoordinateField(CoordinateField&&) noexcept = default;
CoordinateField& CoordinateField::operator=(CoordinateField&&) noexcept = default;

std::size_t CoordinateField::size() const {
  return impl_->map.coordinates().size();
}

bool CoordinateField::evaluate(Vec2 point, std::span<double> out) const {
  if (out.size() != size()) throw std::invalid_argument("evaluate: out must hold size() values");
  return impl_->map.coordinates().evaluate_or_raw(point, out);
}

std::array<double, 4> CoordinateField::jacobian(Vec2 point, std::span<const Vec2> pose) const {
  if (impl_->method != CoordinateMethod::green) {
    throw std::logic_error("jacobian: green coordinates only");
  }
  if (pose.size() != impl_->cage_size) {
    throw std::invalid_argument("jacobian: the pose needs one position per cage vertex");
  }
  return impl_->map.jacobian(point, pose);
}

}  // namespace morphox
