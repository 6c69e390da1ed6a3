#include "renderer/render/frame_renderer.h"

#include <algorithm>
#include <array>
#include <type_traits>

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/coordinates/harmonic.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/raster/coverage_cells.h"
#include "renderer/raster/ewa.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/sampling.h"
#include "renderer/raster/silhouette.h"
#include "renderer/render/motion_blur.h"

namespace morphox {
namespace {

constexpr int kBandRows = 32;

// The pyramid the ewa filter reads: the prepared one, or (for a scene prepared with another
// filter) one built into `local` for this frame.
const MipPyramid& pyramid_for(const PreparedScene& prepared, const Scene& scene,
                              MipPyramid& local) {
  if (scene.sampling.filter != Filter::ewa || prepared.pyramid.level_count() > 1 ||
      (prepared.source.width <= 1 && prepared.source.height <= 1)) {
    return prepared.pyramid;
  }
  local = build_mip_pyramid(prepared.source);
  return local;
}

// Calls body(sampler_for) where sampler_for(m) gives the sampler (source position → premultiplied
// RGBA) of `filter` for pixels whose canvas → source map is the affine m (its linear part is the
// Jacobian the ewa footprint comes from). One instantiation per filter, so that the sampler
// inlines into the caller's pixel loop.
template <typename Body>
void with_filter(const Image& source, Filter filter, const MipPyramid& pyramid, Body body) {
  const ImageView view = source;  // by value: the samplers keep it in registers
  switch (filter) {
    case Filter::nearest:
      body([view](const Affine&) {
        return [view](Vec2 p) {
          float o[4];
          sample_nearest(view, p, o);
          return load_rgba(o);
        };
      });
      return;
    case Filter::bilinear:
      body([sampler = BilinearSampler(view)](const Affine&) { return sampler; });
      return;
    case Filter::bicubic:
      body([view](const Affine&) { return [view](Vec2 p) { return bicubic_rgba(view, p); }; });
      return;
    case Filter::ewa:
      body([&source, &pyramid](const Affine& m) {
        const EwaFootprint f = ewa_footprint(m.a, m.b, m.d, m.e, pyramid.level_count());
        return [&source, &pyramid, f](Vec2 p) { return ewa_rgba(source, pyramid, f, p); };
      });
      return;
  }
}

void fill_background(Image& image, const std::array<float, 4>& background) {
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    for (int c = 0; c < 4; ++c) image.pixels[i + c] = background[c];
  }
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

// Writes `under` into the pixels of the band starting at row0 that no triangle claimed
// (`owners` covers the band). Checks 16 owners at a time (a loop the compiler vectorizes):
// most bands are fully covered.
void fill_unowned(const std::vector<std::int32_t>& owners, Rgba under, Image& out, int row0) {
  const std::size_t count = owners.size();
  const std::size_t first_pixel = std::size_t(row0) * out.width;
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
      if (owners[i] == kNoOwner) store_rgba(under, out.pixels.data() + (first_pixel + i) * 4);
    }
  }
}

