#include "renderer/render/frame_renderer.h"

#include <algorithm>
#include <array>

#include "renderer/coordinates/harmonic.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/sampling.h"
#include "renderer/render/motion_blur.h"
#include "renderer/render/parallel.h"
#include "scene/polygon.h"

namespace morphox {
namespace {

constexpr int kBandRows = 32;

// source = (a·x + b·y + c, d·x + e·y + f) for a canvas position (x, y).
struct Affine {
  double a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;
  Vec2 apply(double x, double y) const { return {a * x + b * y + c, d * x + e * y + f}; }
};

// The exact inverse of the piecewise-linear map on one triangle: canvas → source.
Affine source_from_canvas(Vec2 y0, Vec2 y1, Vec2 y2, Vec2 x0, Vec2 x1, Vec2 x2) {
  const Vec2 dy1 = y1 - y0, dy2 = y2 - y0, dx1 = x1 - x0, dx2 = x2 - x0;
  const double det = cross(dy1, dy2);
  Affine m;
  if (det == 0.0) return m;
  // M = X · Y⁻¹ with Y⁻¹ = [[dy2.y, −dy2.x], [−dy1.y, dy1.x]] / det.
  m.a = (dx1.x * dy2.y - dx2.x * dy1.y) / det;
  m.b = (dx2.x * dy1.x - dx1.x * dy2.x) / det;
  m.d = (dx1.y * dy2.y - dx2.y * dy1.y) / det;
  m.e = (dx2.y * dy1.x - dx1.y * dy2.x) / det;
  m.c = x0.x - (m.a * y0.x + m.b * y0.y);
  m.f = x0.y - (m.d * y0.x + m.e * y0.y);
  return m;
}

inline void composite_over(const float sample[4], const std::array<float, 4>& background,
                           float* out) {
  const float k = 1.0f - sample[3];
  for (int c = 0; c < 4; ++c) out[c] = sample[c] + k * background[c];
}

void fill_background(Image& image, const std::array<float, 4>& background) {
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    for (int c = 0; c < 4; ++c) image.pixels[i + c] = background[c];
  }
}

// Triangles outside the rest cage are drawn only with exterior: deform, or where a non-empty
// `drawn` mask (Green partial cages, PreparedScene::drawn_triangles) says so.
std::vector<SnappedTriangle> snap_drawn_triangles(const RestMesh& mesh, bool draw_exterior,
                                                  const std::vector<Vec2>& canvas_vertices,
                                                  int width, int height,
                                                  const std::vector<bool>& drawn = {}) {
  const auto& triangles = mesh.triangles;
  // Snap fixed blocks in parallel, then concatenate them in block order, so the result is
  // the same for any thread count.
  constexpr std::size_t kBlock = 8192;
  std::vector<std::vector<SnappedTriangle>> blocks((triangles.size() + kBlock - 1) / kBlock);
  parallel_for(0, blocks.size(), [&](std::size_t block) {
    const std::size_t begin = block * kBlock, end = std::min(triangles.size(), begin + kBlock);
    std::vector<SnappedTriangle>& kept = blocks[block];
    kept.reserve(end - begin);
    SnappedTriangle snapped;
    for (std::size_t t = begin; t < end; ++t) {
      if (drawn.empty() ? !draw_exterior && !mesh.inside_cage[t] : !drawn[t]) continue;
      const auto& tri = triangles[t];
      if (snap_triangle(canvas_vertices[tri[0]], canvas_vertices[tri[1]], canvas_vertices[tri[2]],
                        std::int32_t(t), width, height, snapped)) {
        kept.push_back(snapped);
      }
    }
  });
  std::size_t count = 0;
  for (const auto& block : blocks) count += block.size();
  std::vector<SnappedTriangle> all;
  all.reserve(count);
  for (const auto& block : blocks) all.insert(all.end(), block.begin(), block.end());
  return all;
}

// Draws `mesh` with its vertices at `canvas_vertices` (canvas pixel space), sampling the
// source at the linear interpolation of `source_vertices` (source pixel space) in each triangle.
Image draw_mesh(const PreparedScene& prepared, const Scene& scene, const RestMesh& mesh,
                bool draw_exterior, const std::vector<Vec2>& canvas_vertices,
                std::span<const Vec2> source_vertices, const std::vector<bool>& drawn = {}) {
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  Image out = Image::uninitialised(width, height);  // the bands below write every pixel
  const std::vector<SnappedTriangle> snapped =
      snap_drawn_triangles(mesh, draw_exterior, canvas_vertices, width, height, drawn);
  // Bin triangles into bands of rows; each band is then drawn independently.
  const int bands = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<std::uint32_t>> band_triangles(bands);
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    for (int b = snapped[i].row_begin / kBandRows; b <= (snapped[i].row_end - 1) / kBandRows; ++b) {
      band_triangles[b].push_back(std::uint32_t(i));
    }
  }

