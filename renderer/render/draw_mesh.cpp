#include <algorithm>
#include <array>

#include "core/parallel.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/render/band_drawing.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {
namespace {

// Writes `under` into the pixels of the band starting at row0 that no triangle claimed
// (`owners` covers the band). Checks 16 owners at a time (a loop the compiler vectorizes):
// most bands are fully covered.
void fill_unowned(const std::vector<std::int32_t>& owners, Rgba under, Image& out, int row0) {
  const std::size_t count = owners.size();
  const std::size_t first_pixel = std::size_t(row0) * out.width();
  constexpr std::size_t kChunk = 16;
  for (std::size_t begin = 0; begin < count; begin += kChunk) {
    const std::size_t end = std::min(count, begin + kChunk);
    bool any = false;
    if (end - begin == kChunk) {
      for (std::size_t i = 0; i < kChunk; ++i) any |= owners[begin + i] == kNoOwner;
    } else {
      for (std::size_t i = begin; i < end; ++i) any |= owners[i] == kNoOwner;
    }
    if (!any) continue;
    for (std::size_t i = begin; i < end; ++i) {
      if (owners[i] == kNoOwner) store_rgba(under, out.pixels().data() + (first_pixel + i) * 4);
    }
  }
}

}  // namespace

Image draw_mesh(const PreparedScene& prepared, const RestMesh& mesh, bool draw_exterior,
                const std::vector<Vec2>& canvas_vertices, std::span<const Vec2> source_vertices,
                std::span<const MeshBoundaryEdge> boundary, const std::vector<bool>& drawn) {
  const RenderSettings& settings = prepared.settings;
  const int width = settings.canvas_width, height = settings.canvas_height;
  Image out = Image::uninitialised(width, height);  // the bands below write every pixel
  const SnappedTriangles snapped =
      snap_drawn_triangles(mesh, draw_exterior, canvas_vertices, width, height, drawn);
  // Bin triangles into bands of rows; each band is then drawn independently.
  const TriangleBands band_triangles = bin_triangles_by_band(snapped, height, kBandRows);
  const int bands = int(band_triangles.count());

  const std::array<float, 4> background = settings.background;
  const MipPyramid& pyramid = prepared.pyramid;
  const double feather = settings.feather;
  const std::vector<BoundarySegment> segments =
      boundary_segments(mesh.triangles, boundary, canvas_vertices);
  const std::vector<std::vector<std::uint32_t>> band_segments =
      bin_segments(segments, height, kBandRows, feather);
  // Each band draws its triangles straight into the frame (band_drawing.h), then the pixels
  // no triangle claimed and the antialiased boundary.
  const Rgba under = load_rgba(background.data());
  const bool transparent = background == std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f};
  parallel_for(0, std::size_t(bands), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    std::vector<std::int32_t> owners(std::size_t(row1 - row0) * width, kNoOwner);
    const MeshBand mesh_band{.mesh = mesh,
                             .canvas_vertices = canvas_vertices,
                             .source_vertices = source_vertices,
                             .snapped = snapped,
                             .triangles = band_triangles.band(band),
                             .row0 = row0,
                             .row1 = row1,
                             .width = width,
                             .owners = owners.data(),
                             .frame = out.pixels().data(),
                             .under = under,
                             .transparent = transparent};
    draw_band_triangles(mesh_band, prepared);
    fill_unowned(owners, under, out, row0);
    // Boundary pixels: the sample (at the centre, through the owner's map or, for a centre
    // outside, the boundary triangle's) weighted by the pixel's coverage.
    with_filter(prepared.source, settings.filter, pyramid, [&](auto sampler_for) {
      std::vector<float> distance;
      soften_edges(
          segments, band_segments[band], width, row0, row1, feather, distance,
          [&](int col, int row) {
            return owners[std::size_t(row - row0) * width + col] != kNoOwner;
          },
          [&](int col, int row, std::int32_t key, float weight) {
            const std::int32_t owner = owners[std::size_t(row - row0) * width + col];
            const Affine m = mesh_band.affine_of(owner != kNoOwner ? owner : key);
            const Rgba sample = weight * sampler_for(m)(m.apply(col + 0.5, row + 0.5));
            store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));
          });
    });
  });
  return out;
}

}  // namespace morphox::render_detail
