#include "tools/morphox/point_list.h"

#include <cmath>
#include <sstream>

namespace morphox::cli {

PointListResult read_point_list(std::istream& in, const std::string& name) {
  PointListResult result;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    double x, y;
    std::string extra;
    if (!(fields >> x)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
      result.error = name + ":" + std::to_string(number) + ": expected two numbers \"x y\"";
      return result;
    }
    if (!(fields >> y) || (fields >> extra) || !std::isfinite(x) || !std::isfinite(y)) {
      result.error = name + ":" + std::to_string(number) + ": expected two numbers \"x y\"";
      return result;
    }
    result.points.push_back({x, y});
  }
  return result;
}

}  // namespace morphox::cli
