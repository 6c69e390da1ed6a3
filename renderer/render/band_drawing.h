#pragma once
// Internal to renderer/render: the triangle loop of draw_mesh for one band of rows, one
// translation unit per filter (draw_band_<filter>.cpp). Each filter's pixel loops are then
// compiled apart, so that how much the compiler inlines into one filter's loops (it stops
// inlining once a unit has grown enough) does not depend on the others.

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "morphox/vec2.h"
#include "morphox/image.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/rgba.h"
#include "renderer/render/prepare.h"

namespace morphox::render_detail {

// One band of draw_mesh's frame: the triangles to draw into it and where they go.
struct MeshBand {
  const RestMesh& mesh;
  const std::vector<Vec2>& canvas_vertices;  // the mesh's vertices on the canvas
  std::span<const Vec2> source_vertices;     // and in the source
  std::span<const SnappedTriangle> snapped;  // per mesh triangle
  std::span<const std::uint32_t> triangles;  // the indices into `snapped` this band draws
  int row0, row1;                            // the band's canvas rows [row0, row1)
  int width;                                 // of the canvas
  std::int32_t* owners;                      // (row1 − row0) × width keys, row row0 first
  float* frame;                              // the canvas's RGBA pixels (all rows)
  Rgba under;        // the background, composited under each sample unless transparent
  bool transparent;  // the background is (0, 0, 0, 0)

  // The canvas → source map of the triangle with key `key`.
  Affine affine_of(std::int32_t key) const {
    const auto& tri = mesh.triangles[key & ~kBackFacingBit];
    return source_from_canvas(canvas_vertices[tri[0]], canvas_vertices[tri[1]],
                              canvas_vertices[tri[2]], source_vertices[tri[0]],
                              source_vertices[tri[1]], source_vertices[tri[2]]);
  }
};

// Draws the band's triangles with prepared.settings.filter: a pixel is shaded whenever a
// triangle with a lower key claims it, so the lowest key's sample is what remains, in any
// drawing order. With an injective map every pixel is shaded exactly once.
void draw_band_triangles(const MeshBand& band, const PreparedScene& prepared);

// The filters' units.
void draw_band_nearest(const MeshBand& band, const PreparedScene& prepared);
void draw_band_bilinear(const MeshBand& band, const PreparedScene& prepared);
void draw_band_bicubic(const MeshBand& band, const PreparedScene& prepared);
void draw_band_ewa(const MeshBand& band, const PreparedScene& prepared);
void draw_band_adaptive(const MeshBand& band, const PreparedScene& prepared);

namespace band_drawing_detail {

// Everything below is inlined into draw_triangles, whatever the compiler's size limits: a
// call per triangle would keep the pixel loop's values in memory.

// Shades the band's pixels that `triangle` (canvas → source map m, key `key`) claims with
// sample_at(source position), composited over band.under if kOverBackground.
template <bool kOverBackground, typename SampleAt>
[[gnu::always_inline]] inline void shade_triangle(const MeshBand& band,
                                                  const SnappedTriangle& triangle, const Affine& m,
                                                  SampleAt sample_at) {
  // The span loop works on local copies of everything it reads, so the compiler keeps them in
  // registers across stores.
  const int row0 = band.row0, width = band.width;
  std::int32_t* const band_owners = band.owners;
  float* const frame = band.frame;
  const Rgba under = band.under;
  const std::int32_t key = triangle.key;
  for_each_claimed_span(triangle, row0, band.row1, [=](int row, int first, int last) {
    std::int32_t* const owner = band_owners + std::size_t(row - row0) * width;
    float* const pixel = frame + std::size_t(row) * width * 4;
    // m.apply(col + 0.5, row + 0.5) with the terms that do not change along the row summed
    // once (differs from m.apply by rounding only).
    const double y = row + 0.5, u0 = m.b * y + m.c, v0 = m.e * y + m.f;
    double x = first + 0.5;  // exact: integer + 0.5 steps of 1
    for (int col = first; col < last; ++col, x += 1.0) {
      if (key >= owner[col]) continue;
      owner[col] = key;
      const Rgba sample = sample_at(Vec2{m.a * x + u0, m.d * x + v0});
      store_rgba(kOverBackground ? sample + (1.0f - sample[3]) * under : sample, pixel + 4 * col);
    }
  });
}

// shade_triangle with `sampler`; triangles whose source positions all lie well inside the image
// skip the filter's per-pixel edge tests (source_box.h: the same samples, fewer instructions).
template <bool kOverBackground, typename Sampler>
[[gnu::always_inline]] inline void shade_with(const MeshBand& band, const SnappedTriangle& triangle,
                                              const Affine& m, const Sampler& sampler) {
  if constexpr (requires { sampler.inside(Vec2{}); }) {
    if (sampler.interior(source_box(m, triangle))) {
      shade_triangle<kOverBackground>(band, triangle, m,
                                      [&sampler](Vec2 p) { return sampler.inside(p); });
      return;
    }
  }
  shade_triangle<kOverBackground>(band, triangle, m, sampler);
}

// The loop the filters' units instantiate, with sampler_for from render_internal.h's
// sampler_factory.
template <typename SamplerFor, bool kOverBackground>
void draw_triangles(const MeshBand& band, SamplerFor sampler_for,
                    std::bool_constant<kOverBackground>) {
  for (std::uint32_t i : band.triangles) {
    const SnappedTriangle& triangle = band.snapped[i];
    const Affine m = band.affine_of(triangle.key);
    const auto sampler = sampler_for(m);
    // A filter may hand over a simpler sampler for this triangle's footprint (a pixel loop
    // without its out-of-line paths keeps its values in registers).
    if constexpr (requires { sampler.specialise([](const auto&) {}); }) {
      sampler.specialise([&](const auto& chosen) __attribute__((always_inline)) {
        shade_with<kOverBackground>(band, triangle, m, chosen);
      });
    } else {
      shade_with<kOverBackground>(band, triangle, m, sampler);
    }
  }
}

// draw_triangles for the band's background: one instantiation without compositing, for the
// usual transparent background.
template <typename SamplerFor>
void draw_triangles(const MeshBand& band, SamplerFor sampler_for) {
  if (band.transparent) {
    draw_triangles(band, sampler_for, std::false_type{});
  } else {
    draw_triangles(band, sampler_for, std::true_type{});
  }
}

}  // namespace band_drawing_detail

}  // namespace morphox::render_detail
