#include "renderer/render/band_drawing.h"

namespace morphox::render_detail {

template void draw_band<Filter::nearest>(const MeshBand& band, const PreparedScene& prepared);

}  // namespace morphox::render_detail
