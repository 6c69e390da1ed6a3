// libFuzzer target: traced-cage cache entries (renderer/trace/trace_cache.h,
// read_trace_cache_entry: what every `cage: {trace: …}` scene reads) decoded against the keys
// of fuzz_inputs.h, as they are and with their checksum made right (cache_entry.h). An entry
// that is accepted must be a cage the trace could have given: finite, a simple polygon, with
// the vertex count asked for.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/polygon.h"
#include "renderer/trace/trace_cache.h"
#include "tools/fuzz/cache_entry.h"
#include "tools/fuzz/fuzz_inputs.h"

namespace {

using namespace morphox;

void decode(const std::string& bytes) {
  static const AlphaPlane alpha = fuzz::trace_cache_alpha();
  static const std::vector<TraceOptions> options = fuzz::trace_cache_options();
  for (const TraceOptions& o : options) {
    TracedCage cage;
    if (read_trace_cache_entry(bytes, alpha, o, cage) != CacheLookup::hit) continue;
    if (cage.vertices.size() < 3 || !is_simple_polygon(cage.vertices)) __builtin_trap();
    if (o.vertices && cage.vertices.size() != std::size_t(*o.vertices)) __builtin_trap();
    for (const Vec2& v : cage.vertices) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) __builtin_trap();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::decode_as_is_and_fixed(data, size, decode);
  return 0;
}