// Draws `mesh` with its vertices at `canvas_vertices` (canvas pixel space), sampling the
// source at the linear interpolation of `source_vertices` (source pixel space) in each triangle.
// `boundary` lists the edges of the drawn region (antialiased with exact coverage).
Image draw_mesh(const PreparedScene& prepared, const Scene& scene, const RestMesh& mesh,
                bool draw_exterior, const std::vector<Vec2>& canvas_vertices,
                std::span<const Vec2> source_vertices, std::span<const MeshBoundaryEdge> boundary,
                const std::vector<bool>& drawn = {}) {
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  Image out = Image::uninitialised(width, height);  // the bands below write every pixel
  const SnappedTriangles snapped =
      snap_drawn_triangles(mesh, draw_exterior, canvas_vertices, width, height, drawn);
  // Bin triangles into bands of rows; each band is then drawn independently.
  const TriangleBands band_triangles = bin_triangles_by_band(snapped, height, kBandRows);
  const int bands = int(band_triangles.count());

  const std::array<float, 4> background = scene.canvas.background;
  MipPyramid local_pyramid;
  const MipPyramid& pyramid = pyramid_for(prepared, scene, local_pyramid);
  const double feather = scene.sampling.feather;
  const std::vector<BoundarySegment> segments =
      boundary_segments(mesh.triangles, boundary, canvas_vertices);
  const std::vector<std::vector<std::uint32_t>> band_segments =
      bin_segments(segments, height, kBandRows, feather);
  // Each band draws its triangles straight into the frame: a pixel is shaded whenever a
  // triangle with a lower key claims it, so the lowest key's sample is what remains, in any
  // drawing order. With an injective map every pixel is shaded exactly once.
  const Rgba under = load_rgba(background.data());
  const bool transparent = background == std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f};
  parallel_for(0, std::size_t(bands), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    std::vector<std::int32_t> owners(std::size_t(row1 - row0) * width, kNoOwner);
    auto affine_of = [&](std::int32_t key) {
      const auto& tri = mesh.triangles[key & ~kBackFacingBit];
      return source_from_canvas(canvas_vertices[tri[0]], canvas_vertices[tri[1]],
                                canvas_vertices[tri[2]], source_vertices[tri[0]],
                                source_vertices[tri[1]], source_vertices[tri[2]]);
    };
    // The span loop works on local copies of everything it reads, so the compiler keeps them
    // in registers across stores.
    std::int32_t* const band_owners = owners.data();
    float* const frame = out.pixels.data();
    auto draw_triangles = [&](auto sampler_for, auto over_background) {
      for (std::uint32_t i : band_triangles.band(band)) {
        const SnappedTriangle& triangle = snapped[i];
        const std::int32_t key = triangle.key;
        const Affine m = affine_of(key);
        const auto sampler = sampler_for(m);
        for_each_claimed_span(triangle, row0, row1, [=](int row, int first, int last) {
          std::int32_t* const owner = band_owners + std::size_t(row - row0) * width;
          float* const pixel = frame + std::size_t(row) * width * 4;
          // m.apply(col + 0.5, row + 0.5) with the terms that do not change along the row
          // summed once (differs from m.apply by rounding only).
          const double y = row + 0.5, u0 = m.b * y + m.c, v0 = m.e * y + m.f;
          double x = first + 0.5;  // exact: integer + 0.5 steps of 1
          for (int col = first; col < last; ++col, x += 1.0) {
            if (key >= owner[col]) continue;
            owner[col] = key;
            const Rgba sample = sampler(Vec2{m.a * x + u0, m.d * x + v0});
            store_rgba(over_background ? sample + (1.0f - sample[3]) * under : sample,
                       pixel + 4 * col);
          }
        });
      }
    };
    // One instantiation per filter, and one without compositing for the usual transparent
    // background.
    with_filter(prepared.source, scene.sampling.filter, pyramid, [&](auto sampler_for) {
      if (transparent) {
        draw_triangles(sampler_for, std::false_type{});
      } else {
        draw_triangles(sampler_for, std::true_type{});
      }
    });
    fill_unowned(owners, under, out, row0);
    // Boundary pixels: the sample (at the centre, through the owner's map or, for a centre
    // outside, the boundary triangle's) weighted by the pixel's coverage.
    with_filter(prepared.source, scene.sampling.filter, pyramid, [&](auto sampler_for) {
      std::vector<float> distance;
      soften_edges(
          segments, band_segments[band], width, row0, row1, feather, distance,
          [&](int col, int row) {
            return owners[std::size_t(row - row0) * width + col] != kNoOwner;
          },
          [&](int col, int row, std::int32_t key, float weight) {
            const std::int32_t owner = owners[std::size_t(row - row0) * width + col];
            const Affine m = affine_of(owner != kNoOwner ? owner : key);
            const Rgba sample = weight * sampler_for(m)(m.apply(col + 0.5, row + 0.5));
            store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));
          });
    });
  });
  return out;
}

// The prepared boundary, or (for a scene prepared with another exterior) one built into `local`.
std::span<const MeshBoundaryEdge> boundary_edges_for(const PreparedScene& prepared,
                                                     const Scene& scene,
                                                     std::vector<MeshBoundaryEdge>& local) {
  if (prepared.boundary_exterior == scene.coordinates.exterior &&
      (!prepared.boundary_edges.empty() || prepared.mesh.triangles.empty())) {
    return prepared.boundary_edges;
  }
  local = drawn_boundary_edges(prepared, scene);
  return local;
}

Image render_forward(const PreparedScene& prepared, const Scene& scene, const Pose& pose) {
  std::vector<MeshBoundaryEdge> local;
  return draw_mesh(prepared, scene, prepared.mesh, scene.coordinates.exterior == Exterior::deform,
                   deformed_canvas_vertices(prepared, scene, pose), prepared.mesh.vertices,
                   boundary_edges_for(prepared, scene, local), prepared.drawn_triangles);
}

