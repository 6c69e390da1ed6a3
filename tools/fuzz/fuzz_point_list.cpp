// libFuzzer target: the "x y" point lists of `coords --cage` and `--points`
// (tools/morphox/point_list.h).

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tools/morphox/point_list.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  (void)morphox::cli::read_point_list(in, "<fuzz>");
  return 0;
}
