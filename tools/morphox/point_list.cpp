#include "tools/morphox/point_list.h"

#include <cmath>
#include <sstream>

namespace morphox::cli {
namespace {

// `file:line:col: error: …`, the column at the line's first non-blank character.
std::string bad_line(const std::string& name, int number, const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  const std::size_t column = first == std::string::npos ? 1 : first + 1;
  return name + ":" + std::to_string(number) + ":" + std::to_string(column) +
         ": error: expected two finite numbers \"x y\"";
}

}  // namespace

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
      result.error = bad_line(name, number, line);
      return result;
    }
    if (!(fields >> y) || (fields >> extra) || !std::isfinite(x) || !std::isfinite(y)) {
      result.error = bad_line(name, number, line);
      return result;
    }
    result.points.push_back({x, y});
  }
  return result;
}

}  // namespace morphox::cli