// Harmonic inverse mapping (the seed's method): the source position of an output pixel y is
// G(y) = Σ_i h_i(y; pose) v_i, with h the harmonic coordinates of the deformed cage. G is itself
// the harmonic extension of the piecewise-linear boundary map pose → rest, so one mesh of the
// pose, one factorization and 2 right-hand sides (x, y) per frame give it at every node
// (MATH.md §2.4), instead of n. Pixels are then located in that mesh and interpolated
// barycentrically, which is what rasterizing the pose mesh does.
Image render_inverse_harmonic(const PreparedScene& prepared, const Scene& scene, const Pose& pose) {
  MeshOptions options = mesh_options_for(scene, prepared.source.width, prepared.source.height);
  options.include_exterior = false;
  options.coordinates = [&pose](Vec2 p, std::span<double> out) {
    mean_value_coordinates(pose, p, out);
  };
  const RestMesh pose_mesh = build_rest_mesh(pose, options);
  const std::size_t n = scene.cage.size();
  std::vector<double> rest_xy(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    rest_xy[2 * i] = scene.cage[i].x;
    rest_xy[2 * i + 1] = scene.cage[i].y;
  }
  const std::vector<double> source_xy = HarmonicSolver(pose_mesh, n).solve(rest_xy, 2);
  std::vector<Vec2> source_vertices(pose_mesh.vertices.size());
  std::vector<Vec2> canvas_vertices(pose_mesh.vertices.size());
  for (std::size_t v = 0; v < pose_mesh.vertices.size(); ++v) {
    source_vertices[v] = {source_xy[2 * v], source_xy[2 * v + 1]};
    canvas_vertices[v] = pose_mesh.vertices[v] + scene.canvas.offset;
  }
  return draw_mesh(prepared, scene, pose_mesh, false, canvas_vertices, source_vertices,
                   mesh_boundary_edges(pose_mesh.triangles, {}));
}

Image render_inverse(const PreparedScene& prepared, const Scene& scene, const Pose& pose) {
  if (scene.coordinates.method == CoordinateMethod::harmonic) {
    return render_inverse_harmonic(prepared, scene, pose);
  }
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  Image out(width, height);
  fill_background(out, scene.canvas.background);
  const std::size_t n = scene.cage.size();
  const Vec2 offset = scene.canvas.offset;
  const bool clear = scene.coordinates.exterior == Exterior::clear;
  // Source position of every output pixel centre first, so that ewa can take the Jacobian
  // from central differences of neighbouring pixels (one-sided at the canvas edges).
  std::vector<Vec2> source_of(std::size_t(width) * height);
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    std::vector<double> lambda(n);
    for (int col = 0; col < width; ++col) {
      // Output pixel centre in source pixel space, where the poses live.
      const Vec2 q = Vec2{col + 0.5, row + 0.5} - offset;
      mean_value_coordinates(pose, q, lambda);
      Vec2 src{0.0, 0.0};
      for (std::size_t i = 0; i < n; ++i) src += lambda[i] * scene.cage[i];
      source_of[row * width + col] = src;
    }
  });
  MipPyramid local_pyramid;
  const MipPyramid& pyramid = pyramid_for(prepared, scene, local_pyramid);
  const Rgba under = load_rgba(scene.canvas.background.data());
  // The Jacobian at a pixel by central differences (one-sided at the canvas edges).
  auto inverse_jacobian = [&](int col, int row) {
    const Vec2* line = source_of.data() + std::size_t(row) * width;
    const int left = col > 0 ? col - 1 : col, right = col + 1 < width ? col + 1 : col;
    const int up = row > 0 ? row - 1 : row, down = row + 1 < height ? row + 1 : row;
    const Vec2 ddx = (1.0 / double(std::max(1, right - left))) * (line[right] - line[left]);
    const Vec2 ddy =
        (1.0 / double(std::max(1, down - up))) *
        (source_of[std::size_t(down) * width + col] - source_of[std::size_t(up) * width + col]);
    Affine m;
    m.a = ddx.x, m.b = ddy.x, m.d = ddx.y, m.e = ddy.y;
    return m;
  };
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    const Vec2* line = source_of.data() + row * width;
    with_filter(prepared.source, scene.sampling.filter, pyramid, [&](auto sampler_for) {
      for (int col = 0; col < width; ++col) {
        if (clear && !point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset)) continue;
        const Rgba sample = sampler_for(inverse_jacobian(col, int(row)))(line[col]);
        store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, int(row)));
      }
    });
  });
  if (!clear) return out;  // exterior: deform draws the whole canvas: no silhouette
  // The silhouette is the pose polygon; boundary pixels are re-shaded with their coverage.
  const std::vector<BoundarySegment> segments = polygon_segments(pose, offset);
  const double feather = scene.sampling.feather;
  const std::vector<std::vector<std::uint32_t>> band_segments =
      bin_segments(segments, height, kBandRows, feather);
  parallel_for(0, band_segments.size(), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    std::vector<float> distance;
    with_filter(prepared.source, scene.sampling.filter, pyramid, [&](auto sampler_for) {
      soften_edges(
          segments, band_segments[band], width, row0, row1, feather, distance,
          [&](int col, int row) {
            return point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset);
          },
          [&](int col, int row, std::int32_t, float weight) {
            const Rgba sample = weight * sampler_for(inverse_jacobian(col, row))(
                                             source_of[std::size_t(row) * width + col]);
            store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));
          });
    });
  });
  return out;
}

}  // namespace

