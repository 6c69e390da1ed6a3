#include "renderer/render/band_drawing.h"

namespace morphox::render_detail {

void draw_band_triangles(const MeshBand& band, const PreparedScene& prepared) {
  switch (prepared.settings.filter) {
    case Filter::nearest:
      return draw_band_nearest(band, prepared);
    case Filter::bilinear:
      return draw_band_bilinear(band, prepared);
    case Filter::bicubic:
      return draw_band_bicubic(band, prepared);
    case Filter::ewa:
      return draw_band_ewa(band, prepared);
    case Filter::adaptive:
      return draw_band_adaptive(band, prepared);
  }
}

}  // namespace morphox::render_detail
