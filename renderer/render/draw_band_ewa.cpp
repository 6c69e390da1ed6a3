#include "renderer/render/band_drawing.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {

void draw_band_ewa(const MeshBand& band, const PreparedScene& prepared) {
  band_drawing_detail::draw_triangles(
      band, sampler_factory<Filter::ewa>(prepared.source, prepared.pyramid));
}

}  // namespace morphox::render_detail
