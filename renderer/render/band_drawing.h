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

#include "morphox/image.h"
#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/rgba.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/mesh_passes.h"
#include "renderer/render/prepare.h"
#include "renderer/render/render_internal.h"
#include "renderer/render/triangle_passes.h"

namespace morphox::render_detail {

// One band of draw_mesh's frame: the triangles to draw into it and where they go.
struct MeshBand {
  const DeformedMesh& deformed;              // the mesh on the canvas
  std::span<const Vec2> source_vertices;     // the mesh's vertices in the source
  std::span<const std::uint32_t> triangles;  // the indices into deformed.snapped it draws
  BandRows rows;                             // the band's canvas rows
  std::int32_t* owners;                      // the rows' owners (DeformedMesh::unclaim_rows)
  float* frame;                              // the canvas's RGBA pixels (all rows)
  Rgba under;        // the background, composited under each sample unless transparent
  bool transparent;  // the background is (0, 0, 0, 0)
  // The st and motion passes to write where the triangles claim pixels, or null.
  const MeshPassTargets* passes = nullptr;

  // The canvas → source map of the triangle with key `key`.
  Affine affine_of(std::int32_t key) const { return deformed.map_to(source_vertices, key); }
};

// Draws the band's triangles with prepared.settings.filter: a pixel is shaded whenever a
// triangle with a lower key claims it (claim_pixel), so the lowest key's sample (and passes)
// is what remains, in any drawing order, and band.owners ends up holding that key. With an
// injective map every pixel is shaded exactly once.
void draw_band_triangles(const MeshBand& band, const PreparedScene& prepared);

// draw_band_triangles for one filter, instantiated in that filter's unit only (the explicit
// instantiation declarations below keep the other units from compiling its loops).
template <Filter kFilter>
void draw_band(const MeshBand& band, const PreparedScene& prepared);

namespace band_drawing_detail {

// Everything below is inlined into draw_triangles, whatever the compiler's size limits: a
// call per triangle would keep the pixel loop's values in memory.

// The passes of a drawing without data passes: nothing to write.
struct NoPasses {
  struct Row {
    [[gnu::always_inline]] void write(std::size_t, double, double) const {}
    [[gnu::always_inline]] void step() {}
  };
  [[gnu::always_inline]] Row row(int, int) const { return {}; }
};

// Shades the band's pixels that `triangle` (canvas → source map m, key `key`) claims with
// sample_at(source position), composited over band.under if kOverBackground, then writes the
// triangle's `passes` (TrianglePasses or NoPasses) at the pixels it took.
template <bool kOverBackground, typename SampleAt, typename Passes>
[[gnu::always_inline]] inline void shade_triangle(const MeshBand& band,
                                                  const SnappedTriangle& triangle, const Affine& m,
                                                  SampleAt sample_at, const Passes& passes) {
  // The span loop works on local copies of everything it reads, so the compiler keeps them in
  // registers across stores.
  const int row0 = band.rows.row0, width = band.deformed.width;
  std::int32_t* const band_owners = band.owners;
  float* const frame = band.frame;
  const Rgba under = band.under;
  const std::int32_t key = triangle.key;
  for_each_claimed_span(triangle, row0, band.rows.row1, [=, &passes](int row, int first, int last) {
    std::int32_t* const owner = band_owners + std::size_t(row - row0) * width;
    const std::size_t row_first = std::size_t(row) * width;  // the row's first canvas pixel
    float* const pixel = frame + 4 * row_first;
    // m.apply(col + 0.5, row + 0.5) with the terms that do not change along the row summed
    // once (differs from m.apply by rounding only).
    const double y = row + 0.5, u0 = m.b * y + m.c, v0 = m.e * y + m.f;
    auto row_passes = passes.row(row, first);
    double x = first + 0.5;  // exact: integer + 0.5 steps of 1
    for (int col = first; col < last; ++col, x += 1.0, row_passes.step()) {
      if (!claim_pixel(owner[col], key)) continue;
      const double ax = m.a * x, dx = m.d * x;
      const Rgba sample = sample_at(Vec2{ax + u0, dx + v0});
      store_rgba(kOverBackground ? sample + (1.0f - sample[3]) * under : sample, pixel + 4 * col);
      row_passes.write(row_first + col, ax, dx);
    }
  });
}

// shade_triangle with `sampler`; triangles whose source positions all lie well inside the image
// skip the filter's per-pixel edge tests (source_box.h: the same samples, fewer instructions).
template <bool kOverBackground, typename Sampler, typename Passes>
[[gnu::always_inline]] inline void shade_with(const MeshBand& band, const SnappedTriangle& triangle,
                                              const Affine& m, const Sampler& sampler,
                                              const Passes& passes) {
  if constexpr (requires { sampler.inside(Vec2{}); }) {
    if (sampler.interior(source_box(m, triangle))) {
      shade_triangle<kOverBackground>(
          band, triangle, m, [&sampler](Vec2 p) { return sampler.inside(p); }, passes);
      return;
    }
  }
  shade_triangle<kOverBackground>(band, triangle, m, sampler, passes);
}

// Draws one triangle (canvas → source map m) with its sampler from sampler_for.
template <bool kOverBackground, typename SamplerFor, typename Passes>
[[gnu::always_inline]] inline void draw_triangle(const MeshBand& band,
                                                 const SnappedTriangle& triangle, const Affine& m,
                                                 const SamplerFor& sampler_for,
                                                 const Passes& passes) {
  const auto sampler = sampler_for(m);
  // A filter may hand over a simpler sampler for this triangle's footprint (a pixel loop
  // without its out-of-line paths keeps its values in registers).
  if constexpr (requires { sampler.specialise([](const auto&) {}); }) {
    sampler.specialise([&](const auto& chosen) __attribute__((always_inline)) {
      shade_with<kOverBackground>(band, triangle, m, chosen, passes);
    });
  } else {
    shade_with<kOverBackground>(band, triangle, m, sampler, passes);
  }
}

// The loop of draw_band, with sampler_for from render_internal.h's sampler_factory, writing
// the passes kSt and kMotion say (none: no data passes in the pixel loop).
template <typename SamplerFor, bool kOverBackground, bool kSt, bool kMotion>
void draw_triangles(const MeshBand& band, SamplerFor sampler_for,
                    std::bool_constant<kOverBackground>, std::bool_constant<kSt>,
                    std::bool_constant<kMotion>) {
  for (std::uint32_t i : band.triangles) {
    const SnappedTriangle& triangle = band.deformed.snapped[i];
    if constexpr (kSt || kMotion) {
      const TrianglePasses<kSt, kMotion> passes(*band.passes, band.deformed, band.source_vertices,
                                                triangle.key);
      draw_triangle<kOverBackground>(band, triangle, passes.source, sampler_for, passes);
    } else {
      draw_triangle<kOverBackground>(band, triangle, band.affine_of(triangle.key), sampler_for,
                                     NoPasses{});
    }
  }
}

// draw_triangles for the band's background and passes: one instantiation without compositing,
// for the usual transparent background, and one without passes, for the usual frame.
template <typename SamplerFor>
void draw_triangles(const MeshBand& band, SamplerFor sampler_for) {
  auto draw = [&](auto over_background) {
    if (band.passes) {
      with_pass_set(*band.passes, [&](auto st, auto motion) {
        draw_triangles(band, sampler_for, over_background, st, motion);
      });
    } else {
      draw_triangles(band, sampler_for, over_background, std::false_type{}, std::false_type{});
    }
  };
  if (band.transparent) {
    draw(std::false_type{});
  } else {
    draw(std::true_type{});
  }
}

}  // namespace band_drawing_detail

template <Filter kFilter>
void draw_band(const MeshBand& band, const PreparedScene& prepared) {
  band_drawing_detail::draw_triangles(band,
                                      sampler_factory<kFilter>(prepared.source, prepared.pyramid));
}

extern template void draw_band<Filter::nearest>(const MeshBand&, const PreparedScene&);
extern template void draw_band<Filter::bilinear>(const MeshBand&, const PreparedScene&);
extern template void draw_band<Filter::bicubic>(const MeshBand&, const PreparedScene&);
extern template void draw_band<Filter::ewa>(const MeshBand&, const PreparedScene&);
extern template void draw_band<Filter::adaptive>(const MeshBand&, const PreparedScene&);

}  // namespace morphox::render_detail