std::vector<Vec2> deformed_canvas_vertices(const PreparedScene& prepared, const Scene& scene,
                                           const Pose& pose) {
  std::vector<Vec2> vertices(prepared.mesh.vertices.size());
  deform_points(prepared.table, scene.cage, pose, vertices);
  for (Vec2& v : vertices) v += scene.canvas.offset;
  return vertices;
}

namespace {

// coverage_counts for the mesh deformed to `canvas_vertices`.
std::vector<std::int32_t> count_coverage(const PreparedScene& prepared, const Scene& scene,
                                         const std::vector<Vec2>& canvas_vertices) {
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  std::vector<std::int32_t> counts(std::size_t(width) * height, 0);
  for (const SnappedTriangle& s :
       snap_drawn_triangles(prepared.mesh, scene.coordinates.exterior == Exterior::deform,
                            canvas_vertices, width, height, prepared.drawn_triangles)) {
    count_triangle_coverage(s, width, height, counts);
  }
  return counts;
}

}  // namespace

std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Scene& scene,
                                          const Pose& pose) {
  return count_coverage(prepared, scene, deformed_canvas_vertices(prepared, scene, pose));
}

std::vector<float> render_coverage(const PreparedScene& prepared, const Scene& scene,
                                   const Pose& pose) {
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  std::vector<float> coverage(std::size_t(width) * height, 1.0f);
  std::vector<BoundarySegment> segments;
  if (scene.coordinates.mapping == Mapping::forward) {
    // Pixel-centre coverage of the drawn triangles, then the exact area on boundary pixels.
    const std::vector<Vec2> canvas_vertices = deformed_canvas_vertices(prepared, scene, pose);
    const std::vector<std::int32_t> counts = count_coverage(prepared, scene, canvas_vertices);
    for (std::size_t i = 0; i < counts.size(); ++i) coverage[i] = counts[i] > 0 ? 1.0f : 0.0f;
    std::vector<MeshBoundaryEdge> local;
    segments = boundary_segments(prepared.mesh.triangles,
                                 boundary_edges_for(prepared, scene, local), canvas_vertices);
  } else if (scene.coordinates.exterior == Exterior::clear ||
             scene.coordinates.method == CoordinateMethod::harmonic) {
    // Inverse mapping draws the pose polygon's interior (all of the canvas with mean value and
    // exterior: deform).
    const Vec2 offset = scene.canvas.offset;
    parallel_for(0, std::size_t(height), [&](std::size_t row) {
      for (int col = 0; col < width; ++col) {
        const bool in = point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset);
        coverage[row * width + col] = in ? 1.0f : 0.0f;
      }
    });
    segments = polygon_segments(pose, offset);
  }
  const std::vector<std::vector<std::uint32_t>> bins = bin_segments(segments, height, kBandRows);
  parallel_for(0, bins.size(), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    for (const CoverageCell& cell : coverage_cells(segments, bins[band], width, row0, row1)) {
      coverage[std::size_t(cell.row) * width + cell.col] = cell.coverage;
    }
  });
  return coverage;
}

Image render_pose(const PreparedScene& prepared, const Scene& scene, const Pose& pose) {
  if (pose.size() != scene.cage.size()) {
    throw std::invalid_argument("render_pose: the pose must have one vertex per cage vertex");
  }
  return scene.coordinates.mapping == Mapping::forward ? render_forward(prepared, scene, pose)
                                                       : render_inverse(prepared, scene, pose);
}

Image render_frame(const PreparedScene& prepared, const Scene& scene, double frame) {
  return render_motion_blurred(prepared, scene, frame);
}

}  // namespace morphox
