#include "scene/diagnostic.h"

namespace morphox {

std::string format_diagnostic(const Diagnostic& d) {
  // Appending piece by piece (rather than `":" + std::to_string(...)`) also avoids a GCC 12
  // -Wrestrict false positive on operator+(const char*, std::string&&).
  std::string out = d.file;
  if (d.location.line > 0) {
    out.append(":").append(std::to_string(d.location.line));
    out.append(":").append(std::to_string(d.location.column));
  }
  out.append(": error: ").append(d.message);
  return out;
}

}  // namespace morphox
