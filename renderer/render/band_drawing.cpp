#include "renderer/render/band_drawing.h"

namespace morphox::render_detail {

void draw_band_triangles(const MeshBand& band, const PreparedScene& prepared) {
  dispatch_filter(prepared.settings.filter,
                  [&](auto kind) { draw_band<decltype(kind)::value>(band, prepared); });
}

}  // namespace morphox::render_detail
