#include <array>
#include <vector>

#include "renderer/render/band_drawing.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {

Image draw_mesh(const PreparedScene& prepared, DeformedMesh& deformed,
                std::span<const Vec2> source_vertices, const MeshPassTargets* passes) {
  const RenderSettings& settings = prepared.settings;
  const int width = deformed.width, height = deformed.height;
  Image out = Image::uninitialised(width, height);  // the bands below write every pixel
  const std::array<float, 4> background = settings.background;
  const double feather = settings.feather;
  const std::vector<std::vector<std::uint32_t>> band_segments =
      bin_segments(deformed.boundary, height, kBandRows, feather);
  // Each band finds its owners while it draws its triangles straight into the frame
  // (band_drawing.h), then the pixels no triangle owns and the antialiased boundary.
  const Rgba under = load_rgba(background.data());
  const bool transparent = background == std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f};
  deformed.start_claiming();
  for_each_band(
      height,
      [&](std::size_t band, BandRows rows) {
        std::int32_t* const owners = deformed.unclaim_rows(rows);
        const MeshBand mesh_band{.deformed = deformed,
                                 .source_vertices = source_vertices,
                                 .triangles = deformed.bands.band(band),
                                 .rows = rows,
                                 .owners = owners,
                                 .frame = out.pixels().data(),
                                 .under = under,
                                 .transparent = transparent,
                                 .passes = passes};
        draw_band_triangles(mesh_band, prepared);
        // The background (and no passes) where no triangle owns the pixel.
        const std::size_t first = std::size_t(rows.row0) * width;
        for_each_unowned(deformed, rows, [&](std::size_t i) {
          store_rgba(under, out.pixels().data() + 4 * (first + i));
          if (passes) passes->clear(first + i);
        });
        if (passes) write_band_coverage(*passes, deformed, band, rows);
        // Boundary pixels: the sample (at the centre, through the owner's map or, for a centre
        // outside, the boundary triangle's) weighted by the pixel's coverage.
        with_filter(prepared.source, settings.filter, prepared.pyramid, [&](auto sampler_for) {
          std::vector<float> distance;
          soften_edges(
              deformed.boundary, band_segments[band], width, rows.row0, rows.row1, feather,
              distance, [&](int col, int row) { return deformed.owner_row(row)[col] != kNoOwner; },
              [&](int col, int row, std::int32_t key, float weight) {
                const std::int32_t owner = deformed.owner_row(row)[col];
                const Affine m = mesh_band.affine_of(owner != kNoOwner ? owner : key);
                const Rgba sample = weight * sampler_for(m)(m.apply(col + 0.5, row + 0.5));
                store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));
              });
        });
      },
      deformed.cancel);
  return out;
}

}  // namespace morphox::render_detail
