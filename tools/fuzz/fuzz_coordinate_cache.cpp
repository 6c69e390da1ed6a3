// libFuzzer target: coordinate cache entries (renderer/cache/coordinate_cache.h,
// read_coordinate_cache_entry: what `--cache DIR` reads) decoded against the keys of
// fuzz_inputs.h's scenes, as they are and with their checksum made right (cache_entry.h). An
// entry that is accepted must fit its key and be usable as the renderer uses it: its mesh
// deformed for every key pose.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/cache/coordinate_cache.h"
#include "renderer/deform/deform_mesh.h"
#include "tools/fuzz/cache_entry.h"
#include "tools/fuzz/fuzz_inputs.h"

namespace {

using namespace morphox;

const std::vector<RenderPlan>& plans() {
  static const std::vector<RenderPlan> plans = fuzz::coordinate_cache_plans();
  return plans;
}

void decode(const std::string& bytes) {
  for (const RenderPlan& plan : plans()) {
    const CoordinateCacheKey key = plan.cache_key();
    RestMesh mesh;
    CoordinateTable table;
    if (read_coordinate_cache_entry(bytes, key, mesh, table) != CacheLookup::hit) continue;
    // The key's table form: the same basis, or none.
    const std::optional<PoseBasis>& basis = key.coordinates->basis;
    if (basis.has_value() != table.basis.has_value()) __builtin_trap();
    if (basis && (basis->directions != table.basis->directions ||
                  basis->remove_affine != table.basis->remove_affine)) {
      __builtin_trap();
    }
    std::vector<Vec2> out(mesh.vertices.size());
    for (const Pose& pose : plan.timeline.key_poses()) {
      deform_mesh_vertices(table, mesh, key.rest_cage, pose, out);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::decode_as_is_and_fixed(data, size, decode);
  return 0;
}
