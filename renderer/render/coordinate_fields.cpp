#include "renderer/render/coordinate_fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/coordinates/harmonic.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/image/colour_map.h"
#include "renderer/mesh/triangle_locator.h"
#include "renderer/render/parallel.h"
#include "renderer/render/prepare.h"
#include "scene/polygon.h"

namespace morphox {

struct CoordinateSampler::Impl {
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::vector<Vec2> cage;
  // harmonic: the solved rest mesh and its locator.
  RestMesh mesh;
  std::vector<double> values;  // node × n
  std::unique_ptr<TriangleLocator> locator;
};

CoordinateSampler::CoordinateSampler(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.method = scene.coordinates.method;
  s.cage = scene.cage;
  switch (s.method) {
    case CoordinateMethod::mean_value:
      break;
    case CoordinateMethod::harmonic: {
      // The renderer's own mesh, so `coords` and `fields` show exactly what renders use.
      MeshOptions options = mesh_options_for(scene, 0, 0);
      options.include_exterior = false;
      s.mesh = build_rest_mesh(scene.cage, options);
      s.values = harmonic_coordinates(s.mesh, scene.cage.size());
      s.locator = std::make_unique<TriangleLocator>(s.mesh);
      break;
    }
    case CoordinateMethod::green:
      // Extension point: evaluate φ (and ψ) with renderer/coordinates/green.h here.
      throw std::invalid_argument("green coordinate fields are not supported yet");
  }
}

CoordinateSampler::~CoordinateSampler() = default;
CoordinateSampler::CoordinateSampler(CoordinateSampler&&) noexcept = default;

std::size_t CoordinateSampler::size() const {
  return impl_->cage.size();
}

bool CoordinateSampler::evaluate(Vec2 p, std::span<double> out) const {
  const Impl& s = *impl_;
  const std::size_t n = s.cage.size();
  if (out.size() != n) throw std::invalid_argument("CoordinateSampler: out must hold size()");
  if (s.method == CoordinateMethod::mean_value) {
    mean_value_coordinates(s.cage, p, out);
    return true;
  }
  std::fill(out.begin(), out.end(), 0.0);
  const TriangleLocation location = s.locator->locate(p);
  if (location.triangle < 0) return false;
  const auto& tri = s.mesh.triangles[location.triangle];
  for (int k = 0; k < 3; ++k) {
    const double* row = s.values.data() + std::size_t(tri[k]) * n;
    for (std::size_t i = 0; i < n; ++i) out[i] += location.barycentric[k] * row[i];
  }
  return true;
}

CoordinateFieldGrid sample_coordinate_fields(const Scene& scene, int source_width,
                                             int source_height, double scale) {
  if (!(scale > 0.0) || source_width <= 0 || source_height <= 0) {
    throw std::invalid_argument("sample_coordinate_fields: sizes and scale must be > 0");
  }
  const CoordinateSampler sampler(scene);
  CoordinateFieldGrid grid;
  grid.width = std::max(1, int(std::lround(source_width * scale)));
  grid.height = std::max(1, int(std::lround(source_height * scale)));
  grid.cage_size = sampler.size();
  grid.scale = scale;
  const std::size_t n = grid.cage_size;
  grid.values.assign(std::size_t(grid.width) * grid.height * n, 0.0f);
  std::vector<char> defined(std::size_t(grid.width) * grid.height, 0);
  const bool clear = scene.coordinates.exterior == Exterior::clear;
  parallel_for(0, std::size_t(grid.height), [&](std::size_t y) {
    std::vector<double> c(n);
    for (int x = 0; x < grid.width; ++x) {
      const Vec2 p{(x + 0.5) / scale, (double(y) + 0.5) / scale};
      const std::size_t pixel = y * grid.width + x;
      if (clear && !point_in_polygon(scene.cage, p)) continue;
      if (!sampler.evaluate(p, c)) continue;
      defined[pixel] = 1;
      for (std::size_t i = 0; i < n; ++i) grid.values[pixel * n + i] = float(c[i]);
    }
  });
  grid.defined.assign(defined.begin(), defined.end());
  return grid;
}

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return length(p - (a + t * d));
}

// Premultiplied "over" of a constant colour with coverage `a`.
void paint(float* px, const std::array<float, 3>& rgb, float a) {
  for (int c = 0; c < 3; ++c) px[c] = rgb[c] * a + px[c] * (1.0f - a);
  px[3] = a + px[3] * (1.0f - a);
}

// Draws into `out` at (x0, y0): the field of `vertex` plus the cage overlay.
void draw_field(const CoordinateFieldGrid& grid, std::span<const Vec2> cage, std::size_t vertex,
                Image& out, int x0, int y0) {
  const std::size_t n = grid.cage_size;
  std::vector<Vec2> scaled(cage.size());
  for (std::size_t i = 0; i < cage.size(); ++i) scaled[i] = grid.scale * cage[i];
  const std::array<float, 3> white{1.0f, 1.0f, 1.0f};
  const std::array<float, 3> black{0.0f, 0.0f, 0.0f};
  parallel_for(0, std::size_t(grid.height), [&](std::size_t y) {
    for (int x = 0; x < grid.width; ++x) {
      const std::size_t pixel = y * grid.width + x;
      float* px = out.at(x0 + x, y0 + int(y));
      if (grid.defined[pixel]) {
        const std::array<float, 3> rgb = viridis(grid.values[pixel * n + vertex]);
        px[0] = rgb[0], px[1] = rgb[1], px[2] = rgb[2], px[3] = 1.0f;
      }
      // Overlay, antialiased by distance from the pixel centre.
      const Vec2 p{x + 0.5, double(y) + 0.5};
      double d = 1e300;
      for (std::size_t i = 0; i < scaled.size(); ++i) {
        d = std::min(d, distance_to_segment(p, scaled[i], scaled[(i + 1) % scaled.size()]));
      }
      const float line = float(std::clamp(1.25 - d, 0.0, 1.0));
      if (line > 0.0f) paint(px, white, line);
      const double r = length(p - scaled[vertex]);
      const float ring = float(std::clamp(5.5 - r, 0.0, 1.0));
      if (ring > 0.0f) paint(px, white, ring);
      const float dot_core = float(std::clamp(3.5 - r, 0.0, 1.0));
      if (dot_core > 0.0f) paint(px, black, dot_core);
    }
  });
}

}  // namespace

Image coordinate_field_image(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             std::size_t vertex) {
  if (vertex >= grid.cage_size || cage.size() != grid.cage_size) {
    throw std::invalid_argument("coordinate_field_image: no such vertex");
  }
  Image out(grid.width, grid.height);
  draw_field(grid, cage, vertex, out, 0, 0);
  return out;
}

Image coordinate_field_sheet(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             int columns) {
  const int n = int(grid.cage_size);
  if (cage.size() != grid.cage_size) throw std::invalid_argument("coordinate_field_sheet: cage");
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(n))));
  const int rows = (n + columns - 1) / columns;
  constexpr int kGap = 2;
  Image sheet(columns * grid.width + (columns - 1) * kGap, rows * grid.height + (rows - 1) * kGap);
  for (int i = 0; i < n; ++i) {
    draw_field(grid, cage, std::size_t(i), sheet, (i % columns) * (grid.width + kGap),
               (i / columns) * (grid.height + kGap));
  }
  return sheet;
}

}  // namespace morphox
