#include "morphox/spelling.h"

#include "core/output_format.h"
#include "scene/enum_names.h"

namespace morphox {

std::string_view spelling(CoordinateMethod method) {
  return enum_name(method);
}

std::string_view spelling(Mapping mapping) {
  return enum_name(mapping);
}

std::string_view spelling(Exterior exterior) {
  return enum_name(exterior);
}

std::string_view spelling(Filter filter) {
  return enum_name(filter);
}

std::string_view spelling(Interpolation interpolation) {
  return enum_name(interpolation);
}

std::string_view spelling(Pass pass) {
  return enum_name(pass);
}

std::string_view spelling(OutputDepth depth) {
  return enum_name(depth);
}

std::string spelling(const Compression& compression) {
  return compression_name(compression);
}

}  // namespace morphox
