#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/coordinates/harmonic.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {
namespace {

void fill_background(Image& image, const std::array<float, 4>& background) {
  for (std::size_t i = 0; i < image.pixels().size(); i += 4) {
    for (int c = 0; c < 4; ++c) image.pixels()[i + c] = background[c];
  }
}

// Harmonic inverse mapping (the seed's method): the source position of an output pixel y is
// G(y) = Σ_i h_i(y; pose) v_i, with h the harmonic coordinates of the deformed cage. G is itself
// the harmonic extension of the piecewise-linear boundary map pose → rest, so one mesh of the
// pose, one factorization and 2 right-hand sides (x, y) per frame give it at every node
// (docs/math.md §2.4), instead of n. Pixels are then located in that mesh and interpolated
// barycentrically, which is what rasterizing the pose mesh does.
Image render_inverse_harmonic(const PreparedScene& prepared, const Pose& pose,
                              const std::atomic<bool>* cancel) {
  const RenderSettings& settings = prepared.settings;
  // The pose's own interior mesh, refined for its coordinates.
  MeshOptions options = coordinate_mesh_options(settings.coordinate_spec());
  options.coordinates = [&pose](Vec2 p, std::span<double> out) {
    mean_value_coordinates(pose, p, out);
  };
  options.cancel = cancel;
  const RestMesh pose_mesh = build_rest_mesh(pose, options);
  const std::size_t n = settings.rest_cage.size();
  std::vector<double> rest_xy(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    rest_xy[2 * i] = settings.rest_cage[i].x;
    rest_xy[2 * i + 1] = settings.rest_cage[i].y;
  }
  const std::vector<double> source_xy = HarmonicSolver(pose_mesh, n, cancel).solve(rest_xy, 2);
  std::vector<Vec2> source_vertices(pose_mesh.vertices.size());
  std::vector<Vec2> canvas_vertices(pose_mesh.vertices.size());
  for (std::size_t v = 0; v < pose_mesh.vertices.size(); ++v) {
    source_vertices[v] = {source_xy[2 * v], source_xy[2 * v + 1]};
    canvas_vertices[v] = pose_mesh.vertices[v] + settings.canvas_offset;
  }
  DeformedMesh placed =
      place_mesh(pose_mesh, std::move(canvas_vertices), settings.canvas_width,
                 settings.canvas_height, false, {}, mesh_boundary_edges(pose_mesh.triangles, {}));
  placed.cancel = cancel;
  return draw_mesh(prepared, placed, source_vertices);
}

// Mean value inverse mapping: the source position of every output pixel centre is the mean
// value combination of the rest cage with the coordinates against the pose.
Image render_inverse_mean_value(const PreparedScene& prepared, const Pose& pose,
                                const std::atomic<bool>* cancel) {
  const RenderSettings& settings = prepared.settings;
  const int width = settings.canvas_width, height = settings.canvas_height;
  Image out(width, height);
  fill_background(out, settings.background);
  const std::size_t n = settings.rest_cage.size();
  const Vec2 offset = settings.canvas_offset;
  const bool clear = settings.exterior == Exterior::clear;
  // Source position of every output pixel centre first, so that ewa can take the Jacobian
  // from central differences of neighbouring pixels (one-sided at the canvas edges).
  std::vector<Vec2> source_of(std::size_t(width) * height);
  parallel_for(
      0, std::size_t(height),
      [&](std::size_t row) {
        std::vector<double> lambda(n);
        for (int col = 0; col < width; ++col) {
          // Output pixel centre in source pixel space, where the poses live.
          const Vec2 q = Vec2{col + 0.5, row + 0.5} - offset;
          mean_value_coordinates(pose, q, lambda);
          Vec2 src{0.0, 0.0};
          for (std::size_t i = 0; i < n; ++i) src += lambda[i] * settings.rest_cage[i];
          source_of[row * width + col] = src;
        }
      },
      cancel);
  const MipPyramid& pyramid = prepared.pyramid;
  const Rgba under = load_rgba(settings.background.data());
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
  parallel_for(
      0, std::size_t(height),
      [&](std::size_t row) {
        const Vec2* line = source_of.data() + row * width;
        with_filter(prepared.source, settings.filter, pyramid, [&](auto sampler_for) {
          for (int col = 0; col < width; ++col) {
            if (clear && !point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset)) continue;
            const Rgba sample = sampler_for(inverse_jacobian(col, int(row)))(line[col]);
            store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, int(row)));
          }
        });
      },
      cancel);
  if (!clear) return out;  // exterior: deform draws the whole canvas: no silhouette
  // The silhouette is the pose polygon; boundary pixels are re-shaded with their coverage.
  const std::vector<BoundarySegment> segments = polygon_segments(pose, offset);
  const double feather = settings.feather;
  const std::vector<std::vector<std::uint32_t>> band_segments =
      bin_segments(segments, height, kBandRows, feather);
  for_each_band(
      height,
      [&](std::size_t band, BandRows rows) {
        std::vector<float> distance;
        with_filter(prepared.source, settings.filter, pyramid, [&](auto sampler_for) {
          soften_edges(
              segments, band_segments[band], width, rows.row0, rows.row1, feather, distance,
              [&](int col, int row) {
                return point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset);
              },
              [&](int col, int row, std::int32_t, float weight) {
                const Rgba sample = weight * sampler_for(inverse_jacobian(col, row))(
                                                 source_of[std::size_t(row) * width + col]);
                store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));
              });
        });
      },
      cancel);
  return out;
}

}  // namespace

Image render_inverse(const PreparedScene& prepared, const Pose& pose,
                     const std::atomic<bool>* cancel) {
  return prepared.settings.method == CoordinateMethod::harmonic
             ? render_inverse_harmonic(prepared, pose, cancel)
             : render_inverse_mean_value(prepared, pose, cancel);
}

}  // namespace morphox::render_detail
