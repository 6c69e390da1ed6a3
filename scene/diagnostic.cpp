#include "scene/diagnostic.h"

namespace morphox {

std::string format_diagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.location.line > 0) {
    out += ":" + std::to_string(d.location.line) + ":" + std::to_string(d.location.column);
  }
  return out + ": error: " + d.message;
}

}  // namespace morphox
