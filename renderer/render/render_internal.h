#pragma once
// Internal to renderer/render: the pieces the forward, inverse and coverage renderers share
// and the data passes (the filter dispatch, the antialiased silhouette and the mesh drawer).

#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "morphox/image.h"
#include "renderer/image/image_view.h"
#include "renderer/raster/adaptive_filter.h"
#include "renderer/raster/coverage_cells.h"
#include "renderer/raster/ewa.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/sampling.h"
#include "renderer/raster/silhouette.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/mesh_passes.h"
#include "renderer/render/prepare.h"

namespace morphox::render_detail {

// The one switch over the filters: calls body(std::integral_constant<Filter, filter>{}), so
// that body is instantiated once per filter with the filter known at compile time.
template <typename Body>
void dispatch_filter(Filter filter, Body body) {
  switch (filter) {
    case Filter::nearest:
      return body(std::integral_constant<Filter, Filter::nearest>{});
    case Filter::bilinear:
      return body(std::integral_constant<Filter, Filter::bilinear>{});
    case Filter::bicubic:
      return body(std::integral_constant<Filter, Filter::bicubic>{});
    case Filter::ewa:
      return body(std::integral_constant<Filter, Filter::ewa>{});
    case Filter::adaptive:
      return body(std::integral_constant<Filter, Filter::adaptive>{});
  }
}

// The sampler factory of kFilter: sampler_for(m) gives the sampler (source position →
// premultiplied RGBA) for pixels whose canvas → source map is the affine m (its linear part is
// the Jacobian the ewa and adaptive footprints come from).
template <Filter kFilter>
auto sampler_factory(const Image& source, const MipPyramid& pyramid) {
  const ImageView view = source;  // by value: the samplers keep it in registers
  if constexpr (kFilter == Filter::nearest) {
    return [view](const Affine&) {
      return [view](Vec2 p) {
        float o[4];
        sample_nearest(view, p, o);
        return load_rgba(o);
      };
    };
  } else if constexpr (kFilter == Filter::bilinear) {
    return [sampler = BilinearSampler(view)](const Affine&) { return sampler; };
  } else if constexpr (kFilter == Filter::bicubic) {
    return [view](const Affine&) { return [view](Vec2 p) { return bicubic_rgba(view, p); }; };
  } else if constexpr (kFilter == Filter::ewa) {
    return [&source, &pyramid](const Affine& m) {
      const EwaFootprint f = ewa_footprint(m.a, m.b, m.d, m.e, pyramid.level_count());
      return [&source, &pyramid, f](Vec2 p) { return ewa_rgba(source, pyramid, f, p); };
    };
  } else {
    static_assert(kFilter == Filter::adaptive);
    return [&source, &pyramid](const Affine& m) {
      return AdaptiveSampler(source, pyramid,
                             adaptive_footprint(m.a, m.b, m.d, m.e, pyramid.level_count()));
    };
  }
}

// Calls body(sampler_factory<filter>(source, pyramid)): one instantiation of body per filter,
// so that the sampler inlines into the caller's pixel loop.
template <typename Body>
void with_filter(const Image& source, Filter filter, const MipPyramid& pyramid, Body body) {
  dispatch_filter(
      filter, [&](auto kind) { body(sampler_factory<decltype(kind)::value>(source, pyramid)); });
}

// Antialiased silhouette and feather for canvas rows [row0, row1): calls
// shade(col, row, key, weight) for every pixel whose weight differs from the pixel-centre rule's
// (1 where inside(col, row), else 0), with key the boundary segment's (the pixel's triangle
// when its centre lies outside the drawn region). weight = the exact fraction of the pixel in
// the region, times with feather > 0 the feather weight of the centre's distance to the
// boundary (0 for centres outside). `distance` is scratch space.
template <typename Inside, typename Shade>
void soften_edges(std::span<const BoundarySegment> segments,
                  std::span<const std::uint32_t> band_segments, int width, int row0, int row1,
                  double feather, std::vector<float>& distance, Inside inside, Shade shade) {
  if (band_segments.empty()) return;
  const bool feathered = feather > 0.0;
  if (feathered) {
    distance.resize(std::size_t(row1 - row0) * width);
    boundary_distances(segments, band_segments, width, row0, row1, feather, distance);
  }
  for (const CoverageCell& cell : coverage_cells(segments, band_segments, width, row0, row1)) {
    const bool in = inside(cell.col, cell.row);
    float weight = cell.coverage;
    if (feathered) {
      float& d = distance[std::size_t(cell.row - row0) * width + cell.col];
      weight = in ? weight * feather_weight(d, feather) : 0.0f;
      d = float(feather);  // done: the feather pass below skips it
    }
    if (in ? weight >= 1.0f : weight <= 0.0f) continue;
    shade(cell.col, cell.row, cell.key, weight);
  }
  if (!feathered) return;
  for (int row = row0; row < row1; ++row) {
    const float* line = distance.data() + std::size_t(row - row0) * width;
    for (int col = 0; col < width; ++col) {
      if (line[col] < feather && inside(col, row)) {
        shade(col, row, kNoOwner, feather_weight(line[col], feather));
      }
    }
  }
}

// Draws `deformed` (a mesh placed on the canvas, place_mesh), sampling the source at the
// linear interpolation of `source_vertices` (source pixel space, one per mesh vertex) in each
// triangle, and finds its owners on the way: every pixel centre shows its owner's sample, the
// pixels along deformed.boundary are antialiased with exact coverage (and feathered), the others
// show the background. With `passes`, writes the st and motion passes of every pixel too.
Image draw_mesh(const PreparedScene& prepared, DeformedMesh& deformed,
                std::span<const Vec2> source_vertices, const MeshPassTargets* passes = nullptr);

// The canvas for `pose`, inverse mapping (inverse_render.cpp); `cancel` polled per band of rows.
Image render_inverse(const PreparedScene& prepared, const Pose& pose,
                     const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox::render_detail
