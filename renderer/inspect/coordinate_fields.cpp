#include "renderer/inspect/coordinate_fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/image/colour_map.h"
#include "renderer/image/image_io.h"

namespace morphox {

CoordinateFieldGrid sample_coordinate_fields(const RenderSettings& settings, double scale) {
  const int source_width = settings.source.width, source_height = settings.source.height;
  if (!(scale > 0.0) || source_width <= 0 || source_height <= 0) {
    throw std::invalid_argument("sample_coordinate_fields: sizes and scale must be > 0");
  }
  const CoordinateSampler sampler(settings.coordinate_spec());
  CoordinateFieldGrid grid;
  grid.width = std::max(1, int(std::lround(source_width * scale)));
  grid.height = std::max(1, int(std::lround(source_height * scale)));
  grid.method = settings.method;
  grid.cage_size = settings.rest_cage.size();
  grid.field_count = sampler.size();
  grid.scale = scale;
  const std::size_t n = grid.field_count;
  grid.values.assign(std::size_t(grid.width) * grid.height * n, 0.0f);
  std::vector<char> defined(std::size_t(grid.width) * grid.height, 0);
  // Green decides its own domain (the cage plus the regions beyond open edges).
  const bool clear = settings.exterior == Exterior::clear && grid.method != CoordinateMethod::green;
  parallel_for(0, std::size_t(grid.height), [&](std::size_t y) {
    std::vector<double> c(n);
    for (int x = 0; x < grid.width; ++x) {
      const Vec2 p{(x + 0.5) / scale, (double(y) + 0.5) / scale};
      const std::size_t pixel = y * grid.width + x;
      if (clear && !point_in_polygon(settings.rest_cage, p)) continue;
      if (!sampler.evaluate(p, c)) continue;
      defined[pixel] = 1;
      for (std::size_t i = 0; i < n; ++i) grid.values[pixel * n + i] = float(c[i]);
    }
  });
  grid.defined.assign(defined.begin(), defined.end());
  return grid;
}

CoordinateFieldGrid sample_coordinate_fields(const Scene& scene, double scale) {
  return sample_coordinate_fields(
      resolve_render_settings(scene, read_image_size(scene.image, scene.image_layer),
                              scene.output.path),
      scale);
}

double psi_colour_range(const CoordinateFieldGrid& grid, double requested) {
  return requested > 0.0 ? requested : max_abs_psi(grid);
}

double max_abs_psi(const CoordinateFieldGrid& grid) {
  if (grid.method != CoordinateMethod::green) return 0.0;
  const std::size_t n = grid.cage_size, stride = grid.field_count;
  double m = 0.0;
  for (std::size_t pixel = 0; pixel < grid.defined.size(); ++pixel) {
    if (!grid.defined[pixel]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      m = std::max(m, double(std::abs(grid.values[pixel * stride + n + j])));
    }
  }
  return m;
}

namespace {

// Premultiplied "over" of a constant colour with coverage `a`.
void paint(float* px, const std::array<float, 3>& rgb, float a) {
  for (int c = 0; c < 3; ++c) px[c] = rgb[c] * a + px[c] * (1.0f - a);
  px[3] = a + px[3] * (1.0f - a);
}

// Draws into `out` at (x0, y0): field `field` plus the cage overlay. A vertex coordinate
// uses viridis with a white cage and a dot on its vertex; ψ_j the diverging map over
// ±psi_range with a dark cage and edge j drawn wide.
void draw_field(const CoordinateFieldGrid& grid, std::span<const Vec2> cage, std::size_t field,
                double psi_range, Image& out, int x0, int y0) {
  const std::size_t stride = grid.field_count;
  const std::size_t n = grid.cage_size;
  const bool is_psi = field >= n;
  const std::size_t marked = is_psi ? field - n : field;  // edge j, or vertex i
  std::vector<Vec2> scaled(cage.size());
  for (std::size_t i = 0; i < cage.size(); ++i) scaled[i] = grid.scale * cage[i];
  const std::array<float, 3> white{1.0f, 1.0f, 1.0f};
  const std::array<float, 3> black{0.0f, 0.0f, 0.0f};
  const std::array<float, 3> dark{0.05f, 0.05f, 0.05f};
  const std::array<float, 3>& line_colour = is_psi ? dark : white;
  const double inverse_range = psi_range > 0.0 ? 1.0 / psi_range : 0.0;
  parallel_for(0, std::size_t(grid.height), [&](std::size_t y) {
    for (int x = 0; x < grid.width; ++x) {
      const std::size_t pixel = y * grid.width + x;
      float* px = out.at(x0 + x, y0 + int(y));
      if (grid.defined[pixel]) {
        const double v = grid.values[pixel * stride + field];
        const std::array<float, 3> rgb = is_psi ? blue_white_red(v * inverse_range) : viridis(v);
        px[0] = rgb[0], px[1] = rgb[1], px[2] = rgb[2], px[3] = 1.0f;
      }
      // Overlay, antialiased by distance from the pixel centre.
      const Vec2 p{x + 0.5, double(y) + 0.5};
      double d = 1e300;
      for (std::size_t i = 0; i < scaled.size(); ++i) {
        d = std::min(d, distance_to_segment(p, scaled[i], scaled[(i + 1) % scaled.size()]));
      }
      const float line = float(std::clamp(1.25 - d, 0.0, 1.0));
      if (line > 0.0f) paint(px, line_colour, line);
      if (is_psi) {
        const double e = distance_to_segment(p, scaled[marked], scaled[(marked + 1) % n]);
        const float wide = float(std::clamp(2.5 - e, 0.0, 1.0));
        if (wide > 0.0f) paint(px, black, wide);
        continue;
      }
      const double r = length(p - scaled[marked]);
      const float ring = float(std::clamp(5.5 - r, 0.0, 1.0));
      if (ring > 0.0f) paint(px, white, ring);
      const float dot_core = float(std::clamp(3.5 - r, 0.0, 1.0));
      if (dot_core > 0.0f) paint(px, black, dot_core);
    }
  });
}

}  // namespace

Image coordinate_field_image(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             std::size_t field, double psi_range) {
  if (field >= grid.field_count || cage.size() != grid.cage_size) {
    throw std::invalid_argument("coordinate_field_image: no such field");
  }
  psi_range = psi_colour_range(grid, psi_range);
  Image out(grid.width, grid.height);
  draw_field(grid, cage, field, psi_range, out, 0, 0);
  return out;
}

Image coordinate_field_sheet(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             int columns, double psi_range) {
  const int n = int(grid.cage_size);
  if (cage.size() != grid.cage_size) throw std::invalid_argument("coordinate_field_sheet: cage");
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(n))));
  psi_range = psi_colour_range(grid, psi_range);
  // Each block (vertex coordinates, then ψ for green) starts on a new row.
  const int block_rows = (n + columns - 1) / columns;
  const int blocks = int(grid.field_count) / n;
  const int rows = blocks * block_rows;
  constexpr int kGap = 2;
  Image sheet(columns * grid.width + (columns - 1) * kGap, rows * grid.height + (rows - 1) * kGap);
  for (int field = 0; field < int(grid.field_count); ++field) {
    const int i = field % n;
    const int row = (field / n) * block_rows + i / columns;
    draw_field(grid, cage, std::size_t(field), psi_range, sheet,
               (i % columns) * (grid.width + kGap), row * (grid.height + kGap));
  }
  return sheet;
}

}  // namespace morphox
