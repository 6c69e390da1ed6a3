#pragma once
// Shapes to trace and brute-force checks of a traced cage's promises (trace_cage.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "core/geometry.h"
#include "core/polygon.h"
#include "morphox/image.h"

namespace morphox::testing {

/// An image whose alpha is `alpha(x, y)` at pixel centres, grey premultiplied colour.
inline Image alpha_image(int width, int height,
                         const std::function<double(double, double)>& alpha) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float a = float(std::clamp(alpha(x + 0.5, y + 0.5), 0.0, 1.0));
      float* p = image.at(x, y);
      p[0] = 0.6f * a, p[1] = 0.3f * a, p[2] = 0.1f * a, p[3] = a;
    }
  }
  return image;
}

/// A wobbly blob around (cx, cy): radius r·(1 + 0.25 sin 5θ + 0.1 cos 3θ), a 1.5 px soft edge.
inline std::function<double(double, double)> blob(double cx, double cy, double r) {
  return [=](double x, double y) {
    const double t = std::atan2(y - cy, x - cx);
    const double edge = r * (1 + 0.25 * std::sin(5 * t) + 0.1 * std::cos(3 * t));
    return (edge - std::hypot(x - cx, y - cy)) / 1.5 + 0.5;
  };
}

/// Distance from p to the square of pixel (x, y).
inline double distance_to_pixel(Vec2 p, int x, int y) {
  const double dx = std::max({x - p.x, 0.0, p.x - (x + 1)});
  const double dy = std::max({y - p.y, 0.0, p.y - (y + 1)});
  return std::hypot(dx, dy);
}

struct VisiblePixels {
  std::vector<std::array<int, 2>> all;
  std::vector<std::array<int, 2>> rim;  ///< with a 4-neighbour that is not visible
};

inline VisiblePixels visible_pixels(const Image& image, double threshold) {
  VisiblePixels v;
  auto visible = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < image.width() && y < image.height() &&
           double(image.at(x, y)[3]) > threshold;
  };
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!visible(x, y)) continue;
      v.all.push_back({x, y});
      if (!visible(x - 1, y) || !visible(x + 1, y) || !visible(x, y - 1) || !visible(x, y + 1)) {
        v.rim.push_back({x, y});
      }
    }
  }
  return v;
}

/// The smallest distance from the square of pixel (x, y) to the cage's edges: for segments
/// that do not cross the square, the least of the endpoint-to-segment distances.
inline double clearance(const std::vector<Vec2>& cage, int x, int y) {
  const Vec2 corners[4] = {
      {double(x), double(y)}, {x + 1.0, double(y)}, {x + 1.0, y + 1.0}, {double(x), y + 1.0}};
  double best = 1e300;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
    best = std::min({best, distance_to_pixel(a, x, y), distance_to_pixel(b, x, y)});
    for (int k = 0; k < 4; ++k) {
      best = std::min(best, distance_to_segment(corners[k], a, b));
    }
  }
  return best;
}

/// Every rim pixel's square inside the cage with `margin` to spare (interior pixels follow,
/// the cage being one simple polygon around them), and nothing of the cage farther than
/// `bound` from a visible pixel (edges sampled every 0.05 px).
inline void expect_cage_bounds(const std::vector<Vec2>& cage, const Image& image, double threshold,
                               double margin, double bound) {
  ASSERT_TRUE(is_simple_polygon(cage));
  const VisiblePixels v = visible_pixels(image, threshold);
  for (const auto& [x, y] : v.rim) {
    ASSERT_TRUE(point_in_polygon(cage, {x + 0.5, y + 0.5})) << "pixel " << x << "," << y;
    ASSERT_GE(clearance(cage, x, y), margin - 1e-9) << "pixel " << x << "," << y;
  }
  double farthest = 0.0;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
    const int steps = std::max(1, int(std::ceil(length(b - a) / 0.05)));
    for (int s = 0; s < steps; ++s) {
      const Vec2 p = a + (double(s) / steps) * (b - a);
      double nearest = 1e300;
      for (const auto& [x, y] : v.rim) nearest = std::min(nearest, distance_to_pixel(p, x, y));
      farthest = std::max(farthest, nearest);
    }
  }
  EXPECT_LE(farthest, bound);
}

/// expect_cage_bounds for an alpha plane too large for its brute force (thousands of rim
/// pixels, thousands of edges): the same checks, each looking only at what can matter. A rim
/// pixel is checked against the edges whose bounding box comes within the margin of its
/// square, and each sample of the cage (every 0.05 px) against the rim pixels of the 16 px
/// buckets within `bound` of it. `bound` 0 skips closeness (it does not hold along bridges).
inline void expect_large_cage_bounds(const std::vector<Vec2>& cage, const AlphaPlane& plane,
                                     double threshold, double margin, double bound) {
  ASSERT_TRUE(is_simple_polygon(cage));
  const int w = plane.width, h = plane.height;
  auto visible = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w &&
           y<h&& double(plane.alpha[std::size_t(y) * std::size_t(w) + std::size_t(x)])> threshold;
  };
  constexpr int kBucket = 16;
  const int bw = (w + kBucket - 1) / kBucket, bh = (h + kBucket - 1) / kBucket;
  std::vector<std::vector<std::array<int, 2>>> buckets(std::size_t(bw) * std::size_t(bh));
  std::size_t rim_count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!visible(x, y) ||
          (visible(x - 1, y) && visible(x + 1, y) && visible(x, y - 1) && visible(x, y + 1))) {
        continue;
      }
      ++rim_count;
      buckets[std::size_t(y / kBucket) * std::size_t(bw) + std::size_t(x / kBucket)].push_back(
          {x, y});
      ASSERT_TRUE(point_in_polygon(cage, {x + 0.5, y + 0.5})) << "pixel " << x << "," << y;
      for (std::size_t i = 0; i < cage.size(); ++i) {
        const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
        if (std::min(a.x, b.x) > x + 1 + margin || std::max(a.x, b.x) < x - margin ||
            std::min(a.y, b.y) > y + 1 + margin || std::max(a.y, b.y) < y - margin) {
          continue;  // the edge's box is farther than the margin from the square
        }
        ASSERT_GE(clearance({a, b}, x, y), margin - 1e-9) << "pixel " << x << "," << y;
      }
    }
  }
  ASSERT_GT(rim_count, 0u);
  if (bound <= 0) return;
  const int reach = int(std::ceil(bound / kBucket)) + 1;
  int far_samples = 0;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
    const int steps = std::max(1, int(std::ceil(length(b - a) / 0.05)));
    for (int s = 0; s < steps; ++s) {
      const Vec2 p = a + (double(s) / steps) * (b - a);
      const int px = int(std::floor(p.x / kBucket)), py = int(std::floor(p.y / kBucket));
      bool near = false;
      for (int by = std::max(0, py - reach); by <= std::min(bh - 1, py + reach) && !near; ++by) {
        for (int bx = std::max(0, px - reach); bx <= std::min(bw - 1, px + reach) && !near; ++bx) {
          for (const auto& [x, y] : buckets[std::size_t(by) * std::size_t(bw) + std::size_t(bx)]) {
            if (distance_to_pixel(p, x, y) <= bound) {
              near = true;
              break;
            }
          }
        }
      }
      far_samples += near ? 0 : 1;
    }
  }
  EXPECT_EQ(far_samples, 0) << "points of the cage farther than " << bound << " px";
}

}  // namespace morphox::testing
