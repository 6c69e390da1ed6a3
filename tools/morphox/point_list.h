#pragma once
// Reading "x y" point lists (one per line, # comments) for `coords`.

#include <istream>
#include <string>
#include <vector>

#include "morphox/vec2.h"

namespace morphox::cli {

struct PointListResult {
  std::vector<Vec2> points;
  std::string error;  ///< "file:line: message", empty on success
};

PointListResult read_point_list(std::istream& in, const std::string& name);

}  // namespace morphox::cli