  const std::array<float, 4> background = scene.canvas.background;
  const Filter filter = scene.sampling.filter;
  // Each band draws its triangles straight into the frame: a pixel is shaded whenever a
  // triangle with a lower key claims it, so the lowest key's sample is what remains, in any
  // drawing order. With an injective map every pixel is shaded exactly once.
  const Rgba under = load_rgba(background.data());
  parallel_for(0, std::size_t(bands), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    std::vector<std::int32_t> owners(std::size_t(row1 - row0) * width, kNoOwner);
    // One loop per filter, so the sampler inlines into it.
    auto draw = [&](auto sampler) {
      for (std::uint32_t i : band_triangles[band]) {
        const SnappedTriangle& triangle = snapped[i];
        const std::int32_t key = triangle.key;
        const auto& tri = mesh.triangles[key & ~kBackFacingBit];
        const Affine m = source_from_canvas(canvas_vertices[tri[0]], canvas_vertices[tri[1]],
                                            canvas_vertices[tri[2]], source_vertices[tri[0]],
                                            source_vertices[tri[1]], source_vertices[tri[2]]);
        for_each_claimed_pixel(triangle, row0, row1, [&](int col, int row) {
          std::int32_t& owner = owners[std::size_t(row - row0) * width + col];
          if (key >= owner) return;
          owner = key;
          const Rgba sample = sampler(prepared.source, m.apply(col + 0.5, row + 0.5));
          store_rgba(sample + (1.0f - sample[3]) * under, out.at(col, row));  // over background
        });
      }
    };
    switch (filter) {
      case Filter::nearest:
        draw([](const Image& s, Vec2 p) {
          float o[4];
          sample_nearest(s, p, o);
          return load_rgba(o);
        });
        break;
      case Filter::bilinear:
        draw([](const Image& s, Vec2 p) { return bilinear_rgba(s, p); });
        break;
      default:
        draw([filter](const Image& s, Vec2 p) {
          float o[4];
          sample(s, filter, p, o);
          return load_rgba(o);
        });
        break;
    }
    for (int row = row0; row < row1; ++row) {
      const std::int32_t* line = owners.data() + std::size_t(row - row0) * width;
      for (int col = 0; col < width; ++col) {
        if (line[col] == kNoOwner) store_rgba(under, out.at(col, row));
      }
    }
  });
  return out;
}

Image render_forward(const PreparedScene& prepared, const Scene& scene, const Pose& pose) {
  return draw_mesh(prepared, scene, prepared.mesh, scene.coordinates.exterior == Exterior::deform,
                   deformed_canvas_vertices(prepared, scene, pose), prepared.mesh.vertices,
                   prepared.drawn_triangles);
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
  return draw_mesh(prepared, scene, pose_mesh, false, canvas_vertices, source_vertices);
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
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    std::vector<double> lambda(n);
    for (int col = 0; col < width; ++col) {
      // Output pixel centre in source pixel space, where the poses live.
      const Vec2 q = Vec2{col + 0.5, row + 0.5} - offset;
      if (clear && !point_in_polygon(pose, q)) continue;
      mean_value_coordinates(pose, q, lambda);
      Vec2 src{0.0, 0.0};
      for (std::size_t i = 0; i < n; ++i) src += lambda[i] * scene.cage[i];
      float sample_rgba[4];
      sample(prepared.source, scene.sampling.filter, src, sample_rgba);
      float* px = out.at(col, int(row));
      composite_over(sample_rgba, scene.canvas.background, px);
    }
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

std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Scene& scene,
                                          const Pose& pose) {
  const int width = prepared.canvas_width, height = prepared.canvas_height;
  const std::vector<Vec2> canvas_vertices = deformed_canvas_vertices(prepared, scene, pose);
  std::vector<std::int32_t> counts(std::size_t(width) * height, 0);
  for (const SnappedTriangle& s :
       snap_drawn_triangles(prepared.mesh, scene.coordinates.exterior == Exterior::deform,
                            canvas_vertices, width, height, prepared.drawn_triangles)) {
    count_triangle_coverage(s, width, height, counts);
  }
  return counts;
}

std::vector<float> render_coverage(const PreparedScene& prepared, const Scene& scene,
                                   const Pose& pose) {
  // Pixel-centre coverage: a pixel counts as covered when a drawn triangle claims its centre.
  const std::vector<std::int32_t> counts = coverage_counts(prepared, scene, pose);
  std::vector<float> coverage(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) coverage[i] = counts[i] > 0 ? 1.0f : 0.0f;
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
