#include "renderer/render/band_drawing.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "renderer/raster/mip_pyramid.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {
namespace {

constexpr int kWidth = 20, kHeight = 12;

// A 24 × 16 premultiplied noise source (colour at most alpha) and the filter and background.
PreparedScene prepared_with(Filter filter, std::array<float, 4> background) {
  PreparedScene prepared;
  prepared.settings.canvas_width = kWidth;
  prepared.settings.canvas_height = kHeight;
  prepared.settings.filter = filter;
  prepared.settings.background = background;
  prepared.source = Image(24, 16);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 24; ++x) {
      float* p = prepared.source.at(x, y);
      p[3] = unit(rng);
      for (int c = 0; c < 3; ++c) p[c] = p[3] * unit(rng);
    }
  }
  prepared.pyramid = build_mip_pyramid(prepared.source);
  return prepared;
}

// Every filter's unit shades each pixel centre a triangle claims with the filter's sample of the
// lowest key claiming it (a triangle overlapping another loses to the lower index), composited
// over an opaque background, and leaves the pixels nothing claims alone. The triangles'
// Jacobians magnify, squash 2.6× along one axis (the adaptive filter's probes) and keep the
// scale, and some lie well inside the source (the samplers' interior fast paths).
TEST(BandDrawing, EveryFilterShadesTheLowestKeysSampleAtEachClaimedCentre) {
  RestMesh mesh;
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}, {4, 5, 6}};
  const std::vector<Vec2> canvas = {{1.2, 1.3}, {12.7, 1.1}, {1.4, 10.6}, {12.2, 10.9},
                                    {2.1, 2.2}, {18.6, 3.4}, {6.3, 11.8}};
  const std::vector<Vec2> source = {{3.0, 3.0}, {10.0, 3.5}, {3.2, 9.0}, {22.0, 12.5},
                                    {5.0, 4.0}, {19.0, 5.1}, {8.7, 13.9}};
  for (const Filter filter :
       {Filter::nearest, Filter::bilinear, Filter::bicubic, Filter::ewa, Filter::adaptive}) {
    for (const std::array<float, 4> background :
         {std::array<float, 4>{0, 0, 0, 0}, std::array<float, 4>{0.2f, 0.3f, 0.4f, 1.0f}}) {
      SCOPED_TRACE(int(filter));
      const PreparedScene prepared = prepared_with(filter, background);
      DeformedMesh deformed = place_mesh(mesh, canvas, kWidth, kHeight, true, {}, {});
      ASSERT_EQ(deformed.bands.count(), 1u);
      deformed.start_claiming();
      Image frame(kWidth, kHeight);
      for (float& v : frame.pixels()) v = -1.0f;  // untouched pixels keep it
      const bool transparent = background == std::array<float, 4>{0, 0, 0, 0};
      const MeshBand band{.deformed = deformed,
                          .source_vertices = source,
                          .triangles = deformed.bands.band(0),
                          .rows = {0, kHeight},
                          .owners = deformed.unclaim_rows({0, kHeight}),
                          .frame = frame.pixels().data(),
                          .under = load_rgba(background.data()),
                          .transparent = transparent};
      draw_band_triangles(band, prepared);

      // The reference: per pixel the lowest claiming key, its sampler at the centre.
      std::vector<std::int32_t> expected(kWidth * kHeight, kNoOwner);
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& tri = mesh.triangles[i];
        SnappedTriangle t;
        ASSERT_TRUE(snap_triangle(canvas[tri[0]], canvas[tri[1]], canvas[tri[2]], std::int32_t(i),
                                  kWidth, kHeight, t));
        for_each_claimed_pixel(t, 0, kHeight, [&](int col, int row) {
          std::int32_t& owner = expected[row * kWidth + col];
          owner = std::min(owner, t.key);
        });
      }
      int shaded = 0;
      with_filter(prepared.source, filter, prepared.pyramid, [&](auto sampler_for) {
        for (int row = 0; row < kHeight; ++row) {
          for (int col = 0; col < kWidth; ++col) {
            const std::int32_t key = expected[row * kWidth + col];
            ASSERT_EQ(deformed.owner_row(row)[col], key) << col << "," << row;
            const float* got = frame.at(col, row);
            if (key == kNoOwner) {
              for (int c = 0; c < 4; ++c) ASSERT_EQ(got[c], -1.0f);
              continue;
            }
            ++shaded;
            const Affine m = band.affine_of(key);
            Rgba want = sampler_for(m)(m.apply(col + 0.5, row + 0.5));
            if (!transparent) want += (1.0f - want[3]) * band.under;
            // The loop sums the row's constant terms first: the same position up to rounding.
            for (int c = 0; c < 4; ++c) ASSERT_NEAR(got[c], want[c], 1e-5) << col << "," << row;
          }
        }
      });
      EXPECT_GT(shaded, 120);
    }
  }
}

}  // namespace
}  // namespace morphox::render_detail
