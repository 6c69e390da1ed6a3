#include "morphox/diagnostic.h"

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

namespace {

std::string first_message(const std::vector<Diagnostic>& diagnostics) {
  return diagnostics.empty() ? std::string("invalid scene") : format_diagnostic(diagnostics[0]);
}

}  // namespace

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(first_message(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace morphox
